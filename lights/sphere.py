"""Sphere lights: a sphere of radius r emitting colour / (pi r^2) from its surface: one
light kind, ``sphere``, with an ``approximation`` option (structure: it changes the
GLSL, so the key) of five choices:

* ``horizon`` (the default, ``sphere``): diffuse from the cap's form factor clipped by
  the horizon (Lagarde and de Rousiers 2014), specular from the representative point
  (Karis 2013);
* ``karis`` (spelled ``sphere_karis``): diffuse from the centre, as a point light
  (Karis 2013; exact while the whole sphere is above the horizon), the same specular;
* ``quad4``, ``quad16``, ``quad64`` (``sphere_quad4``, ...): the BRDF summed over 4, 16
  or 64 directions spread over the sphere's cap (slow, convergent).

Each choice but the default is a form of the kind (modules.LightModule.kind), named by
its spelling, which is what a pair's uniforms, key and accuracy row say.
The float64 reference integrates every BRDF over the cap (lights/_area.py).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.errors import UserError
from shadergen.modules import Call, LightModule
from shadergen.params import Param, Value

from . import _area
from ._area import sphere_nodes
from ._geometry import INF

PARAMS = (
    Param("position", "vec3", (0.0, 2.0, 2.0), -INF, INF, "centre of the sphere",
          kind="point"),
    Param("radius", "float", 0.25, 0.0, 1.0e6, "radius of the sphere", open_low=True),
    Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, INF,
          "light colour (linear RGB): far away, what a point light of this colour brings",
          kind="colour"),
)


#: per approximation, the files after sphere.glsl (sphere_specular.glsl follows where a
#: term takes it); the first is the default
METHOD_STEMS: dict[str, tuple[str, ...]] = {
    "horizon": ("sphere_sine", "sphere_horizon"),
    "karis": ("sphere_karis",),
    **{f"quad{n}": ("sphere_sine", "sphere_quad", f"sphere_quad{n}") for n in (4, 16, 64)},
}


class SphereLight(LightModule):
    """What every sphere light shares: parameters, the option, the reference, the
    snippet files."""

    stem = "sphere"
    #: the emitter's shape: the accuracy rows compare the lights of one shape
    area_shape = "sphere"
    params = PARAMS
    options = {"approximation": tuple(METHOD_STEMS)}

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """sphere.glsl, then the files of the approximation (``options``, else this
        light's own)."""
        chosen = dict(options or cls.chosen_options())
        return ["sphere", *METHOD_STEMS[chosen["approximation"]]]

    @classmethod
    def area_emitter(cls, centre: tuple[float, float, float], size: float) -> dict[str, Value]:
        """The emitter the accuracy samples put at ``centre`` for a ``size`` (a radius)."""
        return {"position": centre, "radius": size}

    @classmethod
    def area_gap(cls, P: np.ndarray, values: Mapping[str, Value]) -> np.ndarray:
        """Each fragment's distance to the emitter's surface (negative inside the sphere)."""
        centre = np.asarray(values["position"], np.float64)
        return np.linalg.norm(np.asarray(P, np.float64) - centre, axis=1) \
            - float(values["radius"])  # type: ignore[arg-type]

    @classmethod
    def area_bound(cls, values: Mapping[str, Value]) -> tuple[np.ndarray, float]:
        """The ball that holds the emitter: its centre and radius."""
        return np.asarray(values["position"], np.float64), float(values["radius"])  # type: ignore[arg-type]

    @classmethod
    def area_near(cls, values: Mapping[str, Value], gap: np.ndarray, rng: np.random.Generator
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Fragments at ``gap`` radii from the surface (negative: inside), on the eye's
        side (+z) of the centre, and the outward normals of the surface there."""
        out = rng.normal(size=(len(gap), 3))
        out[:, 2] = np.abs(out[:, 2])
        out /= np.linalg.norm(out, axis=1, keepdims=True)
        centre = np.asarray(values["position"], np.float64)
        return centre + float(values["radius"]) * (1.0 + gap)[:, None] * out, out  # type: ignore[arg-type]

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],  # type: ignore[override]
                  view: np.ndarray | None = None, *, N: np.ndarray | None = None,
                  resolution: int | None = None, planes: list[_area.Plane] | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """float64 reference at camera-space fragments ``P`` (n, 3) of unit normals ``N``:
        quadrature nodes over the sphere's cap above the horizon, (directions (n, k, 3),
        weights (n, k), colour rows (n, 3)); the fragment's colour is colour x
        sum_k w_k (Kd D(L_k) + Ks S(L_k)) (lights/_area.py: cap_nodes), the cap cut
        along the BRDFs' ``planes`` (where they are not smooth)."""
        if N is None:
            raise UserError(f"the {cls.name} light's reference integrates over its cap "
                            "above the horizon: it needs the normals N")
        return sphere_nodes(P, N, values, view, resolution or _area.REFERENCE_RESOLUTION,
                            planes)


class Sphere(SphereLight):
    name = "sphere"
    title = "Sphere (horizon-clipped, representative point)"
    summary = ("sphere light; approximation horizon: diffuse from the horizon-clipped form "
               "factor, specular from the representative point with (alpha / alpha')^2; "
               "karis: diffuse from the centre; quadN: the BRDF summed over N directions "
               "spread over its cap")
    to_light = Call("sphereHorizonL", "P", "N", "position", "radius")
    radiance = Call("sphereRadiance", "P", "position", "radius", "color")
    specular_to_light = Call("sphereSpecularL", "P", "N", "V", "position", "radius")
    specular_radiance = Call("sphereSpecularRadiance", "P", "lobe", "position", "radius",
                             "color")


class SphereKaris(SphereLight):
    name = "sphere_karis"
    kind = "sphere"
    form_options = (("approximation", "karis"),)
    title = "Sphere (centre, representative point)"
    summary = ("sphere light: diffuse from its centre, specular from the representative "
               "point with (alpha / alpha')^2 (Karis 2013)")
    to_light = Call("sphereL", "P", "position")
    radiance = Call("sphereRadiance", "P", "position", "radius", "color")
    specular_to_light = Sphere.specular_to_light
    specular_radiance = Sphere.specular_radiance


def _quadrature(n: int) -> type[SphereLight]:
    body = {
        "name": f"sphere_quad{n}", "title": f"Sphere ({n} samples)",
        "summary": f"sphere light: the BRDF summed over {n} directions spread over its cap",
        "kind": "sphere", "form_options": (("approximation", f"quad{n}"),), "samples": n,
        "to_light": Call(f"sphereQuad{n}L", "P", "k", "position", "radius"),
        "radiance": Call(f"sphereQuad{n}Radiance", "P", "position", "radius", "color"),
        "__module__": __name__, "__doc__": f"The sphere light by quadrature over {n} directions.",
    }
    return type(f"SphereQuad{n}", (SphereLight,), body)  # a form of the sphere kind


SphereQuad4 = _quadrature(4)
SphereQuad16 = _quadrature(16)
SphereQuad64 = _quadrature(64)

#: the kind, then its forms (the other approximations)
SPHERE_LIGHTS = (Sphere, SphereKaris, SphereQuad4, SphereQuad16, SphereQuad64)
