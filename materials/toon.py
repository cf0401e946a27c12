from __future__ import annotations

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
