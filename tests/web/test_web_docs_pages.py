"""docs/web.md's "The runtime in your own page", as a newcomer follows it: each ```sh
block run in a scratch folder (``shadergen`` as this Python's ``-m shadergen``; npm's
three.js from tests/web/npm; the http server on a free port), each ```html block saved
as index.html there and opened in headless Chromium. The picture must be the sphere the
page describes: no error, the canvas covered where a unit sphere seen from the page's
camera is (ray-cast here), lit as Lambert lights it (brighter where N.L is larger) and,
on interior pixels, what ``shadergen render`` draws of the same scene. The ```text
refusal is the error a page gets for values that lack one. A page with its camera or its
values broken fails the same check."""

from __future__ import annotations

import io
import json
import re
import shlex
import shutil
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from . import helpers
from .helpers import compare, interior, reference
from .serve import npm_package, serve

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "web.md"
SECTION = "## The runtime in your own page"
SIZE = (320, 240)
SCENE = "docs_web"
#: the scene both pages draw, as a scene file: their camera (eye at azimuth 0), lights
#: and material, on the 64 x 32 sphere `mesh = "sphere"` is
SCENE_TOML = """\
name = "docs_web"
background = [0.0, 0.0, 0.0]
[camera]
position = [0.0, 0.5, 3.5]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov = 40
near = 0.1
far = 100
[[lights]]
kind = "ambient"
color = [0.05, 0.05, 0.05]
[[lights]]
kind = "directional"
direction = [1.0, 1.0, 1.0]
color = [1.0, 1.0, 1.0]
[[objects]]
name = "ball"
mesh = "sphere"
[objects.material]
diffuse = "lambert"
specular = "blinn_phong"
ka = [1.0, 1.0, 1.0]
kd = [0.8, 0.3, 0.2]
ks = [0.5, 0.5, 0.5]
ns = 32
"""
EYE = np.array([0.0, 0.5, 3.5])
FOV_Y = 40.0
LIGHT = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
#: a pixel brighter than this in some channel is drawn on (the unlit side is ~10/255 red)
COVERED_LEVEL = 3
#: |covered - ray-cast| / ray-cast: the 64 x 32 sphere is 0.3 % smaller, and the page's
#: antialiased silhouette (~600 pixels) moves the count by up to ~1 %
MAX_COVERAGE_ERROR = 0.02
#: interior pixels against `shadergen render`, in levels of 255
MAX_LEVELS = 2


def _blocks() -> list[tuple[str, str]]:
    """(language, body) of each code block of the section, in order."""
    text = DOC.read_text(encoding="utf-8")
    start = text.index(f"\n{SECTION}\n")
    stop = re.compile(r"^## ", re.M).search(text, start + len(SECTION) + 2)
    section = text[start:stop.start() if stop else len(text)]
    return re.findall(r"^```(\w+)\n(.*?)^```", section, re.M | re.S)


def _of(lang: str) -> list[str]:
    return [body for kind, body in _blocks() if kind == lang]


def _page_blocks() -> list[tuple[str, str]]:
    """Each page as (its sh block, its html block): "A complete page", then three.js."""
    sh, html = _of("sh"), _of("html")
    assert len(sh) == len(html) == 2, (len(sh), len(html))
    return list(zip(sh, html))


PAGES = ["complete", "three"]


def _commands(block: str) -> list[list[str]]:
    lines = block.replace("\\\n", " ").splitlines()
    return [shlex.split(line) for line in lines if line.strip() and not line.startswith("#")]


def build_site(folder: Path, block: str) -> None:
    """Run a sh block's commands in ``folder``, but its http server (the caller serves)."""
    for words in _commands(block):
        if words[0] == "shadergen":
            # -P: the folder's shadergen/ (the runtime) must not shadow the package, as it
            # does not for the installed `shadergen` command
            done = subprocess.run([sys.executable, "-P", "-m", "shadergen", *words[1:]],
                                  cwd=folder, capture_output=True, text=True, timeout=120)
            assert done.returncode == 0, (words, done.stderr)
        elif words[:2] == ["npm", "install"]:
            name, _, version = words[2].partition("@")
            package = npm_package(name)
            assert json.loads((package / "package.json").read_text())["version"] == version
            # the tests' own install stands for the page's node_modules
            (folder / "node_modules").mkdir(exist_ok=True)
            (folder / "node_modules" / name).symlink_to(package)
        elif words[:2] == ["cp", "-r"]:
            shutil.copytree(folder / words[2], folder / words[3])
        elif words[:3] == ["python3", "-m", "http.server"]:
            assert words[3:] == ["8000"] and "localhost:8000" in DOC.read_text(encoding="utf-8")
        else:
            pytest.fail(f"docs/web.md: a command the test does not know: {shlex.join(words)}")


