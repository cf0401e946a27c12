from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Call, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import dot, exponent, lobe_planes, power


class Phong(BrdfModule):
    """Mirror-like highlight: S = (R_V · L)^ns with R_V = reflect(−V, N) (course 4.3)."""

    name = "phong"
    title = "Phong"
    summary = "S = pow(clamp(reflect(-V, N).L, 0, 1), ns)"
    role = "specular"
    function = "phong"
    departures = ("no highlight unless N.L > 0: the textbook (R.V)^ns lights a surface from a "
                  "light behind it",)
    needs = frozenset({Need.N, Need.L, Need.V})
    lobe_width = Call("phongWidth", "ns")
    params = (Param("ns", "float", 32.0, 0.0, 1e6, "shininess exponent"),)

    @classmethod
    def kinks(cls, N: np.ndarray, V: np.ndarray, **params: Any
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Where S is not smooth in L (R.L = 0) or changes fast: rings around R at 1 and 3
        lobe widths, 1 / sqrt(ns) (an extended light's reference cuts its integral there)."""
        planes = lobe_planes(N, V, 1.0 / np.sqrt(np.maximum(params["ns"], 1e-4)))
        return [(planes[0][0], np.zeros(len(N))), *planes]

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  ns: np.ndarray | float = 32.0) -> np.ndarray:
        """float64 reference: S = (Rv.L)^ns, Rv = reflect(-V, N), Rv.L clamped to
        [0, 1], ns clamped as the shader clamps it (``exponent``); no highlight unless
        N.L > 0 (a light behind or exactly at the horizon, or a zero normal, gives none)."""
        nv = dot(N, V)
        rv = -V + 2.0 * nv[:, None] * N
        x = np.clip(dot(rv, L), 0.0, 1.0)
        return np.where(dot(N, L) > 0.0, power(x, exponent(ns, len(x), precision)), 0.0)

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Phong's own arithmetic adds: pow's (Rv.L's rounding is
        inside VECTOR)."""
        return value * p.pow_rel(params["ns"], value)
