"""Deferred shading composed from the same modules as forward pairs.

A scene's materials draw their values into a G-buffer (``layout``: only what their
lighting reads), then lighting programs add each light's contribution, read from
it, into a float target. Lights without a range (ambient, directional, and point
and spot lights of the course's unbounded form) are one full-screen pass; a light
with a range is drawn over its screen-space bounds only (a scissor). Each lighting
program is the forward fragment of one material under its lights, rebound to the
G-buffer (``programs``): the modules' GLSL is never written twice.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from .. import __version__
from ..api_checks import check_bool_argument
from ..compose.forms import parse_form
from ..compose.interface import Interface
from ..compose.light_budget import check_light_counts
from ..compose.limits import check_limits
from ..compose.pair import _entry
from ..errors import UserError, unknown_name
from ..lightset import Light, LightCounts, LightSet
from ..material import MaterialStructure
from ..registry import DEFAULT_REGISTRY, Registry
from .layout import FORMATS, Layout, check_format
from .geometry import geometry_program
from .programs import DeferredProgram, check_target, layout_for, lighting_program

__all__ = ["FORMATS", "PIPELINES", "VOLUMES", "DeferredProgram", "DeferredSet", "Layout", "check_format",
           "check_pipeline", "compose_deferred",
           "light_range", "split_lights"]


PIPELINES = ("forward", "deferred")
#: how a bounded light's pass covers its pixels: the screen rectangle of its sphere
#: (a scissor over a full-screen triangle), or a proxy sphere mesh's back faces
VOLUMES = ("scissor", "sphere")


def check_pipeline(name: str) -> str:
    if name not in PIPELINES:
        raise unknown_name("pipeline", name, PIPELINES)
    return name


def light_range(light: Light) -> float | None:
    """A bounded light's range (the distance past which it brings nothing), else None."""
    name = getattr(light.module, "range_param", "")  # "" or absent: it reaches everywhere
    return float(light.params[name]) if name else None  # type: ignore[arg-type]


def split_lights(lights: LightSet) -> tuple[LightSet | None, tuple[Light, ...]]:
    """The lights of the full-screen pass (as one set) and the bounded ones."""
    screen = tuple(item for item in lights.lights if light_range(item) is None)
    bounded = tuple(item for item in lights.lights if light_range(item) is not None)
    return (LightSet(screen, lights.registry) if screen else None), bounded


@dataclass(frozen=True)
class DeferredSet:
    """Every program a scene's deferred frame runs, and the G-buffer they share."""

    layout: Layout
    structures: tuple[MaterialStructure, ...]
    geometry: tuple[DeferredProgram, ...]  # by material id
    #: the full-screen pass of each material (None: it takes nothing from those lights)
    screen: tuple[DeferredProgram | None, ...]
    #: per bounded light kind, each material's program for one light of that kind
    volumes: dict[str, tuple[DeferredProgram | None, ...]]
    #: the same, drawn over a proxy sphere (volumes="sphere"; empty otherwise)
    spheres: dict[str, tuple[DeferredProgram | None, ...]] = field(default_factory=dict)

    def material_id(self, structure: MaterialStructure) -> int:
        return self.structures.index(structure)

    @property
    def programs(self) -> list[DeferredProgram]:
        out = list(self.geometry) + [p for p in self.screen if p is not None]
        for per in (*self.volumes.values(), *self.spheres.values()):
            out += [p for p in per if p is not None]
        return out

    def manifest(self, program: DeferredProgram) -> dict[str, Any]:
        """What another program needs to run ``program`` (docs/manifest.md's shape)."""
        return {
            "manifest_version": 2,
            "shadergen": __version__,
            "pipeline": "deferred",
            "name": program.name,
            "key": program.key,
            "title": program.title,
            "role": program.role,
            "material_id": program.material,
            "lights": {kind: n for kind, n in program.lights},
            "gbuffer": self.layout.describe(),
            "attributes": [_entry(v) for v in program.attributes],
            "varyings": [_entry(v) for v in program.varyings],
            "uniforms": [_entry(v) for v in program.uniforms],
            "outputs": [{"name": v.name, "type": v.glsl_type, "location": v.location,
                         "meaning": v.meaning} for v in program.outputs],
            "blending": ("none (depth test LESS)" if program.role == "geometry" else
                         "additive (ONE, ONE) into an RGBA float target"
                         + ("" if self.layout.format == "precise" else
                            " (RGBA16F here: clamp the sum at 65504 when reading it, as a "
                            "float16 blend past it may be +inf)")),
        }


