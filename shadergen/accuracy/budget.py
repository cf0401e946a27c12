"""Error budgets from GLSL's precision rules: what a shader may be off by.

Every tolerance of the harness is built from the rules below, never fitted to
measurements. ``u`` is the unit roundoff of the precision (half an ULP of 1):
2^-24 for highp (fp32) and 2^-11 for mediump (fp16: the GLSL ES minimum is a
relative precision of 2^-10, i.e. an ULP of 2^-10 at 1). Rules (Vulkan's
precision table for GLSL.std.450, which GL drivers meet or beat):

* ``+ - *`` correctly rounded: u each; ``/`` 2.5 ULP = 5u; ``inversesqrt`` 2 ULP = 4u;
  ``sqrt`` (inherited from 1/inversesqrt) 5u;
* ``exp2``/``log2`` 3 ULP = 6u, ``log2`` absolutely 2^-21 = 8u on [0.5, 2];
  ``pow(x, y) = exp2(y log2 x)`` so its relative error is
  ln2 (8u |y| + u |log2 result|) + 6u: about 3.3e-7 y for fp32;
* ``sin``/``cos`` 2^-11 absolute; ``acos`` (inherited from atan2, 4096 ULP) and
  ``tan`` (sin/cos) inherit: we use 2^-11 absolute per trig call for highp; for
  mediump the argument itself is only known to 2^-11 near pi/2 and each of the
  four trig calls adds that much again: 2^-9.

A composed fragment shader computes unit vectors with ``safeNormalize`` (rescale
by the largest component 5u, dot 2u relative, inversesqrt 4u, product u: 12u)
and then dots and half vectors from them (each another dot: 3 products and 2
sums relative to |a||b| = 1, plus the half vector's or the reflection's own
normalization: 12u more). So each of N, V, L is taken to be off by
``VECTOR = 32u`` of its length: that ball around the exact inputs is what the
harness explores on the float64 reference (see ``tolerance.py``). What a model
adds on top of its inputs' errors (its own divisions, pow, trig, cancellation)
is its module's own ``error_budget`` (``light_error_budget`` for a light, with
its reasons beside it), gathered by ``own_error`` and ``light_own_error`` below.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, LightModule, Need
# the precision rules are a utility the declarations' own budgets read too
from shadergen.precision import HIGHP, MEDIUMP, Precision, precision, subtraction_condition

from . import contract, hooks


def own_error(module: type[BrdfModule], options: Mapping[str, str], N: np.ndarray,
              L: np.ndarray, V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
              p: Precision, T: np.ndarray | None = None,
              kd: np.ndarray | None = None) -> np.ndarray:
    """Absolute error a model's own arithmetic adds to ``value`` (its D or S at exact
    inputs), beyond what its inputs' errors cause: the module's ``error_budget``
    (a clear UserError for a module that declares none). A module that needs the
    tangent is also given ``T=``, as its ``reference`` is."""
    extra: dict[str, np.ndarray] = {"T": T} if T is not None and Need.TANGENT in module.needs \
        else {}
    coloured = module.coloured()
    if coloured:  # its base colour, as its reference takes it
        extra["base"] = np.broadcast_to(np.ones(3) if kd is None else kd, (len(N), 3))
    given = contract.call(module, "error_budget", hooks.error_budget(module), options, N, L, V,
                          params, value, p, **extra)
    return contract.values(module, "error_budget", given, len(N), 3 if coloured else None,
                           nonnegative=True)


def light_own_error(module: type[LightModule], params: Mapping[str, Any], P: np.ndarray,
                    radiance: np.ndarray, p: Precision) -> np.ndarray:
    """Absolute error (n, 3) a light's own arithmetic adds to its radiance: the
    module's ``light_error_budget``."""
    given = contract.call(module, "light_error_budget", hooks.light_error_budget(module),
                          params, P, radiance, p)
    return contract.values(module, "light_error_budget", given, len(P), 3, nonnegative=True)


__all__ = ["HIGHP", "MEDIUMP", "Precision", "light_own_error", "own_error", "precision",
           "subtraction_condition"]
