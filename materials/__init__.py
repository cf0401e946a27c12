"""Built-in BRDFs (course 4.3) and the toon quantizer: one declaration + GLSL each."""

from __future__ import annotations

from .blinn_phong import BlinnPhong
from .cook_torrance import CookTorrance
from .lambert import Lambert
from .metallic_roughness import MetallicRoughness
from .minnaert import Minnaert
from .oren_nayar import OrenNayar
from .phong import Phong
from .toon import Toon

BUILTIN_DIFFUSE = (Lambert, Minnaert, OrenNayar)
BUILTIN_SPECULAR = (Phong, BlinnPhong, CookTorrance, MetallicRoughness)
BUILTIN_QUANTIZERS = (Toon,)

__all__ = [
    "BlinnPhong", "CookTorrance", "Lambert", "MetallicRoughness", "Minnaert", "OrenNayar", "Phong", "Toon",
    "BUILTIN_DIFFUSE", "BUILTIN_SPECULAR", "BUILTIN_QUANTIZERS",
]
