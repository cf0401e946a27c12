from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from shadergen.modules import BrdfModule, Call, Need
from shadergen.params import Param
from shadergen.precision import Precision

from ._reference import dot, exponent, half_vector, half_vector_planes, power


class BlinnPhong(BrdfModule):
    """Half-vector highlight: S = norm(ns) · (N·H)^ns (course 4.3).

    ``normalization``: ``none`` is the course's formula; ``approx`` multiplies by
    (ns + 8) / (8π) and ``exact`` by the exact energy-conserving factor
    (ns + 2)(ns + 4) / (8π (2^(−ns/2) + ns)), so the highlight keeps its energy
    as ns changes.

    Default ``none``, from ``shadergen accuracy`` (docs/accuracy.md): the three
    are computed equally accurately (pow dominates) and ``none`` is never slower;
    it is also the course's formula, so Ks keeps its meaning of peak colour. The
    normalised options are different models, not more accurate ones: pick
    ``exact`` to conserve energy (it does, exactly; ``approx`` is off by up to
    7.5 %, at ns = 8), at about the same cost as ``approx``.
    """

    name = "blinn_phong"
    title = "Blinn-Phong"
    summary = "S = norm(ns) * pow(clamp(N.H, 0, 1), ns)"
    role = "specular"
    function = "blinnPhong"
    departures = ("no highlight unless N.L > 0: the textbook (N.H)^ns lights a surface from a "
                  "light behind it",)
    needs = frozenset({Need.N, Need.L, Need.H})
    lobe_width = Call("blinnPhongWidth", "ns")
    options = {"normalization": ("none", "approx", "exact")}
    params = (Param("ns", "float", 32.0, 0.0, 1e6, "shininess exponent"),)

    @classmethod
    def normalization(cls, ns: np.ndarray, option: str) -> np.ndarray:
        """The factor each ``normalization`` option multiplies by, in float64."""
        if option == "none":
            return np.ones_like(ns)
        if option == "approx":
            return (ns + 8.0) / (8.0 * np.pi)
        return (ns + 2.0) * (ns + 4.0) / (8.0 * np.pi * (np.exp2(-0.5 * ns) + ns))

    @classmethod
    def kinks(cls, N: np.ndarray, V: np.ndarray, **params: Any
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Where S changes fast in L: the cuts of a lobe of H of width 2 / sqrt(ns + 2)
        (_reference.half_vector_planes; an extended light's reference cuts its integral
        there)."""
        width = 2.0 / np.sqrt(np.asarray(params["ns"], np.float64) + 2.0)
        return half_vector_planes(N, V, width)

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  ns: np.ndarray | float = 32.0) -> np.ndarray:
        """float64 reference: S = norm(ns) (N.H)^ns, N.H clamped to [0, 1], with the
        option's own normalization factor, both of ns clamped as the shader clamps it
        (``exponent``); no highlight unless N.L > 0, none at V = -L (no half vector)."""
        option = dict(cls.resolve_options(options))["normalization"]
        H = half_vector(L, V)
        x = np.clip(dot(N, H), 0.0, 1.0)
        n = exponent(ns, len(x), precision)
        s = cls.normalization(n, option) * power(x, n)
        return np.where(dot(N, L) > 0.0, s, 0.0)

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision) -> np.ndarray:
        """Absolute error Blinn-Phong's own arithmetic adds: pow's, the
        normalization's, and a pow result flushed to 0 before it is scaled."""
        u = p.u
        # normalization: approx 2 ops (3u); exact exp2 (6u), 3 sums, 3 products and a
        # division (5u): 14u
        option = options.get("normalization", "none")
        norm = {"none": 0.0, "approx": 3.0, "exact": 14.0}[option]
        factor = cls.normalization(np.asarray(float(params["ns"])), option)
        # a pow result below the smallest normal may be flushed to 0 before the
        # normalization multiplies it
        return value * (p.pow_rel(params["ns"], value) + norm * u) + p.tiny * factor
