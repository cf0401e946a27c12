from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import dot, exponent, power


class Minnaert(BrdfModule):
    """Rough at small scale, darkened at the limb: D = (N·L · N·V)^m (course 4.3)."""

    name = "minnaert"
    title = "Minnaert"
    summary = "D = pow(N.L * N.V, m)"
    role = "diffuse"
    function = "minnaert"
    departures = ("D = 0 where N.L * N.V = 0, m = 0 included (the textbook 0^0 is undefined)",)
    needs = frozenset({Need.N, Need.L, Need.V})
    params = (Param("m", "float", 0.5, 0.0, 8.0, "limb darkening exponent (0: flat)"),)

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  m: np.ndarray | float = 0.5) -> np.ndarray:
        """float64 reference: D = (N.L N.V)^m, both cosines clamped to [0, 1], m at
        least MIN_EXPONENT as the shader takes it (``exponent``: at m = 0, D = x^1e-4); a
        grazing or back-lit fragment (N.L N.V = 0) gets no light, m = 0 included."""
        x = np.clip(dot(N, L), 0.0, 1.0) * np.clip(dot(N, V), 0.0, 1.0)
        return power(x, exponent(m, len(x), precision))

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Minnaert's own arithmetic adds: a product and pow."""
        u = p.u
        # x = N.L * N.V: one product (u, raised to the power m); then pow
        m = params["m"]
        return value * (p.pow_rel(m, value) + m * u)
