from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import column, dot, unit_or_zero


class OrenNayar(BrdfModule):
    """Matte microfacets (plaster, terracotta): D = N·L (a + b γ sinα tanβ) (course 4.3).

    Two forms of the same formula: ``trigfree`` uses the exact identity
    sinα·tanβ·cosφ = max(0, L·V − N·L N·V) / max(N·L, N·V); ``course`` writes
    acos, sin and tan as the course does.

    Default ``trigfree``, from ``shadergen accuracy`` (docs/accuracy.md): against
    the course's formula in float64 it is off by 1.7e-7 (highp) where ``course``
    is off by 2.4e-4 (GLSL's trig functions are only held to ~2^-11), and it is
    1.5-1.8x faster; it also has no acos to push past +-1 nor tan(acos(0)).
    """

    name = "oren_nayar"
    title = "Oren-Nayar"
    summary = "D = N.L (a + b max(0, cos phi) sin(alpha) tan(beta)), sigma2 = roughness^2"
    role = "diffuse"
    function = "orenNayar"
    view_function = "orenNayarView"
    view_type = "OrenNayarView"
    view_params = ("sigma2",)
    departures = ("a view below the horizon (N.V < 0, an interpolated normal at a silhouette) "
                  "is the grazing view in its azimuth: V' = unit(V - N (N.V)), N.V' = 0",)
    needs = frozenset({Need.N, Need.L, Need.V})
    options = {"form": ("trigfree", "course")}
    params = (Param("sigma2", "float", 0.3, 0.0, 1.0, "roughness sigma^2 (0: Lambert)"),)

    @classmethod
    def kinks(cls, N: np.ndarray, V: np.ndarray, **params: Any
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Where D is not smooth in L: theta_L = theta_V (alpha and beta swap, N.L = N.V)
        and gamma = 0 (L's projection at right angles to V's); an extended light's
        reference cuts its integral there."""
        nv = dot(N, V)
        return [(np.asarray(N, np.float64), nv), (unit_or_zero(V - N * nv[:, None]),
                                                  np.zeros(len(nv)))]

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  sigma2: np.ndarray | float = 0.3) -> np.ndarray:
        """float64 reference for both forms: the course's formula itself, with acos,
        the TBN projections, sin and tan evaluated in float64. Where the course's
        expression has no value it takes its limit: D = 0 when N.L <= 0 (the clamp
        multiplies a bounded term: N.L tan(beta) <= sin(theta_L)), and gamma = 0 when
        a projection vanishes (V or L along N, where tan(beta) = 0). A view below the
        horizon is the grazing view in its azimuth (the departure): V' = unit(V - N (N.V)),
        none at all (gamma = 0) for V along -N."""
        nl, nv = dot(N, L), dot(N, V)
        below = nv < 0.0
        V = np.where(below[:, None], unit_or_zero(V - N * nv[:, None]), V)
        nv = np.where(below, 0.0, nv)
        s2 = column(sigma2, len(nl))
        a = 1.0 - 0.5 * s2 / (s2 + 0.57)
        b = 0.45 * s2 / (s2 + 0.09)
        angle_l = np.arccos(np.clip(nl, -1.0, 1.0))
        angle_v = np.arccos(np.clip(nv, -1.0, 1.0))
        l_tb = unit_or_zero(L - N * nl[:, None])
        v_tb = unit_or_zero(V - N * nv[:, None])
        alpha = np.maximum(angle_l, angle_v)
        beta = np.minimum(angle_l, angle_v)
        lit = nl > 0.0
        # tan is evaluated only where N.L > 0, where beta < pi/2
        c = np.sin(alpha) * np.tan(np.where(lit, beta, 0.0))
        gamma = np.maximum(0.0, dot(v_tb, l_tb))
        return np.where(lit, np.clip(nl, 0.0, 1.0) * (a + b * gamma * c), 0.0)

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Oren-Nayar's own arithmetic adds: a, b and the products;
        in the ``course`` form also its trig calls."""
        u = p.u
        # a and b: a division and two sums each (7u); the ratio's division (5u); the
        # products and the sum (4u): 24u relative on D
        err = 24.0 * u * value
        if options.get("form") == "course":
            # c = sin(alpha) tan(beta) from acos: with trig error T per call,
            # dD <= b gamma T (2 + 2 / max(N.L, N.V))  (N.L tan(beta) <= 1, tan(beta)
            # <= 1/cos(beta) = 1/max(N.L, N.V)); the clamp of beta at 1.5703 changes D
            # only where max(N.L, N.V) < 5e-4, which that bound already covers
            s2 = params["sigma2"]
            b = 0.45 * s2 / (s2 + 0.09)
            nl, nv = dot(N, L), dot(N, V)
            big = np.maximum(np.maximum(nl, nv), 1e-30)
            err = err + np.where(nl > 0, b * p.trig * (2.0 + 2.0 / big), 0.0)
        return err
