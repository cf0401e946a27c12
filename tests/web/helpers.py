"""The browser page against ``shadergen render``, pixel by pixel.

Both sides draw the same scene at the same size with no multisampling: the page in
headless Chromium (WebGL on SwiftShader), the reference on Mesa llvmpipe. Both round the
linear output, clamped to [0, 1], to 8 bits. Only interior pixels are compared: an
object-id image of the scene (drawn here with the reference's matrices) is eroded by
ERODE pixels, so that no compared pixel is within ERODE pixels of a silhouette or of
another object, where two rasterisers may cover a pixel differently.

The rule: every interior pixel within MAX_LEVELS/255 of the reference in each channel,
and at most MAX_LOOSE_FRACTION of them beyond LOOSE_LEVELS/255. Two float32 pipelines
(different interpolation, transcendental functions and rounding to 8 bits) differ by a
level here and there; a wrong binding moves most pixels by many levels.
"""

from __future__ import annotations

import base64
import functools
import tempfile
import urllib.parse
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from shadergen import scene_file, scenes
from shadergen.cli import main

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
#: every scene the browser tests draw: the showcase, each example, and two test scenes
SCENES: dict[str, Path | None] = {
    "showcase": None,
    **{p.stem: p for p in sorted((ROOT / "examples").glob("*.toml"))},
    "textured": HERE / "scenes" / "textured.toml",
    "vertex_colors": HERE / "scenes" / "vertex_colors.toml",
    # glTF files, Khronos's samples (tests/gltf/samples): a base colour texture, COLOR_0
    **{f"gltf_{name.lower()}": ROOT / "tests" / "gltf" / "samples" / name / f"{name}.gltf"
       for name in ("BoxTextured", "BoxVertexColors")},
    # a plane with normal, metallic-roughness, emissive and base colour maps
    # (tests/gltf/scenes.py maps_plane, tests/gltf/test_maps.py keeps it current)
    "gltf_maps": HERE / "scenes" / "maps.glb",
    # the same with TANGENT (w = -1): the mesh's frame, its bitangent stream
    "gltf_maps_tangents": HERE / "scenes" / "maps_tangents.glb",
    # the same with its normal and metallic-roughness maps on TEXCOORD_1: texcoords1
    "gltf_maps_uv1": HERE / "scenes" / "maps_uv1.glb",
    # opaque, masked and blended planes (scenes.py alpha_planes, kept current likewise)
    "gltf_alpha": HERE / "scenes" / "alpha.glb",
    # double-sided, texture transform, vertex colours, texture x vertex colours, emissive
    # strength (scenes.py cases_row, kept current likewise)
    "gltf_cases": HERE / "scenes" / "cases.glb",
    # the maps plane with an occlusion texture, placed in a TOML scene under an ambient
    # light (occlusion.glb: scenes.py maps_plane, kept current likewise)
    "gltf_occlusion": HERE / "scenes" / "occlusion.toml",
}
SIZE = (320, 240)
SHOWCASE_SIZE = (256, 320)  # the showcase's own 4:5: its 35 spheres ~ 40 px wide

MAX_LEVELS = 4
LOOSE_LEVELS = 2
MAX_LOOSE_FRACTION = 0.005
ERODE = 2


def size_of(name: str) -> tuple[int, int]:
    return SHOWCASE_SIZE if name == "showcase" else SIZE


@functools.cache
def description(name: str) -> scene_file.SceneDescription:
    path = SCENES[name]
    if path is None:
        from shadergen.runtime import showcase

        return showcase.description()
    return scenes.load(path)


def has_several_of_a_kind(name: str) -> bool:
    """Whether --light-loops changes this scene's pairs (two or more lights of a kind)."""
    return any(count > 1 for _, count in description(name).lights.counts)


def write_page(name: str, out: Path, target: str = "es300", loops: bool = False) -> Path:
    """``shadergen web`` of a scene into ``out``; returns the folder."""
    args = ["web"] + ([str(SCENES[name])] if SCENES[name] else []) + ["-o", str(out),
                                                                      "--target", target]
    assert main(args + (["--light-loops"] if loops else [])) == 0
    return out


