"""Bounded point lights: the positional and spot lights with a range, past which they
bring nothing (the windowed falloff of Karis 2013, used by UE4 and Filament).

radiance = colour / max(d, 1 cm)^2 * saturate(1 - (d / r)^4)^2, r = max(range, 1 cm).

Each is its own light kind (``positional_windowed``, ``spot_windowed``): the same
``L`` and radiance code as the unbounded kind, times :func:`window`, and one more
uniform, ``range``, that only these kinds declare. ``light("positional", range=4)``
makes a ``positional_windowed`` light; scenes without a range keep the unbounded
kinds, their pairs and their keys.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.modules import Call
from shadergen.params import Param, Value
from shadergen.precision import Precision, subtraction_condition

from ._geometry import INF, to_camera_point
from .positional import MIN_DISTANCE, Positional, point_light, point_light_error
from .spot import Spot


RANGE = Param("range", "float", 10.0, 0.0, INF, "distance past which the light brings "
              "nothing (under 1 cm counts as 1 cm)", open_low=True)


def window(d: np.ndarray, reach: float) -> np.ndarray:
    """saturate(1 - (d / r)^4)^2 in float64, r = max(reach, 1 cm): 1 at d = 0, 0 from r on."""
    r = max(float(reach), MIN_DISTANCE)
    s = np.minimum(np.asarray(d, dtype=np.float64), r) / r
    return np.clip(1.0 - s ** 4, 0.0, 1.0) ** 2


def window_error(d: np.ndarray, reach: float, rel_d: np.ndarray, p: Precision) -> np.ndarray:
    """Absolute error of rangeWindow(d, range) (templates/library/range_window.glsl)
    for a d off by ``rel_d`` relatively."""
    u = p.u
    r = max(float(reach), MIN_DISTANCE)
    s = np.minimum(np.asarray(d, dtype=np.float64), r) / r
    # mediump: s = min(d, r) / r: d's error, the float32 range uniform (u) and the
    # division (2.5 ulp: 5u); s^4 as (s s)(s s): 4 e_s + 3u relatively. highp forms
    # s^2 = min(d^2, r^2) / r^2 (2 e_d + 3u from d^2, 3u from r^2, 5u), s^4 = s^2 s^2:
    # 4 e_d + 23u, under the mediump form's 4 e_d + 27u. 1 - s^4 rounds once (u)
    e_s = rel_d + 6.0 * u
    s4 = s ** 4
    q = np.clip(1.0 - s4, 0.0, 1.0)
    err_q = s4 * (4.0 * e_s + 3.0 * u) + u * q
    # q q: 2 q err_q + err_q^2 (q near 0 at d -> r: the square term) and its rounding;
    # a q q below the smallest normal may be flushed to 0
    return 2.0 * q * err_q + err_q * err_q + u * q * q + p.tiny


def _windowed(P: np.ndarray, values: Mapping[str, Value], view: np.ndarray | None,
              L: np.ndarray, radiance: np.ndarray) -> np.ndarray:
    position = np.asarray(to_camera_point(view, values["position"]))  # type: ignore[arg-type]
    d = np.linalg.norm(position - np.asarray(P, dtype=np.float64), axis=1)
    return radiance * window(d, values["range"])[:, None]  # type: ignore[arg-type]


def _budget(params: Mapping[str, Value], P: np.ndarray, radiance: np.ndarray,
            unwindowed: np.ndarray, p: Precision) -> np.ndarray:
    """The unbounded kind's error on the windowed radiance (its relative error), one
    more product (u), and the window's error times the unwindowed radiance."""
    u = p.u
    # d = L.(position - P) as in positionalRadiance: 12u and the subtraction's condition
    cond = subtraction_condition(params, P)
    rel_d = 12.0 * u + u * cond
    lp = np.asarray(params["position"], dtype=np.float64)
    d = np.linalg.norm(lp - P, axis=1)
    err_w = window_error(d, params["range"], rel_d, p)  # type: ignore[arg-type]
    return radiance * u + np.abs(unwindowed) * err_w[:, None]


class PositionalWindowed(Positional):
    """An omni light with a range: colour / d^2 times saturate(1 - (d/r)^4)^2."""

    name = "positional_windowed"
    title = "Positional, windowed (bounded)"
    summary = ("point light with a range r: colour / d^2 * saturate(1 - (d/r)^4)^2, "
               "0 from d = r on")
    radiance = Call("positionalWindowedRadiance", "P", "position", "color", "range")
    params = (*Positional.params, RANGE)
    bounded_kind = ""
    range_param = "range"

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """positional.glsl (L and colour / d^2), then the window over it."""
        return ["positional", "positional_windowed"]

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],
                  view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """float64 (L, radiance): the positional light's, times :func:`window` of the
        exact distance."""
        L, radiance = super().reference(P, values, view)
        return L, _windowed(P, values, view, L, radiance)

    @classmethod
    def light_error_budget(cls, params: Mapping[str, Value], P: np.ndarray,
                           radiance: np.ndarray, p: Precision) -> np.ndarray:
        """The positional light's (relative) error, and the window's."""
        _, unwindowed = point_light(P, params["position"],  # type: ignore[arg-type]
                                    params["color"])
        return (point_light_error(params, P, radiance, p)
                + _budget(params, P, radiance, unwindowed, p))


class SpotWindowed(Spot):
    """A spot light with a range: the spot's radiance times saturate(1 - (d/r)^4)^2."""

    name = "spot_windowed"
    title = "Spot, windowed (bounded)"
    summary = "spot light with a range r: the spot's radiance * saturate(1 - (d/r)^4)^2"
    radiance = Call("spotWindowedRadiance", "P", "L", "position", "direction", "cone_scale",
                    "cone_offset", "color", "range")
    params = (*Spot.params, RANGE)
    bounded_kind = ""
    range_param = "range"

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """The spot's files (positional.glsl, spot.glsl), then the window over them."""
        return ["positional", "spot", "spot_windowed"]

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],
                  view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """float64 (L, radiance): the spot's, times :func:`window` of the exact distance."""
        L, radiance = super().reference(P, values, view)
        return L, _windowed(P, values, view, L, radiance)

    @classmethod
    def light_error_budget(cls, params: Mapping[str, Value], P: np.ndarray,
                           radiance: np.ndarray, p: Precision) -> np.ndarray:
        """The spot's error on the windowed radiance, and the window's."""
        L, cone = Spot.reference(P, params)
        d = np.linalg.norm(np.asarray(params["position"], dtype=np.float64) - P, axis=1)
        w = window(d, params["range"])[:, None]  # type: ignore[arg-type]
        # the spot's budget is linear in its radiance where the cone is smooth; it is
        # computed on the unwindowed radiance and scaled by the window (<= 1)
        spot_err = Spot.light_error_budget(params, P, cone, p) * w
        return spot_err + _budget(params, P, radiance, cone, p)
