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

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from . import contract

if TYPE_CHECKING:
    from shadergen.modules import BrdfModule, LightModule


@dataclass(frozen=True)
class Precision:
    name: str
    #: unit roundoff
    u: float
    #: absolute error of one trig call (sin, cos, tan, acos)
    trig: float
    #: largest finite value (mediump outputs saturate there: Filament's saturateMediump)
    max: float
    #: smallest normal value: GLSL lets a GPU flush anything smaller to 0
    tiny: float

    @property
    def vector(self) -> float:
        """Relative error of a unit vector, a dot product of two of them, and the
        half vector or reflection made from them (module docstring): 32u."""
        return 32.0 * self.u

    def pow_rel(self, y: np.ndarray | float, result: np.ndarray) -> np.ndarray:
        """Relative error of pow(x, y) = exp2(y log2 x) giving ``result``."""
        with np.errstate(divide="ignore"):
            log_result = np.where(result > 0, np.abs(np.log2(np.maximum(result, 1e-300))), 0.0)
        return math.log(2.0) * (8.0 * self.u * np.abs(y) + self.u * log_result) + 6.0 * self.u


HIGHP = Precision("highp", 2.0 ** -24, 2.0 ** -11, 3.4028234663852886e38, 2.0 ** -126)
MEDIUMP = Precision("mediump", 2.0 ** -11, 2.0 ** -9, 65504.0, 2.0 ** -14)


def precision(name: str) -> Precision:
    return HIGHP if name == "highp" else MEDIUMP


def own_error(module: type[BrdfModule], options: Mapping[str, str], N: np.ndarray,
              L: np.ndarray, V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
              p: Precision) -> np.ndarray:
    """Absolute error a model's own arithmetic adds to ``value`` (its D or S at exact
    inputs), beyond what its inputs' errors cause: the module's ``error_budget``
    (a clear UserError for a module that declares none)."""
    given = contract.call(module, "error_budget", module.error_budget, options, N, L, V,
                          params, value, p)
    return contract.values(module, "error_budget", given, len(N), nonnegative=True)


def light_own_error(module: type[LightModule], params: Mapping[str, Any], P: np.ndarray,
                    radiance: np.ndarray, p: Precision) -> np.ndarray:
    """Absolute error (n, 3) a light's own arithmetic adds to its radiance: the
    module's ``light_error_budget``."""
    given = contract.call(module, "light_error_budget", module.light_error_budget, params, P,
                          radiance, p)
    return contract.values(module, "light_error_budget", given, len(P), 3, nonnegative=True)


def subtraction_condition(params: Mapping[str, object], P: np.ndarray,
                          name: str = "position") -> np.ndarray:
    """(|light position| + |P|) / d: how much toLight = position - P amplifies rounding
    (``name``: the light's point parameter)."""
    lp = np.asarray(params[name], dtype=np.float64)
    d = np.linalg.norm(lp - P, axis=1)
    size = np.linalg.norm(lp) + np.linalg.norm(P, axis=1)
    return np.where(d > 0, size / np.maximum(d, 1e-300), 0.0)