def open_page(page: Any, folder: Path, **query: Any) -> None:
    """Open ``folder``'s index.html (from file://) and wait until it has drawn; an error
    of the page (its message on the page, or an exception) fails with the console."""
    said: list[str] = []

    def console(m: Any) -> None:
        said.append(f"{m.type}: {m.text}")

    def error(e: Any) -> None:
        said.append(f"pageerror: {e}")

    url = (folder / "index.html").as_uri()
    if query:
        url += "?" + urllib.parse.urlencode(query)
    page.on("console", console)
    page.on("pageerror", error)
    try:
        page.goto(url)
        failed = page.evaluate("() => window.shadergenPage ? shadergenPage.ready.then("
                               "() => null, (e) => String(e && e.message || e)) : 'no page'")
    finally:
        page.remove_listener("console", console)
        page.remove_listener("pageerror", error)
    assert failed is None, f"the page failed: {failed}; console: {said}"


def read_canvas(page: Any) -> np.ndarray:
    """The canvas as uint8 RGB (height, width, 3), first row at the top."""
    r = page.evaluate("() => shadergenPage.readPixels()")
    rgba = np.frombuffer(base64.b64decode(r["rgba"]), dtype=np.uint8)
    return rgba.reshape(r["height"], r["width"], 4)[::-1, :, :3].copy()


def browser_image(page: Any, folder: Path, size: tuple[int, int], **query: Any) -> np.ndarray:
    open_page(page, folder, size=f"{size[0]}x{size[1]}", antialias=0, **query)
    return read_canvas(page)


@functools.cache
def reference(name: str, size: tuple[int, int]) -> np.ndarray:
    """``shadergen render SCENE --size WxH --samples 0`` as uint8 RGB. The showcase goes
    through the same steps as the command (build_scene, render_linear, to_8bit) without
    the captions the command writes over it."""
    from PIL import Image

    if SCENES[name] is None:
        from shadergen.runtime.assemble import build_scene
        from shadergen.runtime.context import shared_headless
        from shadergen.runtime.render import render_linear, to_8bit

        scene = build_scene(shared_headless(), description(name))
        try:
            return to_8bit(render_linear(scene, size, samples=0))
        finally:
            scene.release()
    with tempfile.TemporaryDirectory() as tmp:
        png = Path(tmp) / "reference.png"
        assert main(["render", str(SCENES[name]), "-o", str(png), "--size",
                     f"{size[0]}x{size[1]}", "--samples", "0"]) == 0
        with Image.open(png) as img:
            return np.asarray(img.convert("RGB")).copy()


ID_VERTEX = """#version 330 core
uniform mat4 uMatP;
uniform mat4 uMatVM;
in vec3 aPosition;
void main() { vec4 position = uMatVM * vec4(aPosition, 1.0); gl_Position = uMatP * position; }
"""
ID_FRAGMENT = """#version 330 core
uniform float uId;
out vec4 fragColor;
void main() { fragColor = vec4(uId, 0.0, 0.0, 1.0); }
"""


@functools.cache
def object_ids(name: str, size: tuple[int, int]) -> np.ndarray:
    """Which object covers each pixel (-1: none), drawn with the render's own matrices
    (and the generated vertex shader's arithmetic), no multisampling."""
    import moderngl

    from shadergen.runtime.assemble import build_scene
    from shadergen.runtime.context import shared_headless
    from shadergen.runtime.scene import projection_matrix, view_matrix
    from shadergen.runtime.transforms import gl_bytes

    ctx = shared_headless()
    scene = build_scene(ctx, description(name))
    prog = ctx.program(vertex_shader=ID_VERTEX, fragment_shader=ID_FRAGMENT)
    fbo = ctx.framebuffer(ctx.renderbuffer(size, 4, dtype="f4"), ctx.depth_renderbuffer(size))
    try:
        fbo.use()
        ctx.viewport = (0, 0, *size)
        ctx.clear(-1.0, 0.0, 0.0, 1.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        mat_v, mat_p = view_matrix(scene.camera), projection_matrix(scene.camera,
                                                                     size[0] / size[1])
        prog["uMatP"].write(gl_bytes(mat_p))
        for i, obj in enumerate(scene.objects):
            prog["uMatVM"].write(gl_bytes(mat_v @ obj.matM))
            prog["uId"].value = float(i)
            obj.mesh.vertex_array(prog).render(moderngl.TRIANGLES)
        data = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32)
        return data.reshape(size[1], size[0], 4)[::-1, :, 0].round().astype(int)
    finally:
        for a in (*fbo.color_attachments, fbo.depth_attachment):
            a.release()
        fbo.release()
        scene.release()
        prog.release()


