from __future__ import annotations

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param


class Phong(BrdfModule):
    """Mirror-like highlight: S = (R_V · L)^ns with R_V = reflect(−V, N) (course 4.3)."""

    name = "phong"
    title = "Phong"
    summary = "S = pow(clamp(reflect(-V, N).L, 0, 1), ns)"
    role = "specular"
    function = "phong"
    needs = frozenset({Need.N, Need.L, Need.V})
    params = (Param("ns", "float", 32.0, 0.0, 1e6, "shininess exponent"),)
