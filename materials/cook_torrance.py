from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.glsl import CONSTANTS_BY_NAME
from shadergen.modules import BrdfModule, Call, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import column, dot, half_vector, half_vector_planes


class CookTorrance(BrdfModule):
    """Microfacet specular: GGX distribution, height-correlated Smith visibility,
    Fresnel from F0. S = π · D · Vis · F · N·L (the π because the course's
    Lambert carries no 1/π either).

    ``distribution``: ``filament`` writes GGX as k = α / (1 − NoH² + (NoH·α)²),
    D = k²/π with 1 − NoH² as |N × H|²; ``plain`` as α² / (π (NoH²(α² − 1) + 1)²).
    ``fresnel``: ``schlick`` F0 + (1 − F0)(1 − V·H)^5; ``exact`` the dielectric
    Fresnel equation with the index of refraction that gives F0.

    Defaults from ``shadergen accuracy`` (docs/accuracy.md): ``filament``, since the
    plain form's NoH²(α² − 1) + 1 cancels near the peak (max error 5e-4 against
    2e-6 in highp; 0.8 against 0.035 in mediump) and it is not faster; ``schlick``,
    computed as accurately as ``exact`` and 8-28 % faster. Schlick departs from
    the dielectric equations by at most 0.036 in F for glass and plastics
    (F0 = 0.04), more towards grazing at high F0, where no dielectric formula
    describes a metal anyway.
    """

    name = "cook_torrance"
    title = "Cook-Torrance"
    summary = "S = pi * D_GGX * Vis_Smith * F * N.L (microfacets)"
    role = "specular"
    function = "cookTorrance"
    view_function = "cookTorranceView"
    view_type = "CookTorranceView"
    view_params = ("roughness",)
    departures = ("N.V below 0 (an interpolated normal at a silhouette) is clamped to 0, a "
                  "grazing view", "S = 0 unless N.H > 0 and V.H > 0 (Walter et al.'s characteristic "
                  "functions)", "alpha = max(roughness^2, MIN_GGX_ALPHA)")
    needs = frozenset({Need.N, Need.L, Need.V, Need.H})
    lobe_width = Call("cookTorranceWidth", "roughness")
    options = {"distribution": ("filament", "plain"), "fresnel": ("schlick", "exact")}
    params = (
        Param("roughness", "float", 0.4, 0.0, 1.0, "perceptual roughness (alpha = roughness^2)"),
        Param("f0", "float", 0.04, 0.0, 1.0, "reflectance at normal incidence"),
    )

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """The options' files, then GGX's view terms (cook_torrance_view.glsl, which the
        metallic-roughness BRDF shares), then cookTorrance itself."""
        return [f"cook_torrance_{option}" for _, option in options] + \
            ["cook_torrance_view", "cook_torrance"]

    @classmethod
    def alpha_floor(cls, precision: str) -> float:
        """The smallest GGX alpha of the model (Filament's floors, fp32 and fp16)."""
        return float(CONSTANTS_BY_NAME["MIN_GGX_ALPHA"].value(precision))

    @classmethod
    def fresnel(cls, c: np.ndarray, f0: np.ndarray, option: str) -> np.ndarray:
        """F(V.H) in float64: Schlick's polynomial, or the exact dielectric Fresnel
        equation (Cook & Torrance 1982) for eta = (1 + sqrt F0) / (1 - sqrt F0)."""
        if option == "schlick":
            return f0 + (1.0 - f0) * (1.0 - c) ** 5
        r = np.sqrt(f0)
        with np.errstate(divide="ignore", invalid="ignore"):
            eta = (1.0 + r) / (1.0 - r)
            g = np.sqrt(eta * eta + c * c - 1.0)
            t = (c * (g + c) - 1.0) / (c * (g - c) + 1.0)
            f = 0.5 * (g - c) ** 2 / (g + c) ** 2 * (1.0 + t * t)
        # F0 = 1 (eta = inf) reflects everything; F0 = 0 (eta = 1) nothing
        return np.where(r >= 1.0, 1.0, np.where(r <= 0.0, 0.0, f))

    @classmethod
    def kinks(cls, N: np.ndarray, V: np.ndarray, **params: Any
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Where S changes fast in L (an extended light's reference cuts its integral
        there): the cuts of a lobe of H of width 2 alpha (_reference.half_vector_planes),
        and N.L = alpha, where the Smith visibility bends above the horizon (Lambda_L =
        N.V sqrt(N.L^2 (1 - alpha^2) + alpha^2) has its branch points at N.L = +-i alpha /
        sqrt(1 - alpha^2)); only where N.V < 2/3, a lobe low enough to reach it (without
        the cut a tube straddling the horizon at N.V = 0.11 changed by 2e-6 on doubling
        the nodes, with it by 2e-8)."""
        alpha = np.maximum(np.asarray(params["roughness"], np.float64) ** 2, 1e-4)
        N = np.asarray(N, np.float64)
        nv = dot(N, V)
        alpha_n = np.broadcast_to(alpha, nv.shape)
        # a zero normal is no plane
        smith = (np.where((nv < 2.0 / 3.0)[:, None], N, 0.0), np.minimum(alpha_n, 1.0))
        return [*half_vector_planes(N, V, 2.0 * alpha), smith]

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  roughness: np.ndarray | float = 0.4, f0: np.ndarray | float = 0.04
                  ) -> np.ndarray:
        """float64 reference for both distributions (they write the same GGX):
        S = pi D Vis F N.L with alpha = max(roughness^2, the model's floor), the
        height-correlated Smith visibility and the option's Fresnel.

        N.V is clamped to [0, 1] (a view below the horizon counts as grazing). The
        microfacet characteristic functions (Walter et al. 2007) make S = 0 unless
        N.H > 0 and V.H > 0: so V = -L (no half vector) reflects nothing. At N.L = 0
        S = 0: the light brings no irradiance (the limit along N.L -> 0 at fixed N.V).
        """
        fresnel = dict(cls.resolve_options(options))["fresnel"]
        n = len(N)
        alpha = np.maximum(column(roughness, n) ** 2, cls.alpha_floor(precision))
        a2 = alpha * alpha
        H = half_vector(L, V)
        nol = np.clip(dot(N, L), 0.0, 1.0)
        nov = np.clip(dot(N, V), 0.0, 1.0)
        noh, voh = dot(N, H), dot(V, H)
        nxh = np.cross(N, H)
        # 1 - NoH^2 as |N x H|^2, exact in float64 too (0 only where H = 0: unlit below)
        with np.errstate(divide="ignore"):
            d = a2 / (np.pi * (np.einsum("ij,ij->i", nxh, nxh) + noh * noh * a2) ** 2)
        lam_v = nol * np.sqrt(nov * nov * (1.0 - a2) + a2)
        lam_l = nov * np.sqrt(nol * nol * (1.0 - a2) + a2)
        lit = (nol > 0.0) & (noh > 0.0) & (voh > 0.0)
        f = cls.fresnel(np.clip(voh, 0.0, 1.0), column(f0, n), fresnel)
        with np.errstate(divide="ignore", invalid="ignore"):
            vis = np.where(lit, 0.5 / (lam_v + lam_l), 0.0)
            return np.where(lit, np.pi * d * vis * f * nol, 0.0)

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Cook-Torrance's own arithmetic adds: D, Vis and F relatively
        (:meth:`relative_error`), flushed subnormals, and the exact Fresnel's cancellation."""
        u = p.u
        # a D (or F Vis) below the smallest normal may be flushed to 0 before it is
        # multiplied by the other, at most pi / (pi alpha^2) x 0.5 / alpha
        alpha = max(float(params["roughness"]) ** 2, cls.alpha_floor(p.name))
        err = value * cls.relative_error(options, N, L, V, params, p) \
            + p.tiny * 0.5 / alpha ** 3
        if options.get("fresnel") == "exact":
            # rs = (c/eta - ct) / (c/eta + ct) cancels (F0 -> 0: ct -> c): rs and rp are
            # off by ~4u absolutely, so F = (rs^2 + rp^2)/2 by 8u sqrt(2F) + 16u^2; S is
            # pi D Vis N.L times that (the reference at F = 1, i.e. F0 = 1)
            unit_f = cls.unit_fresnel(N, L, V, params, options, p)
            f = np.clip(value / np.maximum(unit_f, 1e-300), 0.0, 1.0)
            err = err + unit_f * (8.0 * u * np.sqrt(2.0 * f) + 16.0 * u * u)
        return err

    @classmethod
    def unit_fresnel(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray,
                     params: Mapping[str, Any], options: Mapping[str, str], p: Precision
                     ) -> np.ndarray:
        """pi D Vis N.L: Cook-Torrance's S with F = 1 (F0 = 1 gives F = 1 in both forms)."""
        return cls.reference(N, L, V, options=options, precision=p.name,
                             **{**params, "f0": 1.0})

    @classmethod
    def relative_error(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                       V: np.ndarray, params: Mapping[str, Any], p: Precision) -> np.ndarray:
        """Relative error of S from D's, Vis's and F's own arithmetic."""
        u = p.u
        alpha = max(params["roughness"] ** 2, cls.alpha_floor(p.name))
        # Vis: two sqrt (5u), 8 products and sums, a division (5u): 20u. Fresnel:
        # Schlick 6 ops (6u); the exact equations two sqrt, three divisions, ~12 ops: 40u
        # (and an absolute part, see error_budget)
        rel = 20.0 * u + (40.0 if options.get("fresnel") == "exact" else 6.0) * u
        if options.get("distribution") == "plain":
            # d = NoH^2 (a^2 - 1) + 1 cancels: NoH is off by VECTOR (lengths of N and H
            # included), so d is off by 2 VECTOR + 3u absolutely while d >= a^2 near the
            # peak: D = a^2 / (pi d^2) is off by 2 (2 VECTOR + 3u) / d relatively
            H = half_vector(L, V)
            noh = np.clip(dot(N, H), 0.0, 1.0)
            a2 = alpha * alpha
            d = noh * noh * (a2 - 1.0) + 1.0
            rel = rel + 2.0 * (2.0 * p.vector + 3.0 * u) / d + 8.0 * u
        else:
            # |N x H|^2 + (NoH a)^2: a sum of two positive terms (no cancellation, and
            # homogeneous in |N|, |H|): 6u; the division 5u, squared: 2 (11u) + u
            rel = rel + 23.0 * u
        return np.asarray(rel, dtype=np.float64)