@functools.cache
def interior(name: str, size: tuple[int, int]) -> np.ndarray:
    """Pixels whose (2 ERODE + 1)^2 neighbourhood lies on one object."""
    ids = object_ids(name, size)
    padded = np.pad(ids, ERODE, constant_values=-1)
    windows = np.lib.stride_tricks.sliding_window_view(padded, (2 * ERODE + 1,) * 2)
    same = (windows == ids[..., None, None]).all(axis=(-1, -2))
    return same & (ids >= 0)


def displaced(web: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Pixels whose web value lies within the range the reference takes over the pixel's
    3x3 neighbourhood (LOOSE_LEVELS of slack), in every channel: an edge inside an
    object (a toon step, a terminator, a highlight a pixel or two wide) that the other
    rasteriser samples a fraction of a pixel away, or where one float32 rounding in an
    ill-conditioned formula (GGX at roughness 0.1) moves the value a lot."""
    padded = np.pad(ref.astype(int), ((1, 1), (1, 1), (0, 0)), mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, (3, 3), axis=(0, 1))
    low = windows.min(axis=(-1, -2)) - LOOSE_LEVELS
    high = windows.max(axis=(-1, -2)) + LOOSE_LEVELS
    w = web.astype(int)
    return ((w >= low) & (w <= high)).all(axis=-1)


@dataclass(frozen=True)
class Comparison:
    pixels: int
    #: the largest difference, in levels of 255
    max_levels: int
    #: pixels beyond MAX_LEVELS that are not displaced edges (must be none)
    beyond_max: int
    #: pixels beyond MAX_LEVELS that are displaced edges
    displaced: int
    #: pixels beyond LOOSE_LEVELS (displaced edges included), as a fraction of all
    loose_fraction: float

    @property
    def passes(self) -> bool:
        return self.beyond_max == 0 and self.loose_fraction <= MAX_LOOSE_FRACTION

    def __str__(self) -> str:
        return (f"{self.pixels} interior pixels: {100 * self.loose_fraction:.2f} % beyond "
                f"{LOOSE_LEVELS}/255 (allowed {100 * MAX_LOOSE_FRACTION:g} %); "
                f"{self.beyond_max} beyond {MAX_LEVELS}/255 (allowed 0) and {self.displaced} "
                f"displaced edges beyond it; largest difference {self.max_levels}/255")


def compare(web: np.ndarray, ref: np.ndarray, mask: np.ndarray) -> Comparison:
    """``web`` against ``ref`` on the interior pixels ``mask``: every pixel within
    MAX_LEVELS unless it is a displaced edge, and at most MAX_LOOSE_FRACTION of all
    (displaced edges included) beyond LOOSE_LEVELS."""
    assert web.shape == ref.shape, (web.shape, ref.shape)
    diff = np.abs(web.astype(int) - ref.astype(int)).max(axis=-1)[mask]
    assert diff.size > 0, "no interior pixel to compare"
    moved = displaced(web, ref)[mask]
    over = diff > MAX_LEVELS
    return Comparison(int(diff.size), int(diff.max()), int((over & ~moved).sum()),
                      int((over & moved).sum()), float((diff > LOOSE_LEVELS).mean()))
