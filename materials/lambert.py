from __future__ import annotations

from shadergen.modules import BrdfModule, Need


class Lambert(BrdfModule):
    """Perfectly matte: D = N·L (course 4.3)."""

    name = "lambert"
    title = "Lambert"
    summary = "D = clamp(N.L, 0, 1)"
    role = "diffuse"
    function = "lambert"
    needs = frozenset({Need.N, Need.L})
