from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param

from ._reference import column, dot, power


class Minnaert(BrdfModule):
    """Rough at small scale, darkened at the limb: D = (N·L · N·V)^m (course 4.3)."""

    name = "minnaert"
    title = "Minnaert"
    summary = "D = pow(N.L * N.V, m)"
    role = "diffuse"
    function = "minnaert"
    needs = frozenset({Need.N, Need.L, Need.V})
    params = (Param("m", "float", 0.5, 0.0, 8.0, "limb darkening exponent (0: flat)"),)

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  m: np.ndarray | float = 0.5) -> np.ndarray:
        """float64 reference: D = (N.L N.V)^m, both cosines clamped to [0, 1]; a
        grazing or back-lit fragment (N.L N.V = 0) gets no light, m = 0 included."""
        x = np.clip(dot(N, L), 0.0, 1.0) * np.clip(dot(N, V), 0.0, 1.0)
        return power(x, column(m, len(x)))
