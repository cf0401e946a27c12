"""GLSL's float formats as the precision rules see them: unit roundoff, trig error,
largest and smallest normal value (the rules themselves: shadergen/accuracy/budget.py).

A utility below the declarations: a module's own error budget reads ``p.u`` and
``p.trig`` without importing the accuracy harness, which re-exports these names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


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


def subtraction_condition(params: Mapping[str, object], P: np.ndarray,
                          name: str = "position") -> np.ndarray:
    """(|light position| + |P|) / d: how much toLight = position - P amplifies rounding
    (``name``: the light's point parameter)."""
    lp = np.asarray(params[name], dtype=np.float64)
    d = np.linalg.norm(lp - P, axis=1)
    size = np.linalg.norm(lp) + np.linalg.norm(P, axis=1)
    return np.where(d > 0, size / np.maximum(d, 1e-300), 0.0)
