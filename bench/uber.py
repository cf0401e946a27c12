"""The über-shader contender: its sources and the switches that pick a scene's terms."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import shadergen as sg

HERE = Path(__file__).resolve().parent
MAX_LIGHTS = 8  # the #define in uber.frag

DIFFUSE = {None: 0, "lambert": 1, "minnaert": 2, "oren_nayar": 3}
SPECULAR = {None: 0, "phong": 1, "blinn_phong": 2, "cook_torrance": 3}
#: the formula variants the über-shader implements: the generator's defaults
SUPPORTED_OPTIONS = {
    "oren_nayar": (("form", "trigfree"),),
    "blinn_phong": (("normalization", "none"),),
    "cook_torrance": (("distribution", "filament"), ("fresnel", "schlick")),
}


def sources() -> tuple[str, str]:
    return ((HERE / "uber.vert").read_text(encoding="utf-8"),
            (HERE / "uber.frag").read_text(encoding="utf-8"))


def switches(material: sg.Material, lights: sg.LightSet) -> dict[str, Any]:
    """The run-time choices: which BRDFs, toon or not, how many lights of each kind."""
    structure = material.structure
    for term in (structure.diffuse, structure.specular):
        if term is not None and term[1] != SUPPORTED_OPTIONS.get(term[0], ()):
            raise ValueError(f"the über-shader has only the default variants; got {term}")
    if structure.kd_source != "uniform":
        raise ValueError("the über-shader reads Kd from uKd only")
    counts = dict(lights.counts)
    for kind, n in counts.items():
        if n > MAX_LIGHTS:
            raise ValueError(f"{n} {kind} lights: the über-shader loops over at most "
                             f"{MAX_LIGHTS}")
    return {
        "uDiffuseModel": DIFFUSE[structure.diffuse[0] if structure.diffuse else None],
        "uSpecularModel": SPECULAR[structure.specular[0] if structure.specular else None],
        "uToon": int(structure.quantizer == "toon"),
        **{f"u{kind.capitalize()}Count": counts.get(kind, 0)
           for kind in ("ambient", "directional", "positional", "spot")},
    }
