"""Accuracy and stability: every composed pair against float64 references.

* ``probe``: evaluate a pair on the GPU at chosen samples (one point per sample
  into an RGBA32F target, read back as float32);
* ``reference``: the float64 colour from each module's own ``reference``;
* ``budget`` and ``tolerance``: what GLSL's precision rules allow a sample to be off;
* ``samples``: seeded well-conditioned samples; ``cases``: the stiff catalogue;
* ``timing``: frame time per variant; ``report``: tables, JSON, CSV, the plot.
"""
