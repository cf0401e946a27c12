from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.modules import Call, LightModule
from shadergen.params import Param, Value
from shadergen.precision import Precision, subtraction_condition

from ._geometry import INF, rows, to_camera_point, unit_or_zero


#: the light's smallest distance, 1 cm (Filament; the MIN_DISTANCE constant of shadergen.glsl)
MIN_DISTANCE = 0.01


class Positional(LightModule):
    """An omni light (w = 1): L = LP.xyz - P, intensity falls with 1/d²."""

    name = "positional"
    title = "Positional (omni)"
    summary = "point light (w = 1): radiance = colour / d^2, guarded at d -> 0"
    to_light = Call("positionalL", "P", "position")
    radiance = Call("positionalRadiance", "P", "position", "color")
    bounded_kind = "positional_windowed"
    params = (
        Param("position", "vec3", (0.0, 2.0, 2.0), -INF, INF, "light position", kind="point"),
        Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
              "light colour (linear RGB) at unit distance", kind="colour"),
    )

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],
                  view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """float64 reference (L, radiance) at camera-space fragments ``P`` (n, 3).

        radiance = colour / max(d, 1 cm)^2: the 1 cm floor is part of the model
        (a light is never nearer than its own size), not a numerical guard. A light
        exactly at the fragment has no direction: L = 0, so no BRDF receives it.
        """
        return point_light(P, to_camera_point(view, values["position"]),  # type: ignore[arg-type]
                           values["color"])  # type: ignore[arg-type]

    @classmethod
    def light_error_budget(cls, params: Mapping[str, Value], P: np.ndarray,
                           radiance: np.ndarray, p: Precision) -> np.ndarray:
        """Absolute error (n, 3) of colour / d^2: :func:`point_light_error`."""
        return point_light_error(params, P, radiance, p)


def point_light(P: np.ndarray, position: tuple[float, float, float], color: Value
                ) -> tuple[np.ndarray, np.ndarray]:
    """L and colour / max(d, 1 cm)^2 of a point light at camera-space ``position``."""
    to_light = np.asarray(position, dtype=np.float64) - np.asarray(P, dtype=np.float64)
    d2 = np.einsum("ij,ij->i", to_light, to_light)
    falloff = 1.0 / np.maximum(d2, MIN_DISTANCE * MIN_DISTANCE)
    return unit_or_zero(to_light), rows(color, len(P)) * falloff[:, None]  # type: ignore[arg-type]


def point_light_error(params: Mapping[str, Value], P: np.ndarray, radiance: np.ndarray,
                      p: Precision) -> np.ndarray:
    """Absolute error (n, 3) a point light's own arithmetic adds to ``radiance``."""
    u = p.u
    # point lights: toLight = position - P rounds by u (|position| + |P|), relative to
    # d that is the subtraction's condition number. The mediump form (positional_mediump
    # .glsl) has the most roundings: d = L.toLight with L = toLight |toLight|^-1 (dot 2u,
    # inversesqrt 5u, dot 5u: 12u); 1 / max(d, 1 cm) 5u; (colour inv) inv 2u:
    # 2 (12u + 5u + cond u) + 2u relative on colour / d^2. The highp form, colour /
    # max(toLight.toLight, 1 cm^2), rounds less (dot 3u, division 2.5u: 2 cond u + 6u).
    rel = 36.0 * u + 2.0 * u * subtraction_condition(params, P)
    return np.abs(radiance) * rel[:, None]
