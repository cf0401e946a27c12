"""The output stage's figure (docs/output.md, README): one scene, each tone map side by
side, sRGB-encoded, with a highlight far past 1 that the clamp (``none``) clips.

``python scripts/output_figure.py [OUT.png]`` renders the scene below through the real
``shadergen render`` (in this process) once per tone map of the catalogue (TONE_MAPS)
and writes the panels in one row, each named, into docs/output_tonemaps.png.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from shadergen.cli import main
from shadergen.output import TONE_MAPS

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "output_tonemaps.png"
PANEL = 256  # pixels a side
LABEL = 22  # pixels of the strip under each panel

# a glossy orange ball and a blue one on a grey floor under a key light about 10x too
# bright for [0, 1] (a diffuse radiance of ~5 on the ball, its highlight ~60), a dim fill
SCENE = """
name = "tonemaps"
target = "glsl330"
background = [0.02, 0.02, 0.03]

[camera]
position = [0.0, 1.6, 4.2]
look_at = [0.0, 0.75, 0.0]
fov = 38

[[lights]]
kind = "ambient"
color = [0.03, 0.03, 0.04]

[[lights]]
kind = "positional"
position = [2.0, 3.0, 2.5]
color = [60.0, 55.0, 48.0]

[[lights]]
kind = "directional"
direction = [-1.0, 0.6, 0.4]
color = [0.15, 0.18, 0.25]

[[objects]]
name = "floor"
mesh = "plane"
scale = 20
[objects.material]
diffuse = "lambert"
kd = [0.45, 0.45, 0.45]

[[objects]]
name = "orange ball"
mesh = "sphere"
translate = [-0.55, 0.75, 0.0]
scale = 0.75
[objects.material]
diffuse = "lambert"
specular = "blinn_phong"
kd = [0.8, 0.35, 0.08]
ks = [0.6, 0.6, 0.6]
ns = 96

[[objects]]
name = "blue ball"
mesh = "sphere"
translate = [0.95, 0.45, -0.6]
scale = 0.45
[objects.material]
diffuse = "lambert"
specular = "blinn_phong"
kd = [0.1, 0.25, 0.75]
ks = [0.5, 0.5, 0.5]
ns = 64
"""


def panels(folder: Path) -> list[tuple[str, Image.Image]]:
    """Each tone map's picture of SCENE, sRGB-encoded, through ``shadergen render``."""
    scene = folder / "tonemaps.toml"
    scene.write_text(SCENE, encoding="utf-8")
    out = []
    for name in TONE_MAPS:
        png = folder / f"{name}.png"
        status = main(["render", str(scene), "--tone-map", name, "--encoding", "srgb",
                       "--size", f"{PANEL}x{PANEL}", "-o", str(png)])
        if status != 0:
            raise SystemExit(f"output_figure: render --tone-map {name} exited {status}")
        out.append((name, Image.open(png).convert("RGB")))
    return out


def figure(pictures: list[tuple[str, Image.Image]]) -> Image.Image:
    """The panels in one row, each tone map's title under it."""
    sheet = Image.new("RGB", (PANEL * len(pictures), PANEL + LABEL), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for i, (name, picture) in enumerate(pictures):
        sheet.paste(picture, (i * PANEL, 0))
        title = TONE_MAPS[name].title
        width = draw.textlength(title)
        draw.text((i * PANEL + (PANEL - width) / 2, PANEL + 5), title, fill=(0, 0, 0))
    return sheet


def clipped_share(picture: Image.Image) -> float:
    """The share of pixels with a channel at 255: what clipped."""
    return float((np.asarray(picture) == 255).any(axis=2).mean())


def run(path: Path = OUT) -> None:
    with tempfile.TemporaryDirectory(prefix="shadergen-figure-") as tmp:
        pictures = panels(Path(tmp))
        for name, picture in pictures:
            print(f"{name}: {100 * clipped_share(picture):.1f} % of pixels clip a channel")
        figure(pictures).save(path, optimize=True)
    print(f"wrote {path}")


if __name__ == "__main__":
    run(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT)
