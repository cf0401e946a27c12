"""Rectangle lights: a one-sided rectangle of centre ``position`` and perpendicular
half-axes ``axis_u``, ``axis_v`` emitting colour / area (area = 4 |u x v|) towards the
side u x v points to: one light kind, ``rect``, with an ``approximation`` option of
four choices (each but the default a form of the kind, named by its spelling):

* ``horizon`` (the default, ``rect``): diffuse from the exact irradiance of the
  rectangle clipped by the horizon (Lambert's edge sum, the cosine case of linearly
  transformed cosines, Heitz et al. 2016), specular from the representative point
  (Karis 2013) with the lobe widened by the rectangle's solid angle;
* ``karis`` (``rect_karis``): the representative point for both terms (the diffuse one
  along N);
* ``quad4``, ``quad16`` (``rect_quad4``, ``rect_quad16``): the BRDF summed over 2 x 2 or
  4 x 4 cell centres, each weighted by its solid angle (slow, convergent).

Far away and face on the rectangle brings colour / d^2, as a point light at its centre
(seen at an angle t from its normal, colour cos(t) / d^2: a Lambertian emitter). A
two-sided rectangle is two lights back to back (axis_u and axis_v swapped): a one-sided
scene carries no uniform or code for a back face it does not have.

The float64 reference integrates every BRDF over the clipped rectangle (lights/_rect.py).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.errors import UserError
from shadergen.glsl import CONSTANTS_BY_NAME
from shadergen.modules import Call, LightModule
from shadergen.params import Param, Value

from . import _area
from ._area import Plane
from ._geometry import INF
from ._rect import MAX_AXES_COSINE, rect_reference

#: the shortest half-axis: a highp shader's safeNormalize takes a vector shorter than
#: MIN_MAGNITUDE (1e-15, shadergen/glsl.py) for zero
MIN_AXIS = float(CONSTANTS_BY_NAME["MIN_MAGNITUDE"].highp)

PARAMS = (
    Param("position", "vec3", (0.0, 2.0, 2.0), -INF, INF, "centre of the rectangle",
          kind="point"),
    Param("axis_u", "vec3", (0.25, 0.0, 0.0), -INF, INF,
          "half-axis along the rectangle's width (centre to the middle of an edge)",
          kind="vector"),
    Param("axis_v", "vec3", (0.0, 0.0, 0.25), -INF, INF,
          "half-axis along its height, perpendicular to axis_u; it emits towards "
          "cross(axis_u, axis_v)", kind="vector"),
    Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
          "light colour (linear RGB): far away and face on, what a point light of this "
          "colour brings", kind="colour"),
)


def _show(v: object) -> str:
    return "[" + ", ".join(f"{float(x):g}" for x in v) + "]"  # type: ignore[attr-defined]


#: per approximation, the files after rect.glsl; the first is the default
METHOD_STEMS: dict[str, tuple[str, ...]] = {
    "horizon": ("rect_extent", "rect_horizon"),
    "karis": ("rect_extent", "rect_nearest", "rect_karis"),
    **{f"quad{n}": ("rect_quad", f"rect_quad{n}") for n in (4, 16)},
}


class RectLight(LightModule):
    """What every rectangle light shares: parameters, the option, checks, the reference."""

    stem = "rect"
    #: the emitter's shape: the accuracy rows compare the lights of one shape
    area_shape = "rect"
    params = PARAMS
    options = {"approximation": tuple(METHOD_STEMS)}
    specular_stems = ("rect_extent", "rect_nearest", "rect_specular")

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """rect.glsl, then the files of the approximation (``options``, else this
        light's own)."""
        chosen = dict(options or cls.chosen_options())
        return ["rect", *METHOD_STEMS[chosen["approximation"]]]

    @classmethod
    def check_params(cls, values: Mapping[str, Value]) -> None:
        u = np.asarray(values["axis_u"], np.float64)
        v = np.asarray(values["axis_v"], np.float64)
        for name, a in (("axis_u", u), ("axis_v", v)):
            if not float(np.dot(a, a)) > 0.0:
                raise UserError(f"{cls.name}.{name} = {_show(a)} has no length: a rectangle "
                                "needs two half-axes")
            if not float(np.linalg.norm(a)) >= MIN_AXIS:
                raise UserError(f"{cls.name}.{name} = {_show(a)} is shorter than {MIN_AXIS:g}: "
                                "a shader takes no direction from it (its square underflows)")
        cosine = float(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v)))
        if abs(cosine) > MAX_AXES_COSINE:
            raise UserError(f"{cls.name}.axis_v = {_show(v)} is not perpendicular to axis_u "
                            f"= {_show(u)} (cosine {cosine:.3g}; at most {MAX_AXES_COSINE:g})")

    @classmethod
    def area_emitter(cls, centre: tuple[float, float, float], size: float) -> dict[str, Value]:
        """The emitter the accuracy samples put at ``centre`` for a ``size`` (a sphere's
        radius): a square of the same area as the sphere's disc, pi size^2, tilted a
        little about its normal, facing +z (the fragments and the eye)."""
        half = size * np.sqrt(np.pi) / 2.0
        a = 0.35
        return {"position": centre,
                "axis_u": (half * np.cos(a), half * np.sin(a), 0.0),
                "axis_v": (-half * np.sin(a), half * np.cos(a), 0.0)}

    @classmethod
    def area_gap(cls, P: np.ndarray, values: Mapping[str, Value]) -> np.ndarray:
        """Each fragment's distance to the rectangle."""
        c, u, v = (np.asarray(values[k], np.float64) for k in ("position", "axis_u", "axis_v"))
        d = np.asarray(P, np.float64) - c
        lu, lv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
        x = np.maximum(np.abs(d @ u) / lu - lu, 0.0)
        y = np.maximum(np.abs(d @ v) / lv - lv, 0.0)
        z = d @ np.cross(u, v) / (lu * lv)
        return np.sqrt(x * x + y * y + z * z)

    @classmethod
    def area_bound(cls, values: Mapping[str, Value]) -> tuple[np.ndarray, float]:
        """The ball that holds the emitter: its centre and radius (the half-diagonal)."""
        u, v = (np.asarray(values[k], np.float64) for k in ("axis_u", "axis_v"))
        return np.asarray(values["position"], np.float64), float(np.linalg.norm(u + v))

    @classmethod
    def area_near(cls, values: Mapping[str, Value], gap: np.ndarray, rng: np.random.Generator
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Fragments |gap| times the shorter half-axis in front of the emitting side, over a
        point of the rectangle, and its unit normal."""
        c, u, v = (np.asarray(values[k], np.float64) for k in ("position", "axis_u", "axis_v"))
        m = np.cross(u, v) / float(np.linalg.norm(np.cross(u, v)))
        xy = rng.uniform(-1.0, 1.0, (len(gap), 2))
        scale = min(float(np.linalg.norm(u)), float(np.linalg.norm(v)))
        P = c + xy[:, :1] * u + xy[:, 1:] * v + scale * np.abs(gap)[:, None] * m
        return P, np.broadcast_to(m, P.shape).copy()

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],  # type: ignore[override]
                  view: np.ndarray | None = None, *, N: np.ndarray | None = None,
                  resolution: int | None = None, planes: list[Plane] | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """float64 reference at camera-space fragments ``P`` (n, 3) of unit normals ``N``:
        quadrature nodes over the rectangle above the horizon (directions (n, k, 3),
        weights (n, k), colour rows (n, 3)); the fragment's colour is colour x
        sum_k w_k (Kd D(L_k) + Ks S(L_k)) (lights/_rect.py: rect_nodes), the rays cut
        along the BRDFs' ``planes`` (where they are not smooth)."""
        if N is None:
            raise UserError(f"the {cls.name} light's reference integrates over the rectangle "
                            "above the horizon: it needs the normals N")
        return rect_reference(P, N, values, view, resolution or _area.REFERENCE_RESOLUTION,
                              planes)


class Rect(RectLight):
    name = "rect"
    title = "Rectangle (horizon-clipped, representative point)"
    summary = ("rectangle light; approximation horizon: diffuse from the horizon-clipped "
               "edge sum (exact for Lambert), specular from the representative point with its "
               "lobe widened; karis: representative points for both; quadN: the BRDF summed "
               "over N cell centres")
    to_light = Call("rectHorizonL", "P", "N", "position", "axis_u", "axis_v")
    radiance = Call("rectHorizonRadiance", "P", "N", "position", "axis_u", "axis_v", "color")
    specular_to_light = Call("rectSpecularL", "P", "N", "V", "position", "axis_u", "axis_v")
    specular_radiance = Call("rectSpecularRadiance", "P", "lobe", "position", "axis_u",
                             "axis_v", "color")


class RectKaris(RectLight):
    name = "rect_karis"
    kind = "rect"
    form_options = (("approximation", "karis"),)
    title = "Rectangle (representative points)"
    summary = ("rectangle light: diffuse from the point nearest the ray along N, specular "
               "from the point nearest the reflected ray (Karis 2013)")
    to_light = Call("rectKarisL", "P", "N", "position", "axis_u", "axis_v")
    radiance = Call("rectKarisRadiance", "P", "position", "axis_u", "axis_v", "color")
    specular_to_light = Rect.specular_to_light
    specular_radiance = Rect.specular_radiance


def _quadrature(n: int) -> type[RectLight]:
    side = int(round(n ** 0.5))
    body = {
        "name": f"rect_quad{n}", "title": f"Rectangle ({n} samples)",
        "summary": f"rectangle light: the BRDF summed over {side} x {side} cell centres",
        "kind": "rect", "form_options": (("approximation", f"quad{n}"),),
        "specular_stems": (), "samples": n,
        "to_light": Call(f"rectQuad{n}L", "P", "k", "position", "axis_u", "axis_v"),
        "radiance": Call(f"rectQuad{n}Radiance", "P", "L", "k", "position", "axis_u",
                         "axis_v", "color"),
        "__module__": __name__,
        "__doc__": f"The rectangle light by quadrature over {n} points.",
    }
    return type(f"RectQuad{n}", (RectLight,), body)  # a form of the rect kind


RectQuad4 = _quadrature(4)
RectQuad16 = _quadrature(16)

#: the kind, then its forms (the other approximations)
RECT_LIGHTS = (Rect, RectKaris, RectQuad4, RectQuad16)
