"""The README's picture of three.js against shadergen on a glTF file (docs/gltf_three.png):

    .venv/bin/python -m tests.web.gltf_figure docs/gltf_three.png

For the sphere grid of tests/gltf/scenes.py (metallic along x, roughness along y) under
its directional light, and its point light in a second row, four panels side by side,
sRGB, each PANEL pixels: three.js 0.187 as it stands (MeshStandardMaterial), three.js
with its two departures from glTF off (gltf_three.html's multiscatter and
geometry_roughness), ``shadergen render --gltf-brdf mix``, and |shadergen - three.js
(departures off)| x 10 per channel in 8-bit levels. tests/web/test_gltf_three.py says
what each difference is. Needs what the browser tests need: Playwright, Chromium and
tests/web/npm's three.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from shadergen.cli import main as shadergen

from ..gltf import scenes
from .conftest import CHROMIUM_ARGS, chromium_path
from .gltf_three import three_render

PANEL = (320, 240)
#: three.js's departures from glTF's BRDF that the second panel turns off
DEPARTURES = ("multiscatter", "geometry_roughness")
#: the difference panel's gain: one level of difference shows as DIFF_GAIN levels
DIFF_GAIN = 10
LIGHTS = ("directional", "point")
LABEL_HEIGHT = 22
ROW_LABEL_HEIGHT = 20
FONT_SIZE = 14


def render(path: Path, size: tuple[int, int]) -> np.ndarray:
    """``shadergen render FILE --gltf-brdf mix --encoding srgb --samples 0`` as uint8 RGB."""
    with tempfile.TemporaryDirectory() as tmp:
        png = Path(tmp) / "render.png"
        args = ["render", str(path), "-o", str(png), "--size", f"{size[0]}x{size[1]}",
                "--samples", "0", "--encoding", "srgb", "--gltf-brdf", "mix"]
        with contextlib.redirect_stdout(io.StringIO()):  # its "wrote ..." line
            done = shadergen(args)
        if done != 0:
            raise SystemExit(f"shadergen {' '.join(args)} failed")
        with Image.open(png) as img:
            return np.asarray(img.convert("RGB")).copy()


def panels(page: object, path: Path, size: tuple[int, int]) -> list[tuple[str, np.ndarray]]:
    """The four labelled panels of one asset."""
    stock = three_render(page, path, size)
    neutral = three_render(page, path, size, neutral=DEPARTURES)
    ours = render(path, size)
    diff = np.abs(ours.astype(int) - neutral.astype(int))
    largest = int(diff.max())
    diff = np.minimum(diff * DIFF_GAIN, 255).astype(np.uint8)
    return [("three.js 0.187, stock", stock),
            ("three.js, both departures off", neutral),
            ("shadergen render, mix", ours),
            (f"|shadergen - three.js off| x {DIFF_GAIN} (max {largest}, edges)", diff)]


def compose(rows: Sequence[tuple[str, list[tuple[str, np.ndarray]]]],
            size: tuple[int, int]) -> Image.Image:
    """The rows of panels, a row's title above it and each panel's label above the panel."""
    font = ImageFont.load_default(size=FONT_SIZE)
    columns = max(len(p) for _, p in rows)
    row_height = ROW_LABEL_HEIGHT + LABEL_HEIGHT + size[1]
    out = Image.new("RGB", (columns * size[0], len(rows) * row_height), (24, 24, 28))
    draw = ImageDraw.Draw(out)
    for r, (title, row) in enumerate(rows):
        top = r * row_height
        draw.text((6, top + 3), title, fill=(255, 230, 150), font=font)
        for c, (label, image) in enumerate(row):
            x = c * size[0]
            draw.text((x + 6, top + ROW_LABEL_HEIGHT + 3), label, fill=(230, 230, 230), font=font)
            out.paste(Image.fromarray(image), (x, top + ROW_LABEL_HEIGHT + LABEL_HEIGHT))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.web.gltf_figure",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("out", type=Path, help="the PNG to write")
    parser.add_argument("--lights", default=",".join(LIGHTS),
                        help=f"the grid's lights, a row each (default {','.join(LIGHTS)})")
    args = parser.parse_args(argv)
    from playwright.sync_api import sync_playwright

    exe = chromium_path()
    if exe is None:
        raise SystemExit("Chromium is not installed (Debian/Ubuntu: apt-get install chromium)")
    rows = []
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        try:
            page = browser.new_context(viewport={"width": PANEL[0], "height": PANEL[1]},
                                       device_scale_factor=1).new_page()
            for light in args.lights.split(","):
                path = scenes.sphere_grid(Path(tmp), [light])
                title = (f"glTF sphere grid, {light} light (KHR_lights_punctual): metallic "
                         f"0 to 1 left to right, roughness 0.05 to 1 bottom to top")
                rows.append((title, panels(page, path, PANEL)))
        finally:
            browser.close()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    compose(rows, PANEL).save(args.out, optimize=True)
    print(f"wrote {args.out} ({args.out.stat().st_size // 1024} KB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