def compose_deferred(structures: Sequence[MaterialStructure], lights: LightSet,
                     target: str = "glsl330", gbuffer: str = "precise",
                     registry: Registry = DEFAULT_REGISTRY,
                     light_loops: bool = False, volumes: str = "scissor",
                     light_form: str | None = None,
                     allow_over_limits: bool = False) -> DeferredSet:
    """The G-buffer layout and programs for ``structures`` (distinct, in the order
    their material ids take) under ``lights``. ``light_form`` (compose's; default
    ``auto``, or ``loops`` with ``light_loops``) writes the full-screen pass's lights;
    a volume program has one light. Every program is held to the target's limits as a
    forward pair is (compose/limits.py: the full-screen pass's light uniforms are all
    in one program), unless ``allow_over_limits``."""
    form = parse_form(light_form) if light_form is not None else \
        "loops" if light_loops else "auto"
    allow_over_limits = check_bool_argument(allow_over_limits, "allow_over_limits")
    check_format(gbuffer)
    check_target(target)
    unique = tuple(dict.fromkeys(structures))
    mapped = next((m for m in unique if m.maps), None)
    if mapped is not None:  # their values change per fragment: the layout has no room yet
        maps = ", ".join(mapped.maps)
        raise UserError(f"deferred shading does not carry a material's maps ({maps}) "
                        "through the G-buffer yet: draw it forward")
    covered = next((m for m in unique if m.alpha_mode != "opaque"), None)
    if covered is not None:  # a G-buffer holds one surface a pixel
        raise UserError(f"deferred shading draws opaque materials only, not alpha mode "
                        f"{covered.alpha_mode!r}: draw it forward")
    counts: LightCounts = lights.counts
    screen_set, bounded = split_lights(lights)
    if screen_set is not None:  # before anything is composed, as forward's pre-check
        lit = any(m.diffuse is not None or m.specular is not None for m in unique)
        check_light_counts(screen_set.counts, registry, target, allow_over_limits, lit)
    layout = layout_for(list(unique), counts, target, gbuffer, registry)
    geometry = tuple(geometry_program(m, i, counts, target, layout, registry)
                     for i, m in enumerate(unique))
    screen = tuple(lighting_program(m, i, screen_set.counts, target, layout, registry,
                                    form, "screen") if screen_set else None
                   for i, m in enumerate(unique))
    if volumes not in VOLUMES:
        raise unknown_name("light volume", volumes, VOLUMES)
    kinds = list(dict.fromkeys(item.kind for item in bounded))

    def per_kind(proxy: bool) -> dict[str, tuple[DeferredProgram | None, ...]]:
        return {kind: tuple(lighting_program(m, i, ((kind, 1),), target, layout, registry,
                                             "unrolled", "volume", registry.light(kind), proxy)
                            for i, m in enumerate(unique)) for kind in kinds}

    # the scissor programs also draw a sphere that reaches the camera's near plane
    out = DeferredSet(layout, unique, geometry, screen, per_kind(False),
                      per_kind(True) if volumes == "sphere" else {})
    if not allow_over_limits:
        for program in out.programs:
            check_limits(Interface(program.attributes, program.varyings,
                                   tuple(u for u in program.uniforms if u.stage == "vertex"),
                                   tuple(u for u in program.uniforms if u.stage != "vertex")),
                         target, f"the deferred program {program.name}")
    return out
