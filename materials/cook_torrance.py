from __future__ import annotations

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param


class CookTorrance(BrdfModule):
    """Microfacet specular: GGX distribution, height-correlated Smith visibility,
    Fresnel from F0. S = π · D · Vis · F · N·L (the π because the course's
    Lambert carries no 1/π either).

    ``distribution``: ``filament`` writes GGX as k = α / (1 − NoH² + (NoH·α)²),
    D = k²/π with 1 − NoH² as |N × H|²; ``plain`` as α² / (π (NoH²(α² − 1) + 1)²).
    ``fresnel``: ``schlick`` F0 + (1 − F0)(1 − V·H)^5; ``exact`` the dielectric
    Fresnel equation with the index of refraction that gives F0.
    """

    name = "cook_torrance"
    title = "Cook-Torrance"
    summary = "S = pi * D_GGX * Vis_Smith * F * N.L (microfacets)"
    role = "specular"
    function = "cookTorrance"
    needs = frozenset({Need.N, Need.L, Need.V, Need.H})
    options = {"distribution": ("filament", "plain"), "fresnel": ("schlick", "exact")}
    params = (
        Param("roughness", "float", 0.4, 0.0, 1.0, "perceptual roughness (alpha = roughness^2)"),
        Param("f0", "float", 0.04, 0.0, 1.0, "reflectance at normal incidence"),
    )
