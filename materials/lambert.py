from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Need
from shadergen.precision import Precision

from ._reference import dot


class Lambert(BrdfModule):
    """Perfectly matte: D = N·L (course 4.3)."""

    name = "lambert"
    title = "Lambert"
    summary = "D = clamp(N.L, 0, 1)"
    role = "diffuse"
    function = "lambert"
    needs = frozenset({Need.N, Need.L})

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp"
                  ) -> np.ndarray:
        """float64 reference: D = clamp(N.L, 0, 1) for unit rows N, L (n, 3)."""
        return np.clip(dot(N, L), 0.0, 1.0)

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Lambert's own arithmetic adds: none beyond its inputs'."""
        # clamp(dot(N, L)): the dot's own rounding is inside VECTOR
        return np.zeros_like(value)
