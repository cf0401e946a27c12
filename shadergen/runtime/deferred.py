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
from pathlib import Path
from typing import TYPE_CHECKING, Any

import moderngl
import numpy as np

from ..deferred import DeferredProgram, DeferredSet, compose_deferred, light_range, split_lights
from ..errors import UserError
from ..glsl import CONSTANTS_BY_NAME
from ..lightset import LightSet
from ..templating import render
from .binding import TEXTURE_UNIT, _write, _write_uniforms
from .mesh import Mesh
from .primitives import uv_sphere
from .transforms import gl_bytes, normal_matrix

if TYPE_CHECKING:
    from .scene import Scene

MIN_DISTANCE = float(CONSTANTS_BY_NAME["MIN_DISTANCE"].highp)

_COPY = """{version}
// shadergen - the lit image into the bound framebuffer
uniform sampler2D uImage; // the lighting passes' sum (linear RGB)
uniform sampler2D uDepth; // the G-buffer's depth: 1 where no surface was drawn
out vec4 fragColor; // linear RGB, not clamped

void main()
{{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    // no surface: the framebuffer keeps its background
    if (texelFetch(uDepth, texel, 0).r == 1.0) discard;
    // min: a sum past the lit image's format (+inf on GPUs that do not saturate a
    // float16 blend; llvmpipe does) stops at its largest value
    fragColor = vec4(min(texelFetch(uImage, texel, 0).rgb, vec3({largest})), 1.0);
}}
"""

#: the largest finite value of the lit image's format, per G-buffer format (light target
#: RGBA32F with the precise G-buffer, RGBA16F with the compact one)
LIT_LARGEST = {"precise": "3.4e38", "compact": "65504.0"}


def copy_sources(gbuffer: str) -> tuple[str, str]:
    """The copy pass's vertex and fragment sources for the lit image of ``gbuffer``."""
    vertex = render("screen_vertex.glsl.j2", {
        "version_line": "#version 330 core", "es": False, "generator": "shadergen",
        "title": "copy of the lit image", "key": "-"})
    return vertex, _COPY.format(version="#version 330 core", largest=LIT_LARGEST[gbuffer])