@dataclass
class Shown:
    image: np.ndarray  # uint8 RGB (height, width, 3), as the page shows its canvas
    errors: list[str] = field(default_factory=list)  # page errors and console errors


def open_site(browser: Any, folder: Path, html: str) -> Shown:
    """Save ``html`` as the folder's index.html, serve the folder and show the page."""
    from PIL import Image

    (folder / "index.html").write_text(html, encoding="utf-8")
    context = browser.new_context(viewport={"width": 400, "height": 300},
                                  device_scale_factor=1)
    try:
        pg = context.new_page()
        errors: list[str] = []
        pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        pg.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
        with serve(folder) as url:
            pg.goto(url, wait_until="networkidle")  # the pair fetched, the loop started
            pg.evaluate("() => new Promise((done) => { let n = 0; const f = () => "
                        "++n > 5 ? done() : requestAnimationFrame(f); f(); })")
            png = pg.locator("canvas").screenshot()
        with Image.open(io.BytesIO(png)) as img:
            return Shown(np.asarray(img.convert("RGB")).copy(), errors)
    finally:
        context.close()


def _rays() -> tuple[np.ndarray, np.ndarray]:
    """Each pixel centre's view ray from the page's camera against the unit sphere:
    (hit mask, unit normal at the nearest hit)."""
    w, h = SIZE
    forward = -EYE / np.linalg.norm(EYE)
    side = np.cross(forward, [0.0, 1.0, 0.0])
    side /= np.linalg.norm(side)
    up = np.cross(side, forward)
    t = np.tan(np.radians(FOV_Y) / 2)
    x = ((np.arange(w) + 0.5) / w * 2 - 1) * t * w / h
    y = (1 - (np.arange(h) + 0.5) / h * 2) * t
    d = forward + x[None, :, None] * side + y[:, None, None] * up
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    b = d @ EYE
    disc = b * b - (EYE @ EYE - 1.0)
    hit = disc > 0
    s = -b - np.sqrt(np.where(hit, disc, 0.0))
    return hit, EYE + s[..., None] * d


def problems(shown: Shown) -> list[str]:
    """What is wrong with the picture of the docs' scene; [] for a correct one."""
    out = [f"the page said: {e}" for e in shown.errors]
    image = shown.image
    if image.shape != (SIZE[1], SIZE[0], 3):
        return [*out, f"the canvas is {image.shape}, not {SIZE}"]
    hit, normal = _rays()
    covered = image.max(axis=-1) > COVERED_LEVEL
    expected = int(hit.sum())
    error = abs(int(covered.sum()) - expected) / expected
    print(f"covered {int(covered.sum())} pixels, a unit sphere {expected} "
          f"({100 * error:.2f} %)")
    if error > MAX_COVERAGE_ERROR:
        out.append(f"the picture covers {int(covered.sum())} pixels, a unit sphere from the "
                   f"page's camera {expected}")
    n_dot_l = normal @ LIGHT
    red = image[..., 0].astype(float)
    lit, half, unlit = (hit & (n_dot_l > 0.8), hit & (abs(n_dot_l - 0.4) < 0.05),
                        hit & (n_dot_l < -0.2))
    means = [float(red[m].mean()) if m.any() else 0.0 for m in (lit, half, unlit)]
    print(f"red where N.L > 0.8, ~0.4, < -0.2: {means[0]:.1f} {means[1]:.1f} {means[2]:.1f}")
    # Lambert: kd 0.8 x N.L, over the ambient 0.05 x 0.8 (~10/255) on the unlit side
    if not (means[0] > means[1] + 40 and means[1] > means[2] + 40 and means[2] < 20):
        out.append(f"not lit as Lambert: red {means} where N.L > 0.8, ~0.4, < -0.2")
    mask = interior(SCENE, SIZE)
    result = compare(image, reference(SCENE, SIZE), mask)
    print(f"against shadergen render: {result}")
    if not (result.passes and result.max_levels <= MAX_LEVELS):
        out.append(f"against shadergen render: {result}")
    return out


