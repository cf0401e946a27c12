"""One image everywhere (issue 24): the same scene with the same output stage gives the
same 8-bit picture from ``shadergen render``, the Python API, ``view --screenshot`` and
``shadergen web`` on WebGL2 and WebGL1, for every example scene and on the glTF path (two
Khronos samples: a base colour texture, vertex colours; measured within 1/255 off texel
edges, which move by up to 3 levels).

Each side runs the stage in its own fragment shader (float32) and its own framebuffer
rounds to 8 bits; render is the reference. The rule, on the interior pixels of
tests/web/helpers.py (ERODE pixels from any silhouette): every pixel within
STAGE_LEVELS = 1 level, except at most STAGE_LOOSE_FRACTION of them (0.1 %) within
STAGE_MAX_LEVELS = 3: two float32 pipelines (SwiftShader against llvmpipe) differ by
an ulp or two before the encoding, whose slope (12.92 near 0, 1/2.4 x^-0.58 above the
knee) magnifies them in the darks, where a rounding lands on the other side of a
level. Measured on course.toml, aces + srgb, exposure 1.5: 2 of 58,280 pixels at 2
levels, none beyond. A pixel on an edge inside an object that the two rasterisers place
a fraction of a pixel apart (helpers.displaced: its value lies within the reference's
range over its 3x3 neighbourhood) is the same picture moved and is not held to these:
toon steps (85 levels in toon.toml) and texel edges (10 in mesh_file.toml). The
sabotage, the encoding left out of the reference, fails it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from shadergen.cli import main
from shadergen.output import Output

from tiers import fast_first
from .helpers import SCENES, browser_image, description, displaced, interior, size_of

STAGE_LEVELS = 1
STAGE_MAX_LEVELS = 3
STAGE_LOOSE_FRACTION = 0.001

#: the stage every side draws with, as flags and as the API's value
FLAGS = ["--tone-map", "aces", "--encoding", "srgb", "--exposure", "1.5"]
OUTPUT = Output("aces", "srgb", 1.5)
#: the example scenes (the showcase and the test scenes are the browser tests' own), and
#: the glTF path: Khronos's samples with a base colour texture and vertex colours
EXAMPLES = [name for name, path in SCENES.items() if path is not None
            and (path.parent.name == "examples" or name.startswith("gltf_"))]


def read_png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as img:
        return np.asarray(img.convert("RGB")).copy()


def render_png(name: str, tmp: Path, flags: list[str]) -> np.ndarray:
    size = size_of(name)
    out = tmp / f"{name}-render.png"
    assert main(["render", str(SCENES[name]), "-o", str(out), "--size",
                 f"{size[0]}x{size[1]}", "--samples", "0", *flags]) == 0
    return read_png(out)


def api_image(name: str, output: Output) -> np.ndarray:
    from shadergen.runtime.assemble import build_scene
    from shadergen.runtime.context import shared_headless
    from shadergen.runtime.render import render_linear, to_8bit

    scene = build_scene(shared_headless(), description(name), output=output)
    try:
        return to_8bit(render_linear(scene, size_of(name), samples=0))
    finally:
        scene.release()


def agrees(image: np.ndarray, reference: np.ndarray, mask: np.ndarray) -> tuple[bool, str]:
    diff = np.abs(image.astype(int) - reference.astype(int)).max(axis=-1)[mask]
    # an edge inside an object that the other rasteriser samples a fraction of a pixel
    # away (a toon step, a texel's edge: helpers.displaced) is the same picture moved,
    # not the stage's error: 85 levels at a toon step, 10 at a texel of mesh_file
    moved = displaced(image, reference)[mask]
    loose = float(((diff > STAGE_LEVELS) & ~moved).mean())
    far = int(((diff > STAGE_MAX_LEVELS) & ~moved).sum())
    ok = far == 0 and loose <= STAGE_LOOSE_FRACTION
    return ok, (f"{diff.size} interior pixels: largest difference {diff.max()}/255; off "
                f"displaced edges, {100 * loose:.3f} % beyond {STAGE_LEVELS}/255 and {far} "
                f"beyond {STAGE_MAX_LEVELS}/255")


@pytest.mark.parametrize("name", fast_first(EXAMPLES, "course"))
def test_one_image_from_render_api_and_web(page, tmp_path, name):
    size = size_of(name)
    mask = interior(name, size)
    reference = render_png(name, tmp_path, FLAGS)
    sides = {"api": api_image(name, OUTPUT)}
    for target in ("es300", "es100"):
        folder = tmp_path / f"web-{target}"
        assert main(["web", str(SCENES[name]), "-o", str(folder), "--target", target,
                     *FLAGS]) == 0
        sides[f"web {target}"] = browser_image(page, folder, size)
    for side, image in sides.items():
        ok, said = agrees(image, reference, mask)
        print(f"{name} {side}: {said}")
        assert ok, f"{name}: {side} against render: {said}"


def test_view_screenshot_is_the_render(tmp_path, xvfb_display):
    name = "course"
    size = size_of(name)
    shot = tmp_path / "window.png"
    done = subprocess.run([sys.executable, "-m", "shadergen", "view", str(SCENES[name]),
                           "--size", f"{size[0]}x{size[1]}", "--samples", "0", *FLAGS,
                           "--frames", "2", "--screenshot", str(shot)],
                          capture_output=True, text=True, timeout=300,
                          env={**os.environ, "DISPLAY": xvfb_display})
    assert done.returncode == 0, done.stderr
    ok, said = agrees(read_png(shot), render_png(name, tmp_path, FLAGS),
                      interior(name, size))
    assert ok, f"view --screenshot against render: {said}"


def test_encoding_left_out_on_one_side_fails(page, tmp_path):
    """The sabotage: the page encodes, the reference does not (its stage is the same
    but for the encoding): the rule that the sides pass must fail."""
    name = "course"
    size = size_of(name)
    folder = tmp_path / "web"
    assert main(["web", str(SCENES[name]), "-o", str(folder), *FLAGS]) == 0
    web = browser_image(page, folder, size)
    linear = render_png(name, tmp_path, ["--tone-map", "aces", "--exposure", "1.5"])
    ok, said = agrees(web, linear, interior(name, size))
    assert not ok, f"the encoding left out went unnoticed: {said}"
    ok, said = agrees(api_image(name, Output("aces", "linear", 1.5)),
                      render_png(name, tmp_path, FLAGS), interior(name, size))
    assert not ok, f"the API without the encoding went unnoticed: {said}"


#: a dithered picture against render's: the share of interior pixels whose level may
#: differ, over the share that differs without a dither (measured in the same test). Both
#: sides add the same offset, a function of gl_FragCoord alone, before rounding: a pixel
#: differs only where the two float32 pipelines' ulp-sized difference lands on a level's
#: half, as without a dither (4.2 % of course.toml's pixels by one level, SwiftShader
#: against llvmpipe, dithered or not); an offset missing or moved changes about a
#: quarter of them (the mean |offset| is a quarter level)
DITHER_OVER_PLAIN = 1.5
DITHER_SLACK = 0.002


def _differing(image: np.ndarray, reference: np.ndarray, mask: np.ndarray) -> float:
    return float((np.abs(image.astype(int) - reference.astype(int)).max(axis=-1) > 0)[mask]
                 .mean())


def _page(page, tmp_path: Path, name: str, target: str, flags: list[str]) -> np.ndarray:
    folder = tmp_path / f"web-{target}-{len(flags)}"
    assert main(["web", str(SCENES[name]), "-o", str(folder), "--target", target, *flags]) == 0
    return browser_image(page, folder, size_of(name))


def test_a_dithered_picture_is_the_same_everywhere(page, tmp_path):
    """``--dither bayer``: the page on WebGL2 and WebGL1 and the API draw render's
    dithered picture: no more pixels differ than without a dither (DITHER_OVER_PLAIN);
    the undithered render (the sabotage: the dither left out on one side) differs in
    several times more."""
    name = "course"
    mask = interior(name, size_of(name))
    flags = [*FLAGS, "--dither", "bayer"]
    plain_render = render_png(name, tmp_path, FLAGS)
    bound = DITHER_OVER_PLAIN * _differing(_page(page, tmp_path, name, "es300", FLAGS),
                                           plain_render, mask) + DITHER_SLACK
    reference = render_png(name, tmp_path, flags)
    sides = {"api": api_image(name, Output("aces", "srgb", 1.5, "bayer"))}
    for target in ("es300", "es100"):
        sides[f"web {target}"] = _page(page, tmp_path, name, target, flags)
    for side, image in sides.items():
        share = _differing(image, reference, mask)
        print(f"{side}: {100 * share:.3f} % of pixels differ (bound {100 * bound:.3f} %)")
        assert share <= bound, f"{side}: {100 * share:.2f} % of pixels differ"
    sabotage = _differing(plain_render, reference, mask)
    assert sabotage > 3 * bound, f"the dither left out: {100 * sabotage:.2f} % differ"


def test_set_exposure_at_run_time_is_render_at_that_exposure(page, tmp_path):
    """``setExposure(scene, x)`` on the page (its exposure a uniform, and the background,
    which no pair draws, cleared through stage.js's float64 stage): the frame is render's
    at exposure x by the rule above, its background level for level. The sabotage: the
    background the page started with (what setExposure left before) is not render's."""
    from .helpers import open_page, read_canvas

    name = "course"
    size = size_of(name)
    folder = tmp_path / "web"
    assert main(["web", str(SCENES[name]), "-o", str(folder), *FLAGS]) == 0
    open_page(page, folder, size=f"{size[0]}x{size[1]}", antialias=0)
    before = read_canvas(page)
    page.evaluate("() => shadergenRuntime.setExposure(shadergenPage.scene, 4)")
    after = read_canvas(page)
    brighter = render_png(name, tmp_path, ["--tone-map", "aces", "--encoding", "srgb",
                                           "--exposure", "4"])
    ok, said = agrees(after, brighter, interior(name, size))
    assert ok, f"setExposure(4) against render --exposure 4: {said}"
    corner = (0, 0)
    assert after[corner].tolist() == brighter[corner].tolist()
    assert before[corner].tolist() != brighter[corner].tolist()
