"""Drawing a scene by deferred shading (shadergen/deferred): G-buffer, then lights.

Per frame: every object writes its material's values into the G-buffer (one
geometry program per material structure); the lights are then added into a float
target, ONE + ONE: the full-screen pass once per material, each bounded light over
the screen rectangle its sphere of influence covers (a scissor). The target is
finally copied into whatever framebuffer was bound, through a full-screen pass, so
that a multisampled target works too.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

import moderngl
import numpy as np

from ..deferred import DeferredProgram, DeferredSet, compose_deferred, light_range, split_lights
from ..glsl import CONSTANTS_BY_NAME
from .output import display_background, output_stage, write_exposure
from ..lightset import Light, LightSet
from ..scene_file import Camera
from ..templating import render
from .binding import bind_object, write_sampler, write_uniforms
from .frame import SceneObject, cull_faces, projection_matrix, view_matrix
from .mesh import Mesh
from .primitives import uv_sphere
from .resources import Resources
from .screen_rects import Rect, intersect, screen_bounds, union

MIN_DISTANCE = float(CONSTANTS_BY_NAME["MIN_DISTANCE"].highp)

#: the largest finite value of the lit image's format, per G-buffer format (light target
#: RGBA32F with the precise G-buffer, RGBA16F with the compact one)
LIT_LARGEST = {"precise": "3.4e38", "compact": "65504.0"}


def copy_sources(gbuffer: str, output: tuple[str, str, str] | None = None
                 ) -> tuple[str, str]:
    """The copy pass's vertex and fragment sources for the lit image of ``gbuffer``, with
    the output stage of ``output`` (tone map, encoding, dither): the one place a deferred frame
    runs it (its G-buffer and light passes write floats for a later pass)."""
    version = "#version 330 core"
    vertex = render("screen_vertex.glsl.j2", {
        "version_line": version, "es": False, "generator": "shadergen",
        "title": "copy of the lit image", "key": "-"})
    fragment = render("deferred_copy.glsl.j2", {"version_line": version,
                                                "largest": LIT_LARGEST[gbuffer],
                                                "output": output_stage(output)})
    return vertex, fragment


class DeferredScene(Protocol):
    """What a deferred frame reads of its scene (a runtime.scene.Scene)."""

    @property
    def ctx(self) -> moderngl.Context: ...
    @property
    def resources(self) -> Resources: ...
    @property
    def folder(self) -> Path | None: ...
    @property
    def objects(self) -> Sequence[SceneObject]: ...
    @property
    def lights(self) -> LightSet: ...
    @property
    def camera(self) -> Camera: ...
    @property
    def background(self) -> tuple[float, float, float]: ...
    @property
    def target(self) -> str: ...
    @property
    def light_form(self) -> str: ...


class DeferredRenderer:
    """The deferred frame of ``scene``; its G-buffer follows the viewport's size."""

    def __init__(self, scene: DeferredScene, gbuffer: str = "precise",
                 volumes: str = "scissor") -> None:
        self.scene = scene
        self.gbuffer = gbuffer
        #: "scissor" or "sphere": how a bounded light's pass covers its pixels
        self.volumes = volumes
        self._proxy: Mesh | None = None
        self._radii: dict[int, float] = {}  # each mesh's bounding radius about its origin
        self._set: DeferredSet | None = None
        self._set_key: Any = None
        self._programs: dict[str, moderngl.Program] = {}
        self._targets: dict[str, Any] = {}
        self._size: tuple[int, int] | None = None
        self._vaos: dict[int, moderngl.VertexArray] = {}  # the full-screen passes' (no buffers)
        self.volume_pixels = 0  # pixels the bounded lights' rectangles covered, last frame
        #: measuring: glFinish after each stage, its seconds in ``timings`` (geometry,
        #: lighting, copy); ``blend`` False draws the lights unblended (a wrong image:
        #: what blending costs)
        self.profile = False
        self.blend = True
        self.timings: dict[str, float] = {}
        self._since = 0.0

    # -- programs ------------------------------------------------------------------------

    @property
    def programs(self) -> DeferredSet:
        scene = self.scene
        structures = [obj.material.structure for obj in scene.objects]
        key = (tuple(dict.fromkeys(structures)), scene.lights.counts, scene.target,
               self.gbuffer, scene.light_form, self.volumes)
        if self._set is None or key != self._set_key:
            registry = scene.objects[0].material.registry if scene.objects else \
                scene.lights.registry
            self._set = compose_deferred(structures, scene.lights, scene.target,
                                         self.gbuffer, registry, volumes=self.volumes,
                                         light_form=scene.light_form)
            self._set_key = key
        return self._set

    def program(self, p: DeferredProgram) -> moderngl.Program:
        prog = self._programs.get(p.key)
        if prog is None:
            prog = self.scene.ctx.program(vertex_shader=p.vertex, fragment_shader=p.fragment)
            self.scene.resources.compilations += 1
            self._programs[p.key] = prog
        return prog

    def _copy_program(self) -> moderngl.Program:
        output = getattr(self.scene, "output", None)
        form = output.form if output is not None else None
        key = f"copy-{self.programs.layout.format}-{form}"
        prog = self._programs.get(key)
        if prog is None:
            vertex, fragment = copy_sources(self.programs.layout.format, form)
            prog = self.scene.ctx.program(vertex_shader=vertex, fragment_shader=fragment)
            self._programs[key] = prog
        return prog

    # -- the G-buffer --------------------------------------------------------------------

    def _ensure_targets(self, size: tuple[int, int]) -> None:
        if self._size == size and self._targets.get("layout") is self.programs.layout:
            return
        self._release_targets()
        ctx, layout = self.scene.ctx, self.programs.layout
        colour = [ctx.texture(size, a.components, dtype=a.dtype) for a in layout.attachments]
        depth = ctx.depth_texture(size)
        depth.compare_func = ""  # read as a value, not compared
        for t in colour + [depth]:
            t.filter = (moderngl.NEAREST, moderngl.NEAREST)
        light = ctx.texture(size, 4, dtype="f4" if layout.format == "precise" else "f2")
        self._targets = {"layout": layout, "colour": colour, "depth": depth, "light": light,
                         "gbuffer": ctx.framebuffer(colour, depth),
                         "lit": ctx.framebuffer([light])}
        self._size = size

    def _release_targets(self) -> None:
        for name in ("gbuffer", "lit"):
            if name in self._targets:
                self._targets[name].release()
        for t in self._targets.get("colour", []):
            t.release()
        for name in ("depth", "light"):
            if name in self._targets:
                self._targets[name].release()
        self._targets = {}
        self._size = None

    @property
    def textures(self) -> dict[str, Any]:
        """The G-buffer's textures of the last frame (tests read them back)."""
        return self._targets

    # -- a frame -------------------------------------------------------------------------

    def draw(self, aspect: float, clear: bool = True) -> None:
        """One frame into the framebuffer bound on the scene's context: the geometry pass,
        the lighting passes, then the copy of their sum."""
        ctx, camera = self.scene.ctx, self.scene.camera
        bound, viewport = ctx.fbo, ctx.viewport
        size = (int(viewport[2]), int(viewport[3]))
        programs = self.programs
        self._ensure_targets(size)
        if self.profile:
            ctx.finish()
            self._since = time.perf_counter()
        mat_v = view_matrix(camera)
        mat_p = projection_matrix(camera, aspect)
        self._geometry_pass(programs, mat_v, mat_p)
        self._lap("geometry")
        self._lighting_pass(programs, mat_v, mat_p, size)
        self._lap("lighting")
        bound.use()
        ctx.viewport = viewport
        self._copy_pass(clear)
        self._lap("copy")

    def _geometry_pass(self, programs: DeferredSet, mat_v: np.ndarray, mat_p: np.ndarray
                       ) -> None:
        """Every object's values into the G-buffer, depth-tested."""
        scene, ctx = self.scene, self.scene.ctx
        gbuffer = self._targets["gbuffer"]
        gbuffer.use()
        # depth only: where no surface is drawn the colour attachments keep what they
        # held, and nothing reads them there (the copy keeps the background)
        masks = gbuffer.color_mask
        off = (False,) * 4
        count = len(self._targets["colour"])
        gbuffer.color_mask = off if count == 1 else (off,) * count  # moderngl's two forms
        gbuffer.clear(depth=1.0)
        gbuffer.color_mask = masks
        # moderngl 5.13 restores one attachment's mask in GL only at the next use(): a
        # G-buffer of Ka alone (ambient light only) was never written, the frame black
        gbuffer.use()
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.BLEND)
        for obj in scene.objects:
            prog = self.program(programs.geometry[programs.material_id(
                obj.material.structure)])
            bind_object(prog, obj.material, mat_p, mat_v @ obj.matM, scene.resources,
                        scene.folder)
            cull_faces(ctx, obj)
            obj.mesh.vertex_array(prog).render(moderngl.TRIANGLES)
        ctx.disable(moderngl.CULL_FACE)

    def _lighting_pass(self, programs: DeferredSet, mat_v: np.ndarray, mat_p: np.ndarray,
                       size: tuple[int, int]) -> None:
        """Each light's contribution, read from the G-buffer, added into the float target:
        the full-screen pass per material, then each bounded light over its volume."""
        ctx = self.scene.ctx
        lit = self._targets["lit"]
        lit.use()
        lit.clear(0.0, 0.0, 0.0, 1.0)
        ctx.disable(moderngl.DEPTH_TEST)
        if self.blend:
            ctx.enable(moderngl.BLEND)
            ctx.blend_func = moderngl.ONE, moderngl.ONE
        for i, t in enumerate(self._targets["colour"]):
            t.use(i)
        depth_unit = len(self._targets["colour"])
        self._targets["depth"].use(depth_unit)
        common = {"uInvMatP": np.linalg.inv(mat_p).T.astype(np.float32),
                  "uViewportSize": (float(size[0]), float(size[1]))}
        regions = self._regions(programs, mat_v, mat_p, size)
        screen, bounded = split_lights(self.scene.lights)
        if screen is not None:
            values = screen.uniform_values(mat_v)
            for p, region in zip(programs.screen, regions):
                if p is not None and region is not None:
                    ctx.scissor = region  # the pixels its objects may cover
                    self._light_pass(p, values, common, depth_unit)
            ctx.scissor = None
        self.volume_pixels = 0
        for item in bounded:
            self._volume_pass(programs, item, regions, mat_v, mat_p, size, common,
                              depth_unit)
        ctx.disable(moderngl.BLEND)

    def _volume_pass(self, programs: DeferredSet, item: Light, regions: list[Rect | None],
                     mat_v: np.ndarray, mat_p: np.ndarray, size: tuple[int, int],
                     common: dict[str, Any], depth_unit: int) -> None:
        """One bounded light, over the pixels its sphere of influence covers: a scissor
        rectangle, or a proxy sphere's back faces (volumes = "sphere")."""
        scene, ctx, camera = self.scene, self.scene.ctx, self.scene.camera
        values = LightSet((item,), scene.lights.registry).uniform_values(mat_v)
        position = mat_v @ np.array([*item.params["position"], 1.0])  # type: ignore[misc]
        # the window counts a range under MIN_DISTANCE as MIN_DISTANCE
        reach = max(light_range(item) or 0.0, MIN_DISTANCE)
        rect = screen_bounds(position[:3], reach, mat_p, camera.near, camera.far, size)
        if rect is None:
            return
        near = position[2] + reach > -camera.near  # the sphere reaches the near plane
        proxy = bool(programs.spheres) and not near
        volume = {"uMatP": mat_p.T.astype(np.float32),
                  "uVolume": (*(float(x) for x in position[:3]), reach)} if proxy else {}
        if proxy:
            ctx.enable(moderngl.CULL_FACE)
            ctx.cull_face = "front"  # back faces: one fragment per pixel
        kind = (programs.spheres if proxy else programs.volumes)[item.kind]
        for p, region in zip(kind, regions):
            both = intersect(rect, region)
            if p is None or both is None:
                continue
            self.volume_pixels += both[2] * both[3]
            ctx.scissor = both
            self._light_pass(p, {**values, **volume}, common, depth_unit,
                             self._sphere_mesh() if proxy else None)
        ctx.disable(moderngl.CULL_FACE)
        ctx.scissor = None

    def _copy_pass(self, clear: bool) -> None:
        """The lit image into the framebuffer bound now, where a surface was drawn."""
        if clear:
            self.scene.ctx.clear(*display_background(self.scene), 1.0, depth=1.0)
        copy = self._copy_program()
        self._targets["light"].use(0)
        self._targets["depth"].use(1)
        write_sampler(copy, "uImage", 0)
        write_sampler(copy, "uDepth", 1)
        write_exposure(copy, getattr(self.scene, "output", None))
        self._vertex_array(copy).render(moderngl.TRIANGLES, vertices=3)

    def _regions(self, programs: DeferredSet, mat_v: np.ndarray, mat_p: np.ndarray,
                 size: tuple[int, int]) -> list[Rect | None]:
        """Per material id, the screen rectangle its objects' bounding spheres cover
        (None: off screen): its lighting passes run there only."""
        camera = self.scene.camera
        out: list[Rect | None] = [None] * len(programs.structures)
        for obj in self.scene.objects:
            mesh_radius = self._radii.get(id(obj.mesh))
            if mesh_radius is None:
                mesh_radius = float(np.linalg.norm(obj.mesh.positions, axis=1).max(initial=0))
                self._radii[id(obj.mesh)] = mesh_radius
            mat_vm = mat_v @ obj.matM
            radius = mesh_radius * float(np.linalg.norm(obj.matM[:3, :3], 2))  # largest stretch
            rect = screen_bounds(mat_vm[:3, 3], radius, mat_p, camera.near, camera.far, size)
            i = programs.material_id(obj.material.structure)
            out[i] = union(out[i], rect)
        return out

    def _lap(self, what: str) -> None:
        """With ``profile`` on, the seconds since the last lap (glFinish first)."""
        if self.profile:
            self.scene.ctx.finish()
            now = time.perf_counter()
            self.timings[what] = now - self._since
            self._since = now

    def _sphere_mesh(self) -> Mesh:
        """A UV sphere that holds the unit sphere: its flat faces lie at least
        cos(half a segment) cos(half a ring) from the centre, so it is scaled by the
        inverse."""
        if self._proxy is None:
            segments, rings = 16, 8
            grow = 1.0 / (math.cos(math.pi / segments) * math.cos(math.pi / (2 * rings)))
            self._proxy = uv_sphere(grow, segments, rings, name="light volume")
        return self._proxy

    def _light_pass(self, p: DeferredProgram, values: dict[str, Any],
                    common: dict[str, Any], depth_unit: int, mesh: Mesh | None = None
                    ) -> None:
        prog = self.program(p)
        for i in range(len(self._targets["colour"])):
            if f"uGBuffer{i}" in prog:
                write_sampler(prog, f"uGBuffer{i}", i)
        if "uGDepth" in prog:
            write_sampler(prog, "uGDepth", depth_unit)
        write_uniforms(prog, common)
        write_uniforms(prog, values)
        if mesh is not None:
            mesh.vertex_array(prog).render(moderngl.TRIANGLES)
        else:
            self._vertex_array(prog).render(moderngl.TRIANGLES, vertices=3)

    def _vertex_array(self, prog: moderngl.Program) -> moderngl.VertexArray:
        vao = self._vaos.get(id(prog))
        if vao is None:
            vao = self._vaos[id(prog)] = self.scene.ctx.vertex_array(prog, [])
        return vao

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
        self._release_targets()
        if self._proxy is not None:
            self._proxy.release()
            self._proxy = None
        for prog in self._programs.values():
            prog.release()
        self._programs.clear()
