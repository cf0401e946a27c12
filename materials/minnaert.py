from __future__ import annotations

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param


class Minnaert(BrdfModule):
    """Rough at small scale, darkened at the limb: D = (N·L · N·V)^m (course 4.3)."""

    name = "minnaert"
    title = "Minnaert"
    summary = "D = pow(N.L * N.V, m)"
    role = "diffuse"
    function = "minnaert"
    needs = frozenset({Need.N, Need.L, Need.V})
    params = (Param("m", "float", 0.5, 0.0, 8.0, "limb darkening exponent (0: flat)"),)