def screen_bounds(center: np.ndarray, radius: float, mat_p: np.ndarray, near: float,
                  far: float, size: tuple[int, int]) -> tuple[int, int, int, int] | None:
    """The pixel rectangle (x, y, w, h) that a camera-space sphere covers, None when it
    is off screen. The sphere's box is projected; a box that reaches the near plane
    covers the whole screen (conservative: no pixel it lights is left out)."""
    w, h = size
    z = float(center[2])
    if z - radius > -near or z + radius < -far:  # behind the near plane, past the far one
        return None
    if z + radius > -near:
        return (0, 0, w, h)
    corners = np.array([[center[0] + sx * radius, center[1] + sy * radius,
                         z + sz * radius, 1.0]
                        for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    clip = corners @ np.asarray(mat_p, dtype=np.float64).T
    ndc = clip[:, :2] / clip[:, 3:4]
    lo = np.clip(ndc.min(axis=0), -1.0, 1.0)
    hi = np.clip(ndc.max(axis=0), -1.0, 1.0)
    x0, y0 = int(np.floor((lo[0] + 1) * 0.5 * w)), int(np.floor((lo[1] + 1) * 0.5 * h))
    x1, y1 = int(np.ceil((hi[0] + 1) * 0.5 * w)), int(np.ceil((hi[1] + 1) * 0.5 * h))
    if x1 <= x0 or y1 <= y0:
        return None
    return (x0, y0, x1 - x0, y1 - y0)


Rect = tuple[int, int, int, int]


def _union(a: Rect | None, b: Rect | None) -> Rect | None:
    if a is None or b is None:
        return a or b
    x0, y0 = min(a[0], b[0]), min(a[1], b[1])
    return (x0, y0, max(a[0] + a[2], b[0] + b[2]) - x0, max(a[1] + a[3], b[1] + b[3]) - y0)


def _intersect(a: Rect | None, b: Rect | None) -> Rect | None:
    if a is None or b is None:
        return None
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    return (x0, y0, x1 - x0, y1 - y0) if x1 > x0 and y1 > y0 else None


class DeferredRenderer:
    """The deferred frame of ``scene``; its G-buffer follows the viewport's size."""

    def __init__(self, scene: Scene, gbuffer: str = "precise", volumes: str = "scissor"
                 ) -> None:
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
               self.gbuffer, self._light_form(), self.volumes)
        if self._set is None or key != self._set_key:
            registry = scene.objects[0].material.registry if scene.objects else \
                scene.lights.registry
            self._set = compose_deferred(structures, scene.lights, scene.target,
                                         self.gbuffer, registry, volumes=self.volumes,
                                         light_form=self._light_form())
            self._set_key = key
        return self._set

    def _light_form(self) -> str:
        """The scene's light form (compose's), for the full-screen pass."""
        scene = self.scene
        return getattr(scene, "light_form", "loops" if scene.light_loops else "unrolled")

    def program(self, p: DeferredProgram) -> moderngl.Program:
        prog = self._programs.get(p.key)
        if prog is None:
            prog = self.scene.ctx.program(vertex_shader=p.vertex, fragment_shader=p.fragment)
            self.scene.resources.compilations += 1
            self._programs[p.key] = prog
        return prog

    def _copy_program(self) -> moderngl.Program:
        key = f"copy-{self.programs.layout.format}"
        prog = self._programs.get(key)
        if prog is None:
            vertex, fragment = copy_sources(self.programs.layout.format)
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
        from .scene import projection_matrix, view_matrix

        scene, ctx = self.scene, self.scene.ctx
        bound = ctx.fbo
        viewport = ctx.viewport
        size = (int(viewport[2]), int(viewport[3]))
        programs = self.programs
        self._ensure_targets(size)
        if self.profile:
            ctx.finish()
            self._since = time.perf_counter()
        mat_v = view_matrix(scene.camera)
        mat_p = projection_matrix(scene.camera, aspect)
        # geometry: every object's values into the G-buffer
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
            geo = programs.geometry[programs.material_id(obj.material.structure)]
            prog = self.program(geo)
            mat_vm = mat_v @ obj.matM
            _write(prog, "uMatP", gl_bytes(mat_p))
            _write(prog, "uMatVM", gl_bytes(mat_vm))
            if "uMatN" in prog:
                _write(prog, "uMatN", gl_bytes(normal_matrix(mat_vm)))
            _write_uniforms(prog, obj.material.uniform_values())
            if "uKdMap" in prog:
                _write(prog, "uKdMap", np.int32(TEXTURE_UNIT).tobytes())
                self._texture(obj.material.texture).use(TEXTURE_UNIT)
            obj.mesh.vertex_array(prog).render(moderngl.TRIANGLES)
        self._lap("geometry")
        # lighting: each pass adds into the float target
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
        screen, bounded = split_lights(scene.lights)
        if screen is not None:
            values = screen.uniform_values(mat_v)
            for p, region in zip(programs.screen, regions):
                if p is not None and region is not None:
                    ctx.scissor = region  # the pixels its objects may cover
                    self._light_pass(p, values, common, depth_unit)
            ctx.scissor = None
        self.volume_pixels = 0
        camera = scene.camera
        for item in bounded:
            one = LightSet((item,), scene.lights.registry)
            values = one.uniform_values(mat_v)
            position = mat_v @ np.array([*item.params["position"], 1.0])  # type: ignore[misc]
            # the window counts a range under MIN_DISTANCE as MIN_DISTANCE
            reach = max(light_range(item) or 0.0, MIN_DISTANCE)
            rect = screen_bounds(position[:3], reach, mat_p, camera.near, camera.far, size)
            if rect is None:
                continue
            near = position[2] + reach > -camera.near  # the sphere reaches the near plane
            proxy = bool(programs.spheres) and not near
            volume = {"uMatP": mat_p.T.astype(np.float32),
                      "uVolume": (*(float(x) for x in position[:3]), reach)} if proxy else {}
            if proxy:
                ctx.enable(moderngl.CULL_FACE)
                ctx.cull_face = "front"  # back faces: one fragment per pixel
            kind = (programs.spheres if proxy else programs.volumes)[item.kind]
            for p, region in zip(kind, regions):
                both = _intersect(rect, region)
                if p is None or both is None:
                    continue
                self.volume_pixels += both[2] * both[3]
                ctx.scissor = both
                self._light_pass(p, {**values, **volume}, common, depth_unit,
                                 self._sphere_mesh() if proxy else None)
            ctx.disable(moderngl.CULL_FACE)
            ctx.scissor = None
        ctx.disable(moderngl.BLEND)
        self._lap("lighting")
        # the sum into the framebuffer that was bound
        bound.use()
        ctx.viewport = viewport
        if clear:
            ctx.clear(*scene.background, 1.0, depth=1.0)
        copy = self._copy_program()
        self._targets["light"].use(0)
        self._targets["depth"].use(1)
        _write(copy, "uImage", np.int32(0).tobytes())
        _write(copy, "uDepth", np.int32(1).tobytes())
        self._vertex_array(copy).render(moderngl.TRIANGLES, vertices=3)
        self._lap("copy")

    def _regions(self, programs: DeferredSet, mat_v: np.ndarray, mat_p: np.ndarray,
                 size: tuple[int, int]) -> list[tuple[int, int, int, int] | None]:
        """Per material id, the screen rectangle its objects' bounding spheres cover
        (None: off screen): its lighting passes run there only."""
        camera = self.scene.camera
        out: list[tuple[int, int, int, int] | None] = [None] * len(programs.structures)
        for obj in self.scene.objects:
            mesh_radius = self._radii.get(id(obj.mesh))
            if mesh_radius is None:
                mesh_radius = float(np.linalg.norm(obj.mesh.positions, axis=1).max(initial=0))
                self._radii[id(obj.mesh)] = mesh_radius
            mat_vm = mat_v @ obj.matM
            radius = mesh_radius * float(np.linalg.norm(obj.matM[:3, :3], 2))  # largest stretch
            rect = screen_bounds(mat_vm[:3, 3], radius, mat_p, camera.near, camera.far, size)
            i = programs.material_id(obj.material.structure)
            out[i] = _union(out[i], rect)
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
                _write(prog, f"uGBuffer{i}", np.int32(i).tobytes())
        if "uGDepth" in prog:
            _write(prog, "uGDepth", np.int32(depth_unit).tobytes())
        _write_uniforms(prog, common)
        _write_uniforms(prog, values)
        if mesh is not None:
            mesh.vertex_array(prog).render(moderngl.TRIANGLES)
        else:
            self._vertex_array(prog).render(moderngl.TRIANGLES, vertices=3)

    def _vertex_array(self, prog: moderngl.Program) -> moderngl.VertexArray:
        vao = self._vaos.get(id(prog))
        if vao is None:
            vao = self._vaos[id(prog)] = self.scene.ctx.vertex_array(prog, [])
        return vao

    def _texture(self, path: str | None) -> moderngl.Texture:
        if path is None:
            raise UserError("the material reads Kd from a texture (kd_source = 'texture') but names "
                            "no image: give material(..., texture=PATH)")
        p = Path(path)
        if not p.is_absolute() and self.scene.folder is not None:
            p = self.scene.folder / p
        return self.scene.resources.texture(p)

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
