from __future__ import annotations

from shadergen.modules import BrdfModule, Need
from shadergen.params import Param


class OrenNayar(BrdfModule):
    """Matte microfacets (plaster, terracotta): D = N·L (a + b γ sinα tanβ) (course 4.3).

    Two forms of the same formula: ``trigfree`` uses the exact identity
    sinα·tanβ·cosφ = max(0, L·V − N·L N·V) / max(N·L, N·V); ``course`` writes
    acos, sin and tan as the course does.
    """

    name = "oren_nayar"
    title = "Oren-Nayar"
    summary = "D = N.L (a + b max(0, cos phi) sin(alpha) tan(beta)), sigma2 = roughness^2"
    role = "diffuse"
    function = "orenNayar"
    needs = frozenset({Need.N, Need.L, Need.V})
    options = {"form": ("trigfree", "course")}
    params = (Param("sigma2", "float", 0.3, 0.0, 1.0, "roughness sigma^2 (0: Lambert)"),)