@pytest.fixture(scope="module")
def scene_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("docs-scene") / "docs_web.toml"
    path.write_text(SCENE_TOML, encoding="utf-8")
    return path


@pytest.fixture(autouse=True)
def _scene(monkeypatch: pytest.MonkeyPatch, scene_path: Path) -> None:
    monkeypatch.setitem(helpers.SCENES, SCENE, scene_path)


@pytest.fixture(scope="module")
def sites(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str], tuple[Path, str]]:
    """``sites(page)``: that page's folder, built by its sh block once, and its html."""
    made: dict[str, tuple[Path, str]] = {}

    def get(name: str) -> tuple[Path, str]:
        if name not in made:
            sh, html = dict(zip(PAGES, _page_blocks()))[name]
            folder = tmp_path_factory.mktemp(f"docs-{name}")
            build_site(folder, sh)
            made[name] = (folder, html)
        return made[name]

    return get


# the three.js page: 3 s more; test_three.py is the fast tier's check of the bridge
@pytest.mark.parametrize("name", ["complete", pytest.param("three", marks=pytest.mark.full)])
def test_the_docs_page_draws_the_sphere(browser, sites, name):
    folder, html = sites(name)
    assert problems(open_site(browser, folder, html)) == []


#: each breaks one page the way a newcomer might; (page, old, new)
SABOTAGE = {
    "the camera left at the origin": (
        "complete", "const matV = lookAt(eye, [0, 0, 0], [0, 1, 0]);",
        "const matV = identity4();"),
    "the values without ns": ("complete", ", ns: 32 });", " });"),
    "the three.js camera not turned to the sphere": ("three", "camera.lookAt(0, 0, 0);", ""),
}


@pytest.mark.full
@pytest.mark.parametrize("what", SABOTAGE)
def test_a_broken_page_fails_the_check(browser, sites, what):
    name, old, new = SABOTAGE[what]
    folder, html = sites(name)
    assert html.count(old) == 1, old
    found = problems(open_site(browser, folder, html.replace(old, new)))
    print(found)
    assert found


def _refusal_pattern(text: str) -> str:
    """The ```text block as a pattern: its lines joined, "..." any name."""
    joined = " ".join(line.strip() for line in text.strip().splitlines())
    return ".*?".join(re.escape(part) for part in joined.split("..."))


REFUSAL_PAGE = """<!doctype html>
<html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>
<canvas></canvas>
<script type="module">
import { Material } from "./shadergen/shadergen.js";
const text = async (url) => (await fetch(url)).text();
const pair = { vertex: await text("pairs/clay.vert"), fragment: await text("pairs/clay.frag"),
               manifest: JSON.parse(await text("pairs/clay.json")) };
const gl = document.querySelector("canvas").getContext("webgl2");
try {
  new Material(gl, pair, { ka: [1, 1, 1], kd: [0.8, 0.3, 0.2], ks: [0.5, 0.5, 0.5],
                           roughness: 0.5 });
  window.refusal = "no refusal";
} catch (e) { window.refusal = e.message; }
</script></body></html>
"""


def test_the_material_values_refusal_is_what_a_page_gets(browser, tmp_path):
    """The ```text block's refusal, for the pair it names (oren_nayar + blinn_phong) and
    the values it says the material has ({ka, kd, ks, roughness}: roughness where the
    pair's diffuse takes sigma2)."""
    (text,) = _of("text")
    folder = tmp_path
    build_site(folder, "shadergen web --runtime-only shadergen\n"
                       "shadergen generate --diffuse oren_nayar --specular blinn_phong "
                       "--light ambient --light directional --target es300 -o pairs "
                       "--name clay\n")
    (folder / "index.html").write_text(REFUSAL_PAGE, encoding="utf-8")
    context = browser.new_context()
    try:
        pg = context.new_page()
        with serve(folder) as url:
            pg.goto(url)
            pg.wait_for_function("() => window.refusal !== undefined")
            said = pg.evaluate("() => window.refusal")
    finally:
        context.close()
    print(said)
    assert re.fullmatch(_refusal_pattern(text), said), (text, said)
