"""three.js's drawing of a glTF file, read back as pixels: npm's three (pinned in
tests/web/npm) and its GLTFLoader in headless Chromium (the ``page`` fixture of
tests/web/conftest.py), the page tests/web/pages/gltf_three.html served over http from a
folder that holds it, three's build, the loader and the file (as test_three.py serves
its page)."""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
import urllib.parse
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from .helpers import ERODE, read_canvas
from .serve import npm_package, serve

HERE = Path(__file__).resolve().parent


@functools.cache
def site() -> Path:
    """The served folder: index.html (the page), three/ (three.module.js and
    three.core.js), jsm/ (GLTFLoader and the utils it imports), files/ (the glTF files
    drawn so far). Made once a process, removed at exit."""
    three = npm_package("three")
    folder = Path(tempfile.mkdtemp(prefix="gltf-three-"))
    atexit.register(shutil.rmtree, folder, True)
    shutil.copy(HERE / "pages" / "gltf_three.html", folder / "index.html")
    (folder / "three").mkdir()
    for name in ("three.module.js", "three.core.js"):
        shutil.copy(three / "build" / name, folder / "three" / name)
    jsm = three / "examples" / "jsm"
    (folder / "jsm" / "loaders").mkdir(parents=True)
    shutil.copy(jsm / "loaders" / "GLTFLoader.js", folder / "jsm" / "loaders")
    shutil.copytree(jsm / "utils", folder / "jsm" / "utils")
    (folder / "files").mkdir()
    return folder


@contextmanager
def _drawn(page: Any, gltf: Path, size: tuple[int, int], **query: str) -> Iterator[None]:
    """``gltf`` drawn by the page (its server up while the block runs); an error of the
    page, its console or WebGL fails."""
    folder = site()
    shutil.copy(gltf, folder / "files" / gltf.name)
    said: list[str] = []

    def console(m: Any) -> None:
        said.append(f"{m.type}: {m.text}")

    def error(e: Any) -> None:
        said.append(f"pageerror: {e}")

    page.on("console", console)
    page.on("pageerror", error)
    try:
        with serve(folder) as url:
            args = {"gltf": f"files/{gltf.name}", "size": f"{size[0]}x{size[1]}", **query}
            page.goto(url + "index.html?" + urllib.parse.urlencode(args))
            failed = page.evaluate("() => shadergenPage.ready.then(() => null, "
                                   "(e) => String(e && e.message || e))")
            assert failed is None, f"the page failed: {failed}; console: {said}"
            assert page.evaluate("() => window.done === true")
            yield
    finally:
        page.remove_listener("console", console)
        page.remove_listener("pageerror", error)
    assert not [s for s in said if s.startswith(("error", "pageerror"))], said


def framing(gltf: Path) -> dict[str, str]:
    """The page's query for a file without a camera or lights: the camera shadergen frames
    it with and its headlight (gltf_scene's), so that both draw the same view and light."""
    import json

    from shadergen import gltf_scene
    from shadergen.gltf import load

    scene = load(gltf)
    out: dict[str, str] = {}
    if scene.camera is None or not scene.lights:
        c = gltf_scene.describe(gltf).camera
        out["eye"] = json.dumps({"position": list(c.position), "look_at": list(c.look_at),
                                 "up": list(c.up), "fov": c.fov, "near": c.near,
                                 "far": c.far})
    if not scene.lights:
        out["headlight"] = repr(gltf_scene.HEADLIGHT_LUX)
    return out


def three_render(page: Any, gltf: Path, size: tuple[int, int], encoding: str = "srgb",
                 neutral: Sequence[str] = (),
                 ambient: tuple[float, float, float] | None = None) -> np.ndarray:
    """three.js's drawing of ``gltf`` at ``size`` (w, h) as uint8 RGB (h, w, 3), top row
    first, encoded ``srgb`` or ``linear``; ``neutral`` names the departures from glTF the
    page turns off (gltf_three.html's NEUTRAL), none by default; ``ambient``: an
    AmbientLight of that irradiance added (shadergen's --gltf-ambient). A file without a
    camera or lights is seen and lit as shadergen frames it (:func:`framing`)."""
    query = {"encoding": encoding, **framing(gltf)}
    if neutral:
        query["neutral"] = ",".join(neutral)
    if ambient is not None:
        query["ambient"] = ",".join(repr(float(x)) for x in ambient)
    with _drawn(page, gltf, size, **query):
        return read_canvas(page)


def three_ids(page: Any, gltf: Path, size: tuple[int, int]) -> tuple[np.ndarray, list[str]]:
    """Which mesh covers each pixel in three.js's drawing (-1: none), (h, w) ints, and
    the meshes' names in that numbering (three.js's traversal of the scene)."""
    with _drawn(page, gltf, size, mode="mask", **framing(gltf)):
        red = read_canvas(page)[..., 0].astype(int)
        names = page.evaluate("() => shadergenPage.meshes")
    return red - 1, names


def eroded(ids: np.ndarray, erode: int = ERODE) -> np.ndarray:
    """Pixels whose (2 erode + 1)^2 neighbourhood lies on one mesh (helpers.interior's
    rule, on an id image of three.js's)."""
    padded = np.pad(ids, erode, constant_values=-1)
    windows = np.lib.stride_tricks.sliding_window_view(padded, (2 * erode + 1,) * 2)
    return (windows == ids[..., None, None]).all(axis=(-1, -2)) & (ids >= 0)


def three_mask(page: Any, gltf: Path, size: tuple[int, int],
               erode: int = ERODE) -> np.ndarray:
    """The interior pixels of three.js's drawing of ``gltf``: on a mesh, ``erode`` pixels
    or more from any other mesh or the background."""
    return eroded(three_ids(page, gltf, size)[0], erode)
