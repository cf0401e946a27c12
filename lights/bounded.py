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

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from shadergen.modules import Call
from shadergen.params import Param, Value

from ._geometry import INF, to_camera_point
from .positional import MIN_DISTANCE, Positional, point_light, point_light_error
from .spot import Spot

if TYPE_CHECKING:
    from shadergen.accuracy.budget import Precision
    from shadergen.accuracy.cases import Case
    from shadergen.accuracy.inputs import Group
    from shadergen.registry import Registry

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
    from shadergen.accuracy.budget import subtraction_condition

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

    @classmethod
    def stiff_cases(cls) -> tuple[Case, ...]:
        return range_cases(cls.name)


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
        """spot.glsl (L, the cone and colour / d^2), then the window over it."""
        return ["spot", "spot_windowed"]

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

    @classmethod
    def stiff_cases(cls) -> tuple[Case, ...]:
        return range_cases(cls.name)


def range_cases(kind: str) -> tuple[Case, ...]:
    from shadergen.accuracy.cases import Case

    return (
        Case(f"{kind}-at-range", "fragments at d = r (r = 2) and one float32 step either side",
             "0 at d = r, continuously (the window's slope is 0 there)",
             "derived: 1 - (d/r)^4 cancels near d = r, so its error is absolute (err_q^2 "
             "term)", range_case(kind, 2.0, (2.0 * (1 - 2.0 ** -23), 2.0, 2.0 * (1 + 2.0 ** -23),
                                             1.9, 1.0, 0.5))),
        Case(f"{kind}-past-range", "fragments at d = 1.01 r, 2 r, 100 r and 1e6 (r = 2)",
             "exactly 0: no light past its range", "derived",
             range_case(kind, 2.0, (2.02, 4.0, 200.0, 1e6)), expect=_unlit),
        Case(f"{kind}-range-0", "r = 1e-30 and 1e-3 (below the 1 cm floor), fragments at "
             "d = 0, 1e-3, 0.01 and 1", "r counts as 1 cm: 1 / (1 cm)^2 at d = 0, 0 from "
             "d = 1 cm on; no 0 / 0",
             "derived", lambda p, r: range_case(kind, 1e-30, (0.0, 1e-3, 0.01, 1.0))(p, r)
             + range_case(kind, 1e-3, (0.0, 1e-3, 0.01, 1.0))(p, r)),
    )


def _unlit(group: Group, p: Precision) -> np.ndarray:
    """No light reaches a fragment past the range, and the material has no ambient."""
    return np.zeros((len(group.positions), 3))


def range_case(kind: str, reach: float, distances: Sequence[float]
               ) -> Callable[[Precision | None, Registry], list[Group]]:
    """A build: one light of ``kind`` at (0, 0, -1), pointing down -z (spots), with
    range ``reach``; fragments facing it at each distance below it, the light's
    position and the fragments rounded to float32."""
    from shadergen.accuracy.cases import Z, groups_of, pair_material
    from shadergen.accuracy.inputs import f32
    from shadergen.lightset import light

    def build(p: Precision | None, registry: Registry) -> list[Group]:
        position = np.array([0.0, 0.0, -1.0])
        extra = {"direction": (0.0, 0.0, -1.0), "angle_min": 30.0,
                 "angle_max": 60.0} if kind.startswith("spot") else {}
        lt = light(kind, registry=registry, position=tuple(position), range=reach,
                   color=(1.0, 1.0, 1.0), **extra)
        far = [d for d in distances if p is None or p.name == "highp" or d < 256.0]
        P = f32(np.array([position + np.array([0.0, 0.0, -d]) for d in far]))
        N = np.broadcast_to(Z, P.shape)
        mats = [pair_material("lambert", None, "blinn_phong", None, registry),
                pair_material("oren_nayar", None, "cook_torrance", None, registry)]
        return groups_of(mats, [(P, N, (lt,))])
    return build
