from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import QuantizerModule
from shadergen.params import Param


class Toon(QuantizerModule):
    """Non-realistic steps on top of any diffuse/specular pair (course 4.3):
    D = level1·step(step1, D) + level2·step(step2, D), S = step(specular_step, S)."""

    name = "toon"
    title = "Toon"
    summary = "D = l1*step(t1, D) + l2*step(t2, D); S = step(ts, S)"
    diffuse_function = "toonDiffuse"
    specular_function = "toonSpecular"
    diffuse_params = ("diffuse_step1", "diffuse_level1", "diffuse_step2", "diffuse_level2")
    specular_params = ("specular_step",)
    params = (
        Param("diffuse_step1", "float", 0.5, 0.0, 1.0, "D threshold of the first band"),
        Param("diffuse_level1", "float", 0.4, 0.0, 1.0, "D added past the first threshold"),
        Param("diffuse_step2", "float", 0.7, 0.0, 1.0, "D threshold of the second band"),
        Param("diffuse_level2", "float", 0.2, 0.0, 1.0, "D added past the second threshold"),
        Param("specular_step", "float", 0.4, 0.0, 1.0, "S threshold of the highlight"),
    )

    @classmethod
    def reference(cls, D: np.ndarray, S: np.ndarray, *, diffuse_step1: float = 0.5,
                  diffuse_level1: float = 0.4, diffuse_step2: float = 0.7,
                  diffuse_level2: float = 0.2, specular_step: float = 0.4
                  ) -> tuple[np.ndarray, np.ndarray]:
        """float64 reference: the steps applied to D and S (step(t, x) = 1 for x >= t)."""
        d = diffuse_level1 * (D >= diffuse_step1) + diffuse_level2 * (D >= diffuse_step2)
        return d.astype(np.float64), (S >= specular_step).astype(np.float64)

    @classmethod
    def error_budget(cls, params: Mapping[str, Any], D: np.ndarray | None,
                     S: np.ndarray | None, err_d: np.ndarray, err_s: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """A step's output is exact unless its input is within its error of the edge:
        then it may be either level."""
        q = params
        e_d = np.zeros_like(err_d)
        if D is not None:
            for step, level in (("diffuse_step1", "diffuse_level1"),
                                ("diffuse_step2", "diffuse_level2")):
                e_d = e_d + q[level] * (np.abs(D - q[step]) <= err_d)
        e_s = np.zeros_like(err_s)
        if S is not None:
            e_s = (np.abs(S - q["specular_step"]) <= err_s).astype(np.float64)
        return e_d, e_s
