from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from shadergen.errors import UserError
from shadergen.modules import Call, Derived, LightModule
from shadergen.params import Param, Value
from shadergen.precision import Precision

from ._geometry import INF, check_direction, to_camera_direction, to_camera_point
from .positional import point_light, point_light_error


#: narrowest cone transition in cosine: makes angle_min = angle_max well defined
MIN_CONE_WIDTH = 1.0 / 1024.0


def cone_scale_offset(angle_min_deg: float, angle_max_deg: float) -> tuple[float, float]:
    """smoothstep(cos max, cos min, x) as t = x*scale + offset (Filament, CPU side)."""
    cos_min = math.cos(math.radians(angle_min_deg))
    cos_max = math.cos(math.radians(angle_max_deg))
    scale = 1.0 / max(MIN_CONE_WIDTH, cos_min - cos_max)
    return (scale, -cos_max * scale)


_WIDTH = "max(1 / 1024, cos(radians(angle_min)) - cos(radians(angle_max)))"


class Spot(LightModule):
    """A positional light limited to a cone: full light inside angle_min, none past angle_max."""

    name = "spot"
    title = "Spot"
    summary = "positional light in a cone: smoothstep(cos angle_max, cos angle_min, dot(-L, dir))"
    to_light = Call("positionalL", "P", "position")
    radiance = Call("spotRadiance", "P", "L", "position", "direction", "cone_scale",
                    "cone_offset", "color")
    bounded_kind = "spot_windowed"
    params = (
        Param("position", "vec3", (0.0, 3.0, 0.0), -INF, INF, "light position", kind="point"),
        Param("direction", "vec3", (0.0, -1.0, 0.0), -INF, INF, "direction the spot points to",
              kind="direction"),
        Param("angle_min", "float", 20.0, 0.0, 90.0, "half-angle of full light", "°",
              open_low=True, uniform=False),
        Param("angle_max", "float", 30.0, 0.0, 90.0, "half-angle past which there is no light",
              "°", open_low=True, uniform=False),
        Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
              "light colour (linear RGB) at unit distance", kind="colour"),
    )
    # two floats rather than one vec2: GLSL ES packs each into the free w column of the
    # vec3 rows, so a spot takes 3 uniform vectors, not 4 (WebGL1 holds 4 spots, not 3)
    derived = (
        Derived("cone_scale", "float", "the cone's smoothstep as t = dot(-L, direction) * "
                "scale + offset: its scale", ("angle_min", "angle_max"),
                (f"1 / {_WIDTH}",)),
        Derived("cone_offset", "float", "the offset of the cone's smoothstep",
                ("angle_min", "angle_max"), (f"-cos(radians(angle_max)) / {_WIDTH}",)),
    )

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """positional.glsl (L and colour / d^2), then the cone over it (spot.glsl)."""
        return ["positional", "spot"]

    @classmethod
    def check_params(cls, values: Mapping[str, Value]) -> None:
        check_direction(cls.name, "direction", values["direction"])  # type: ignore[arg-type]
        lo, hi = values["angle_min"], values["angle_max"]
        if lo > hi:  # type: ignore[operator]
            raise UserError(f"spot.angle_min ({lo:g}°) must be <= angle_max ({hi:g}°)")

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],
                  view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """float64 reference (L, radiance) at camera-space fragments ``P`` (n, 3):
        the point light's, times smoothstep(cos angle_max, cos angle_min, -L . dir)
        written from the angles, with the cone never narrower than 1/1024 in cosine
        (so angle_min = angle_max is a steep ramp, not a 0/0)."""
        L, radiance = point_light(P, to_camera_point(view, values["position"]),  # type: ignore[arg-type]
                                  values["color"])
        direction = np.asarray(to_camera_direction(view, values["direction"]))  # type: ignore[arg-type]
        cos_min = math.cos(math.radians(values["angle_min"]))  # type: ignore[arg-type]
        cos_max = math.cos(math.radians(values["angle_max"]))  # type: ignore[arg-type]
        width = max(MIN_CONE_WIDTH, cos_min - cos_max)
        t = np.clip((-(L @ direction) - cos_max) / width, 0.0, 1.0)
        return L, radiance * (t * t * (3.0 - 2.0 * t))[:, None]

    @classmethod
    def light_error_budget(cls, params: Mapping[str, Value], P: np.ndarray,
                           radiance: np.ndarray, p: Precision) -> np.ndarray:
        """Absolute error (n, 3): the point light's, and the cone's smoothstep."""
        u = p.u
        err = point_light_error(params, P, radiance, p)
        _, unfactored = point_light(P, params["position"],  # type: ignore[arg-type]
                                    params["color"])
        scale, _ = cone_scale_offset(params["angle_min"],  # type: ignore[arg-type]
                                     params["angle_max"])  # type: ignore[arg-type]
        # t = x scale + offset: the two roundings and those of the float32 uniforms
        # scale and offset: 4u scale (|x| <= 1, |offset| <= scale); smoothstep's slope
        # is at most 1.5, its own 4 operations 4u
        return err + np.abs(unfactored) * (6.0 * u * scale + 4.0 * u)
