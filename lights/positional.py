from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import LightModule, Need, Uniform
from shadergen.params import Param, Value

from ._geometry import INF, to_camera_point


class Positional(LightModule):
    """An omni light (w = 1): L = LP.xyz - P, intensity falls with 1/d²."""

    name = "positional"
    title = "Positional (omni)"
    summary = "point light (w = 1): radiance = colour / d^2, guarded at d -> 0"
    function = "positionalLight"
    needs = frozenset({Need.POSITION})
    params = (
        Param("position", "vec3", (0.0, 2.0, 2.0), -INF, INF, "light position, scene space"),
        Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
              "light colour (linear RGB) at unit distance"),
    )

    @classmethod
    def uniforms(cls) -> tuple[Uniform, ...]:
        return (
            Uniform("Position", "vec3", "light position", "camera"),
            Uniform("Color", "vec3", "light colour (linear RGB) at unit distance"),
        )

    @classmethod
    def uniform_values(cls, values: Mapping[str, Value], view: np.ndarray | None = None
                       ) -> dict[str, Any]:
        return {
            "Position": to_camera_point(view, values["position"]),  # type: ignore[arg-type]
            "Color": values["color"],
        }
