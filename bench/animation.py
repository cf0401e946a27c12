"""Recompilations during an animation: lights move and parameter values change
every frame; only the first frame may compile anything.

Each scene of the benchmark becomes a runtime :class:`~shadergen.runtime.scene.Scene`
(one sphere, the scene's material and lights) and every frame draws all of them.
Two counters: the runtime's own (``Scene.compilations``) and every
``ctx.program`` call the context sees, so a program made behind the runtime's
cache would show too; and the composer's cache misses.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import moderngl

import shadergen as sg
from shadergen.compose import cache_size
from shadergen.runtime.primitives import uv_sphere
from shadergen.runtime.scene import Scene as RuntimeScene
from shadergen.scene_file import Camera

from .scenes import EYE, FOV, Scene


@dataclass(frozen=True)
class AnimationResult:
    frames: int
    draws: int
    #: programs compiled by the first frame (one per scene)
    first_frame_programs: int
    #: programs compiled after the first frame: the issue wants 0
    later_programs: int
    #: ctx.program calls after the first frame (independent of the runtime's counter)
    later_links: int
    #: composer cache misses after the first frame
    later_compose_misses: int
    #: scenes whose last frame differs from their first (the animation really animates)
    scenes_changed: int

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def _turn(p: Sequence[float], angle: float) -> tuple[float, float, float]:
    """``p`` rotated by ``angle`` about the y axis."""
    c, s = math.cos(angle), math.sin(angle)
    return (c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2])


def _moved(light: sg.Light, t: float) -> sg.Light:
    """The light at time ``t``: turned about the sphere, spot cones breathing."""
    changes: dict[str, Any] = {}
    params = light.params
    if "position" in params:
        changes["position"] = _turn(params["position"], 0.8 * math.sin(t))
    if "direction" in params:
        changes["direction"] = _turn(params["direction"], 0.8 * math.sin(t))
    if "angle_min" in params:
        changes["angle_min"] = float(params["angle_min"]) * (0.75 + 0.25 * math.cos(t))
    if "color" in params:
        k = 0.8 + 0.2 * math.cos(1.3 * t)
        changes["color"] = tuple(k * float(c) for c in params["color"])
    return light.with_params(**changes)


def _material_at(material: sg.Material, t: float) -> sg.Material:
    """Parameter values (never the structure) changed with ``t``."""
    k = 0.75 + 0.25 * math.sin(t)
    changes: dict[str, Any] = {"kd": tuple(k * float(c) for c in material.colours["kd"])}
    for term in (material.diffuse, material.specular):
        if term is None:
            continue
        for name, value in term.params.items():
            if name in ("ns", "m"):
                changes[name] = float(value) * (1.0 + 0.5 * math.sin(0.7 * t))
            elif name in ("sigma2", "roughness"):
                changes[name] = 0.2 + 0.6 * (0.5 + 0.5 * math.sin(0.9 * t))
    if material.quantizer is not None:
        changes["diffuse_step1"] = 0.4 + 0.2 * math.sin(t)
    return material.with_params(**changes)


class _LinkCounter:
    """Counts ``ctx.program`` calls while installed on the context."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self.count = 0
        self._original: Callable[..., moderngl.Program] = ctx.program

    def __enter__(self) -> _LinkCounter:
        def program(*args: Any, **kwargs: Any) -> moderngl.Program:
            self.count += 1
            return self._original(*args, **kwargs)
        self.ctx.program = program  # type: ignore[method-assign]
        return self

    def __exit__(self, *exc: object) -> None:
        del self.ctx.program  # the instance attribute goes; the class method is back


def run_animation(ctx: moderngl.Context, scenes: Sequence[Scene], frames: int,
                  size: tuple[int, int] = (32, 32)) -> AnimationResult:
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer(size, 4)],
                          depth_attachment=ctx.depth_renderbuffer(size))
    mesh = uv_sphere(segments=32, rings=16, name="animation sphere")
    camera = Camera(position=EYE, fov=FOV["whole"], near=1.0, far=5.0)
    runtime_scenes = []
    for scene in scenes:
        rs = RuntimeScene(ctx, scene.lights, camera)
        rs.add(mesh, scene.material, name=scene.slug)
        runtime_scenes.append(rs)
    try:
        # scope: the context's framebuffer and flags (Scene.draw enables the depth test)
        # come back afterwards, the context may be shared
        with ctx.scope(fbo, enable_only=moderngl.NOTHING), _LinkCounter(ctx) as links:
            ctx.viewport = (0, 0, *size)
            first_programs = first_links = misses_before = 0
            first_images: list[bytes] = []
            changed = 0
            for frame in range(frames):
                t = 0.05 * frame
                for i, (scene, rs) in enumerate(zip(scenes, runtime_scenes)):
                    rs.lights = sg.LightSet(tuple(_moved(item, t) for item in scene.lights.lights))
                    rs.objects[0].material = _material_at(scene.material, t)
                    rs.draw(size[0] / size[1])
                    if frame == 0:
                        first_images.append(fbo.read(components=3))
                    elif frame == frames - 1:
                        changed += fbo.read(components=3) != first_images[i]
                ctx.finish()
                if frame == 0:
                    first_programs = sum(rs.compilations for rs in runtime_scenes)
                    first_links = links.count
                    misses_before = cache_size()
            programs = sum(rs.compilations for rs in runtime_scenes)
            # a cache miss adds an entry (the cache holds 512, far more than 5 keys)
            later_misses = cache_size() - misses_before
            return AnimationResult(frames=frames, draws=frames * len(scenes),
                                   first_frame_programs=first_programs,
                                   later_programs=programs - first_programs,
                                   later_links=links.count - first_links,
                                   later_compose_misses=later_misses,
                                   scenes_changed=int(changed))
    finally:
        for rs in runtime_scenes:
            rs.resources.release()
        mesh.release()
        for attachment in (*fbo.color_attachments, fbo.depth_attachment):
            attachment.release()
        fbo.release()
