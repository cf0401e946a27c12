from __future__ import annotations

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param


class BlinnPhong(BrdfModule):
    """Half-vector highlight: S = norm(ns) · (N·H)^ns (course 4.3).

    ``normalization``: ``none`` is the course's formula; ``approx`` multiplies by
    (ns + 8) / (8π) and ``exact`` by the exact energy-conserving factor
    (ns + 2)(ns + 4) / (8π (2^(−ns/2) + ns)), so the highlight keeps its energy
    as ns changes.
    """

    name = "blinn_phong"
    title = "Blinn-Phong"
    summary = "S = norm(ns) * pow(clamp(N.H, 0, 1), ns)"
    role = "specular"
    function = "blinnPhong"
    needs = frozenset({Need.N, Need.L, Need.H})
    options = {"normalization": ("none", "approx", "exact")}
    params = (Param("ns", "float", 32.0, 0.0, 1e6, "shininess exponent"),)
