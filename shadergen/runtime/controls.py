"""What the viewer's keys do, kept apart from the window so it can be tested headless.

Cycling an object's BRDF changes the material's structure, so the next frame
uses another program (compiled once per structure, then reused). Changing a
parameter only changes a uniform value: no program is compiled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import UserError
from ..maps import METALLIC_ROUGHNESS
from ..material import Material, material
from ..params import Param, Value
from .scene import Scene, SceneObject

#: what "cycle BRDF" steps through: (title, diffuse, specular, toon)
PRESETS: tuple[tuple[str, str | None, str | None, bool], ...] = (
    ("Lambert", "lambert", None, False),
    ("Minnaert", "minnaert", None, False),
    ("Oren-Nayar", "oren_nayar", None, False),
    ("Phong", "lambert", "phong", False),
    ("Blinn-Phong", "lambert", "blinn_phong", False),
    ("Cook-Torrance", "lambert", "cook_torrance", False),
    ("Toon", "lambert", "blinn_phong", True),
    ("glTF metallic-roughness", None, METALLIC_ROUGHNESS, False),
)


@dataclass(frozen=True)
class Tunable:
    """A parameter of the selected material that the arrow keys change."""

    param: Param
    value: float

    def stepped(self, steps: int) -> float:
        p = self.param
        if math.isinf(p.high) or p.high > 100.0 * max(p.low, 1.0):  # ns: a factor per step
            return min(p.high, max(p.low, max(self.value, 1.0) * 1.25 ** steps))
        return min(p.high, max(p.low, round(self.value + steps * (p.high - p.low) / 20.0, 6)))


def describe(mat: Material) -> str:
    parts = [t.module.title for t in (mat.diffuse, mat.specular) if t is not None]
    if mat.quantizer is not None:
        parts.append(mat.quantizer.title)
    return " + ".join(parts) or "no BRDF"


def tunables(mat: Material) -> list[Tunable]:
    """The float parameters of the material's terms, in declaration order."""
    pairs: list[tuple[Param, Value]] = []
    for term in (mat.diffuse, mat.specular):
        if term is not None:
            pairs += [(p, term.params[p.name]) for p in term.module.params]
    if mat.quantizer is not None:
        pairs += [(p, mat.quantizer_params[p.name]) for p in mat.quantizer.params]
    return [Tunable(p, v) for p, v in pairs if isinstance(v, float)]


class Controls:
    """Selection and live edits of a scene's objects."""

    def __init__(self, scene: Scene) -> None:
        if not scene.objects:
            raise UserError("the scene has no objects to control")
        self.scene = scene
        self.selected = 0
        self.param_index = 0
        #: each object's material as the scene gave it: the preset of its own model
        #: brings its own values back (a glTF material's factors)
        self.given = [o.material for o in scene.objects]

    @property
    def object(self) -> SceneObject:
        return self.scene.objects[self.selected]

    def next_object(self, step: int = 1) -> None:
        self.selected = (self.selected + step) % len(self.scene.objects)
        self.param_index = 0

    def cycle_brdf(self, step: int = 1) -> None:
        """The next preset's diffuse/specular/toon, keeping the object's colours, maps
        (the metallic-roughness map only with its term), alpha, sides and samplers; the
        preset of the model the object was given brings that material back whole."""
        current = self.object.material
        index = next((i for i, p in enumerate(PRESETS) if p[1:] == _model(current)), -1)
        _, diffuse, specular, toon = PRESETS[(index + step) % len(PRESETS)]
        given = self.given[self.selected]
        self.param_index = 0
        if _model(given) == (diffuse, specular, toon):
            self.object.material = given
            return
        maps = {name: image for name, image in current.maps.items()
                if name != METALLIC_ROUGHNESS or specular == METALLIC_ROUGHNESS}
        colours = current.colours
        self.object.material = material(
            diffuse, specular, toon=toon, ka=colours["ka"], kd=colours["kd"],
            ks=colours["ks"], kd_source=current.kd_source, texture=current.texture,
            double_sided=current.double_sided, maps=maps, normal_scale=current.normal_scale,
            alpha_mode=current.alpha_mode, alpha=current.alpha,
            alpha_cutoff=current.alpha_cutoff,
            sampling={k: v for k, v in current.sampling.items()
                      if k == "texture" or k.removesuffix("_map") in maps},
            tangent_frame=current.tangent_frame,
            map_texcoords={name: 1 for name in current.second_texcoords if name in maps},
            occlusion_strength=current.occlusion_strength, registry=current.registry)

    def select_param(self, step: int = 1) -> None:
        count = len(tunables(self.object.material))
        self.param_index = (self.param_index + step) % count if count else 0

    def adjust(self, steps: int) -> None:
        """Change the selected parameter by ``steps``: a uniform write, no compilation."""
        items = tunables(self.object.material)
        if not items:
            return
        t = items[self.param_index % len(items)]
        self.object.material = self.object.material.with_params(**{t.param.name: t.stepped(steps)})

    def status(self) -> str:
        mat = self.object.material
        items = tunables(mat)
        text = f"{self.object.name}: {describe(mat)}"
        if items:
            t = items[self.param_index % len(items)]
            text += f", {t.param.name} = {t.value:g}"
        return text


def _model(m: Material) -> tuple[str | None, str | None, bool]:
    """(diffuse, specular, toon): a preset's model."""
    return (m.diffuse.module.name if m.diffuse else None,
            m.specular.module.name if m.specular else None, m.quantizer is not None)
