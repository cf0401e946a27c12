"""Accuracy and stability: every composed pair against float64 references.

* ``probe``: evaluate a pair on the GPU at chosen samples (one point per sample
  into an RGBA32F target, read back as float32);
* ``reference``: the float64 colour from each module's own ``reference``;
* ``budget`` and ``tolerance``: what GLSL's precision rules allow a sample to be off;
* ``hooks``: the accuracy contract a module declares (its ``reference``, ``error_budget``,
  ``stiff_cases``), as Protocols, and their lookup;
* ``samples``: seeded well-conditioned samples; ``cases``: the stiff catalogue, made of
  ``case_parts``, with the built-ins' own cases in ``own_cases``;
* ``timing``: frame time per variant; ``report``: tables, JSON, CSV, the plot.
"""
