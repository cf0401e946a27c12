"""Tube lights: a capsule (the segment from ``a`` to ``b``, length l, swept by a ball of
``radius`` r) emitting colour / (pi r^2 + pi r l / 2) from its surface. pi r^2 + pi r l / 2
is the capsule's mean projected area, so far away, averaged over its orientations, the
tube brings what a point light of its colour brings (colour / d^2); a small tube seen at
angle theta to its axis brings colour (pi r^2 + 2 r l sin theta) / (pi r^2 + pi r l / 2)
/ d^2, and at a = b it is the sphere light of radius r. One light kind, ``tube``, with an
``approximation`` option of four choices (each but the default a form of the kind,
named by its spelling):

* ``horizon`` (the default, ``tube``): diffuse from the irradiance of half a sphere light
  at each end (the sphere's horizon-clipped form factor) and of the cylinder as a line of
  width 2r, clipped to the horizon first (closed form); specular from the representative
  point (Karis 2013: the point of the segment nearest the reflected ray, then the sphere
  step with r) with (alpha / alpha')^2 for the radius and alpha / alpha' for the length
  (a line widens the lobe along one direction only);
* ``karis`` (``tube_karis``): diffuse from the segment's point nearest the fragment, the
  same specular;
* ``quad4``, ``quad16`` (``tube_quad4``, ``tube_quad16``): the BRDF summed over 4 or 16
  directions spread over the solid angle the capsule subtends above the horizon (rows of
  equal width across its meridians, one direction per row on a rank-1 lattice, each
  weighted by its row's solid angle: a Riemann sum of the integral, slow, convergent;
  lights/tube_quad.glsl).

The float64 reference integrates every BRDF over the capsule's directions (lights/_tube.py).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.errors import UserError
from shadergen.modules import Call, LightModule
from shadergen.params import Param, Value

from . import _area
from ._geometry import INF
from ._tube import tube_nodes

PARAMS = (
    Param("a", "vec3", (-0.5, 2.0, 2.0), -INF, INF, "one end of the tube's axis", kind="point"),
    Param("b", "vec3", (0.5, 2.0, 2.0), -INF, INF, "the other end of the tube's axis",
          kind="point"),
    Param("radius", "float", 0.1, 0.0, 1.0e6, "radius of the tube", open_low=True),
    Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
          "light colour (linear RGB): far away, averaged over orientations, what a point "
          "light of this colour brings", kind="colour"),
)

#: the axis of the accuracy samples' tubes (any direction but the eye's)
_AXIS = np.array([1.0, 0.4, 0.2]) / np.linalg.norm([1.0, 0.4, 0.2])


#: per approximation, the files after tube.glsl (tube_specular.glsl follows where a term
#: takes it); the first is the default
METHOD_STEMS: dict[str, tuple[str, ...]] = {
    "horizon": ("tube_angle", "tube_nearest", "tube_ends", "tube_horizon"),
    "karis": ("tube_angle", "tube_nearest"),
    **{f"quad{n}": ("tube_quad", f"tube_quad{n}") for n in (4, 16)},
}


class TubeLight(LightModule):
    """What every tube light shares: parameters, the option, the reference, the
    snippet files."""

    stem = "tube"
    area_shape = "tube"
    params = PARAMS
    options = {"approximation": tuple(METHOD_STEMS)}

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """tube.glsl, then the files of the approximation (``options``, else this
        light's own)."""
        chosen = dict(options or cls.chosen_options())
        return ["tube", *METHOD_STEMS[chosen["approximation"]]]

    @classmethod
    def area_emitter(cls, centre: tuple[float, float, float], size: float) -> dict[str, Value]:
        """The accuracy samples' tube of a ``size``: radius size / 2, length 4 x radius."""
        c = np.asarray(centre, np.float64)
        a, b = c - size * _AXIS, c + size * _AXIS
        return {"a": tuple(float(x) for x in a), "b": tuple(float(x) for x in b),
                "radius": 0.5 * size}

    @classmethod
    def area_gap(cls, P: np.ndarray, values: Mapping[str, Value]) -> np.ndarray:
        """Each fragment's distance to the capsule's surface (negative inside it)."""
        a, b = (np.asarray(values[k], np.float64) for k in "ab")
        P = np.asarray(P, np.float64)
        ab = b - a
        t = np.clip((P - a) @ ab / max(float(ab @ ab), 1e-300), 0.0, 1.0)
        return np.linalg.norm(P - a - t[:, None] * ab, axis=1) - float(values["radius"])  # type: ignore[arg-type]

    @classmethod
    def area_bound(cls, values: Mapping[str, Value]) -> tuple[np.ndarray, float]:
        """The ball that holds the emitter: its centre and radius."""
        a, b = (np.asarray(values[k], np.float64) for k in "ab")
        return 0.5 * (a + b), 0.5 * float(np.linalg.norm(b - a)) + float(values["radius"])  # type: ignore[arg-type]

    @classmethod
    def area_near(cls, values: Mapping[str, Value], gap: np.ndarray, rng: np.random.Generator
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Fragments at ``gap`` radii from the cylinder's surface (negative: inside),
        beside a point of the segment, and the surface's outward normals there."""
        a, b = (np.asarray(values[k], np.float64) for k in "ab")
        e = (b - a) / max(float(np.linalg.norm(b - a)), 1e-300)
        out = rng.normal(size=(len(gap), 3))
        out -= (out @ e)[:, None] * e
        out[:, 2] = np.abs(out[:, 2])
        out /= np.linalg.norm(out, axis=1, keepdims=True)
        foot = a + rng.uniform(0.0, 1.0, len(gap))[:, None] * (b - a)
        return foot + float(values["radius"]) * (1.0 + gap)[:, None] * out, out  # type: ignore[arg-type]

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],  # type: ignore[override]
                  view: np.ndarray | None = None, *, N: np.ndarray | None = None,
                  resolution: int | None = None, planes: list[_area.Plane] | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """float64 reference at camera-space fragments ``P`` (n, 3) of unit normals ``N``:
        quadrature nodes over the capsule above the horizon (directions (n, k, 3), weights
        (n, k), colour rows (n, 3)), cut along the BRDFs' ``planes`` (lights/_tube.py)."""
        if N is None:
            raise UserError(f"the {cls.name} light's reference integrates over the capsule "
                            "above the horizon: it needs the normals N")
        return tube_nodes(P, N, values, view, resolution or _area.REFERENCE_RESOLUTION,
                          planes)


_SPECULAR_L = Call("tubeSpecularL", "P", "N", "V", "a", "b", "radius")
_SPECULAR_RADIANCE = Call("tubeSpecularRadiance", "P", "lobe", "a", "b", "radius", "color")


class Tube(TubeLight):
    name = "tube"
    title = "Tube (horizon-clipped line, representative point)"
    summary = ("tube light; approximation horizon: diffuse from its ends' form factors and "
               "the horizon-clipped line, specular from the representative point; karis: "
               "diffuse from the segment's nearest point; quadN: the BRDF summed over N "
               "directions spread over its solid angle")
    to_light = Call("tubeHorizonL", "P", "N", "a", "b", "radius")
    radiance = Call("tubeRadiance", "P", "a", "b", "radius", "color")
    specular_to_light = _SPECULAR_L
    specular_radiance = _SPECULAR_RADIANCE


class TubeKaris(TubeLight):
    name = "tube_karis"
    kind = "tube"
    form_options = (("approximation", "karis"),)
    title = "Tube (nearest point, representative point)"
    summary = ("tube light: diffuse from the segment's nearest point, specular from the "
               "representative point (Karis 2013)")
    to_light = Call("tubeNearestL", "P", "a", "b")
    radiance = Call("tubeRadiance", "P", "a", "b", "radius", "color")
    specular_to_light = _SPECULAR_L
    specular_radiance = _SPECULAR_RADIANCE


def _quadrature(n: int) -> type[TubeLight]:
    body = {
        "name": f"tube_quad{n}", "title": f"Tube ({n} samples)",
        "summary": f"tube light: the BRDF summed over {n} directions spread over its solid angle",
        "kind": "tube", "form_options": (("approximation", f"quad{n}"),), "samples": n,
        "to_light": Call(f"tubeQuad{n}L", "P", "N", "k", "a", "b", "radius"),
        "radiance": Call(f"tubeQuad{n}Radiance", "P", "N", "k", "a", "b", "radius", "color"),
        "__module__": __name__,
        "__doc__": f"The tube light by quadrature over {n} directions.",
    }
    return type(f"TubeQuad{n}", (TubeLight,), body)  # a form of the tube kind


TubeQuad4 = _quadrature(4)
TubeQuad16 = _quadrature(16)

#: the kind, then its forms (the other approximations)
TUBE_LIGHTS = (Tube, TubeKaris, TubeQuad4, TubeQuad16)
