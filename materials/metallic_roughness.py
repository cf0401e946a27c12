from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import column, dot, half_vector
from .cook_torrance import CookTorrance


class MetallicRoughness(BrdfModule):
    """glTF 2.0's metallic-roughness BRDF (the specification's Appendix B), one term that
    returns its own colour, f N.L. ``combine`` chooses how Schlick's Fresnel joins the
    diffuse base / pi and the specular D Vis (s = (1 - V.H)^5):

    - ``mix``, Appendix B's definition: mix(dielectric, metal, metallic), dielectric =
      (1 - F_d) base / pi + F_d D Vis with F_d = 0.04 + 0.96 s (fresnel_mix, ior 1.5), metal =
      (base + (1 - base) s) D Vis (conductor_fresnel);
    - ``lerp_f0``, its implementation notes (Khronos's Sample Viewer): F = F0 + (1 - F0) s with
      F0 = lerp(0.04, base, metallic), f = (1 - F) c_diff / pi + F D Vis, c_diff = (1 -
      metallic) base. Equal to ``mix`` at metallic 0 and 1; between, its diffuse is (1 - F0) /
      0.96 of the definition's (0.6 at metallic 0.5, base 0.8);
    - ``filament``: ``lerp_f0`` without the diffuse's 1 - F, as Filament's direct light (and
      three.js's before it took glTF's fresnel_mix: the pinned 0.187 computes ``mix``,
      tests/web/test_gltf_three.py); 4 % brighter on a dielectric at normal incidence.

    D and Vis the GGX distribution and height-correlated Smith visibility of Cook-Torrance
    (the same snippets: ggxPiD, cook_torrance_view.glsl), alpha = roughness^2. The base
    colour is the material's Kd (uniform, texture or vertex colour). Unlike the course's
    models it carries the Lambert diffuse's 1/pi, as glTF and engines do: a glTF light's
    intensity (candela, lux) is then the radiance it brings. Use it as the specular term with
    no diffuse term: its diffuse is inside. The defaults are glTF's (metallic 1, roughness 1).

    Under an ambient light of colour E (an irradiance, as three.js's AmbientLight) it
    reflects E (1 - metallic) base / pi, the Lambert part of the definition without its
    Fresnel (glTF defines no ambient light; three.js's RE_IndirectDiffuse_Physical takes
    this times 1 - its DFG table's specular albedo, docs/gltf.md), times an occlusion
    map's 1 + strength (R - 1); its Ka is its emission (glTF's emissiveFactor), added once,
    not occluded.
    """

    name = "metallic_roughness"
    title = "glTF metallic-roughness"
    summary = "mix(dielectric, metal, metallic): Lambert / pi + GGX, Schlick F (glTF 2.0)"
    role = "specular"
    returns = "vec3"
    function = "metallicRoughness"
    view_function = "cookTorranceView"
    view_type = "CookTorranceView"
    view_params = ("roughness",)
    departures = CookTorrance.departures + (
        "at V = -L (no half vector) V.H = 0: the dielectric's Fresnel is 1 and its diffuse 0",)
    needs = frozenset({Need.N, Need.L, Need.V, Need.H})
    options = {"combine": ("mix", "lerp_f0", "filament")}
    # an ambient light's irradiance E, reflected by the diffuse part: E (1 - metallic) base
    # / pi (metallic_roughness_ambient.glsl); its Ka is its emission, added beside it
    ambient_function = "metallicRoughnessAmbient"
    ambient_params = ("metallic",)
    params = (
        Param("roughness", "float", 1.0, 0.0, 1.0, "perceptual roughness (alpha = roughness^2)"),
        Param("metallic", "float", 1.0, 0.0, 1.0, "metalness: 0 a dielectric, 1 a metal"),
    )

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """Cook-Torrance's GGX (Filament's form, its default) and view terms, the option's
        metallicRoughnessCombine, then its own."""
        return ["cook_torrance_filament", "cook_torrance_view",
                *(f"metallic_roughness_{option}" for _, option in options), "metallic_roughness"]

    @classmethod
    def kinks(cls, N: np.ndarray, V: np.ndarray, **params: Any
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Cook-Torrance's: the specular lobe's (the diffuse part is smooth above the horizon)."""
        return CookTorrance.kinks(N, V, roughness=params["roughness"])

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  roughness: np.ndarray | float = 1.0, metallic: np.ndarray | float = 1.0,
                  base: np.ndarray | None = None) -> np.ndarray:
        """float64 reference (n, 3) of f N.L in the ``combine`` option's form, D Vis N.L from
        :meth:`CookTorrance.reference` with F = 1 (F0 = 1) divided by its pi. ``base``: the
        base colour per sample (n, 3), or white."""
        combine = dict(cls.resolve_options(options))["combine"]
        n = len(N)
        base = np.ones((n, 3)) if base is None else np.broadcast_to(
            np.asarray(base, np.float64), (n, 3))
        m = column(metallic, n)[:, None]
        specular = CookTorrance.reference(N, L, V, precision=precision, roughness=roughness,
                                          f0=1.0)[:, None] / np.pi
        voh = np.clip(dot(V, half_vector(L, V)), 0.0, 1.0)
        s = ((1.0 - voh) ** 5)[:, None]
        diffuse = np.clip(dot(N, L), 0.0, 1.0)[:, None] / np.pi
        if combine == "mix":
            f_d = 0.04 + 0.96 * s
            dielectric = (1.0 - f_d) * base * diffuse + f_d * specular
            metal = (base + (1.0 - base) * s) * specular
            return (1.0 - m) * dielectric + m * metal
        f0 = 0.04 * (1.0 - m) + m * base
        F = f0 + (1.0 - f0) * s
        c_diff = (1.0 - m) * base
        return (c_diff * diffuse if combine == "filament" else (1.0 - F) * c_diff * diffuse) \
            + F * specular

    @classmethod
    def ambient_reference(cls, base: np.ndarray, metallic: np.ndarray | float = 1.0
                          ) -> np.ndarray:
        """float64 reference of metallicRoughnessAmbient: what it reflects of an ambient
        light per unit of irradiance, (1 - metallic) base / pi."""
        m = np.atleast_1d(np.asarray(metallic, np.float64))[:, None]
        return (1.0 - m) * np.asarray(base, np.float64) / np.pi

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision, base: np.ndarray | None = None) -> np.ndarray:
        """Absolute error (n, 3) of its own arithmetic: D Vis as Cook-Torrance's
        (:meth:`CookTorrance.relative_error`, Schlick's Fresnel included), the two
        Fresnels' and the mix's products and sums (12u), relatively; flushed subnormals."""
        alpha = max(float(params["roughness"]) ** 2, CookTorrance.alpha_floor(p.name))
        rel = CookTorrance.relative_error({"distribution": "filament", "fresnel": "schlick"},
                                          N, L, V, {"roughness": params["roughness"]}, p)
        return np.abs(value) * (rel + 12.0 * p.u) + p.tiny * (0.5 / alpha ** 3 + 1.0)
