"""The built-in showcase: one row of spheres per BRDF, a parameter sweep along each row.

It is an ordinary scene description (so ``shadergen view`` can open it too),
built through :func:`shadergen.scene_file.parse` with every key checked, plus
the captions that :func:`annotate` writes beside the spheres.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..registry import DEFAULT_REGISTRY, Registry
from ..scene_file import SceneDescription, parse
from .transforms import look_at, perspective

COLUMNS = 5
SPACING_X = 2.5  # sphere radius 1: half a radius between neighbours
SPACING_Y = 2.75  # room for a caption under each sphere
DEFAULT_SIZE = (960, 1200)


@dataclass(frozen=True)
class Row:
    title: str
    material: dict[str, Any]  # the scene-file table shared by the row
    param: str  # the key swept along the row
    values: tuple[Any, ...]
    labels: tuple[str, ...]  # what is written under each sphere


def _sweep(title: str, material: dict[str, Any], param: str, values: tuple[float, ...],
           label: str) -> Row:
    return Row(title, material, param, values, tuple(label.format(v) for v in values))


ALBEDO = (0.3, 0.45, 0.6, 0.8, 1.0)

ROWS = (
    Row("Lambert", {"diffuse": "lambert"}, "kd",
        tuple([0.85 * k, 0.35 * k, 0.25 * k] for k in ALBEDO),
        tuple(f"Kd x {k:g}" for k in ALBEDO)),
    _sweep("Minnaert", {"diffuse": "minnaert", "kd": [0.75, 0.55, 0.25]}, "m",
           (0.0, 0.25, 0.5, 1.0, 2.0), "m {:g}"),
    _sweep("Oren-Nayar", {"diffuse": "oren_nayar", "kd": [0.4, 0.75, 0.35]}, "sigma2",
           (0.0, 0.25, 0.5, 0.75, 1.0), "sigma2 {:g}"),
    _sweep("Phong", {"diffuse": "lambert", "specular": "phong", "kd": [0.2, 0.45, 0.75],
                     "ks": [0.8, 0.8, 0.8]}, "ns", (4.0, 16.0, 64.0, 256.0, 1024.0), "ns {:g}"),
    _sweep("Blinn-Phong", {"diffuse": "lambert", "specular": "blinn_phong",
                           "kd": [0.45, 0.3, 0.75], "ks": [0.8, 0.8, 0.8]}, "ns",
           (16.0, 64.0, 256.0, 1024.0, 4096.0), "ns {:g}"),
    _sweep("Cook-Torrance", {"diffuse": "lambert", "specular": "cook_torrance",
                             "kd": [0.75, 0.3, 0.55], "ks": [1.0, 1.0, 1.0], "f0": 0.25},
           "roughness", (0.1, 0.3, 0.5, 0.7, 0.9), "roughness {:g}"),
    _sweep("Toon", {"diffuse": "lambert", "specular": "blinn_phong", "toon": True, "ns": 64,
                    "kd": [0.9, 0.65, 0.2], "ks": [0.6, 0.6, 0.6], "diffuse_level1": 0.5,
                    "diffuse_level2": 0.5, "diffuse_step2": 0.9},
           "diffuse_step1", (0.05, 0.2, 0.4, 0.6, 0.8), "step1 {:g}"),
)

LIGHTS = (
    {"kind": "ambient", "color": [0.012, 0.012, 0.015]},
    {"kind": "directional", "direction": [-1.0, 1.2, 1.6], "color": [0.8, 0.78, 0.72]},
    # at about 14 units from the grid: colour / d^2 gives about 0.2
    {"kind": "positional", "position": [9.0, -5.0, 9.0], "color": [24.0, 34.0, 55.0]},
    # about 17 units away: a warm disc over the middle of the grid
    {"kind": "spot", "position": [0.0, 9.0, 14.0], "direction": [0.0, -9.0, -14.0],
     "angle_min": 16.0, "angle_max": 22.0, "color": [110.0, 90.0, 60.0]},
)


#: the output stage docs/output.md recommends for a material preview: Khronos PBR Neutral
#: (it keeps base colours) and the exact sRGB curve, at an exposure that leaves the
#: brightest diffuse spheres below Neutral's knee
OUTPUT = {"tone_map": "neutral", "encoding": "srgb", "exposure": 0.7}
#: linear; (9, 9, 25) of 255 through OUTPUT (Neutral's toe lowers every channel by about
#: the smallest one: a dark grey turns dark blue)
BACKGROUND = (0.03, 0.03, 0.04)


def _centre(row: int, column: int) -> tuple[float, float, float]:
    x = (column - (COLUMNS - 1) / 2.0) * SPACING_X
    y = ((len(ROWS) - 1) / 2.0 - row) * SPACING_Y
    return (x, y, 0.0)


def _camera() -> dict[str, Any]:
    # the look-at point sits left of the grid's centre: the row titles go in the gap
    return {"position": [-1.6, 0.0, 42.0], "look_at": [-1.6, 0.0, 0.0], "fov": 27.0,
            "near": 30.0, "far": 60.0}


def table() -> dict[str, Any]:
    """The showcase as a scene-file table (what a TOML file would hold)."""
    objects = []
    for r, row in enumerate(ROWS):
        for c, (value, label) in enumerate(zip(row.values, row.labels)):
            mat: dict[str, Any] = dict(row.material)
            mat[row.param] = value
            objects.append({"name": f"{row.title} {label}", "mesh": "sphere",
                            "translate": list(_centre(r, c)), "material": mat})
    return {"name": "showcase", "background": list(BACKGROUND), "camera": _camera(),
            "lights": list(LIGHTS), "objects": objects, "output": dict(OUTPUT)}


def description(registry: Registry = DEFAULT_REGISTRY) -> SceneDescription:
    return parse(table(), name="showcase", where="showcase", registry=registry)


def _project(points: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    cam = _camera()
    w, h = size
    m = perspective(cam["fov"], w / h, cam["near"], cam["far"]) @ look_at(
        cam["position"], cam["look_at"], (0.0, 1.0, 0.0))
    clip = np.c_[points, np.ones(len(points))] @ m.T
    ndc = clip[:, :2] / clip[:, 3:4]
    return np.c_[(ndc[:, 0] + 1.0) * 0.5 * w, (1.0 - ndc[:, 1]) * 0.5 * h]


def annotate(rgb8: np.ndarray) -> np.ndarray:
    """Row titles left of each row, the swept value under each sphere."""
    from PIL import Image, ImageDraw, ImageFont

    h, w = rgb8.shape[:2]
    img = Image.fromarray(rgb8, "RGB")
    draw = ImageDraw.Draw(img)
    radius_px = _project(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), (w, h))
    r = float(radius_px[1, 0] - radius_px[0, 0])  # a unit sphere's radius on screen
    title_font = ImageFont.load_default(size=max(8, round(r * 0.42)))
    caption_font = ImageFont.load_default(size=max(6, round(r * 0.3)))
    stroke = max(1, round(r / 40))  # a dark outline keeps text readable over anything
    white, black = (235, 235, 235), (0, 0, 0)
    for ri, row in enumerate(ROWS):
        centres = _project(np.array([_centre(ri, c) for c in range(COLUMNS)]), (w, h))
        x0, y0 = centres[0]
        draw.text((x0 - 1.25 * r, y0), row.title, font=title_font, anchor="rm", fill=white,
                  stroke_width=stroke, stroke_fill=black)
        for (x, y), label in zip(centres, row.labels):
            draw.text((x, y + 1.08 * r), label, font=caption_font, anchor="mt", fill=white,
                      stroke_width=stroke, stroke_fill=black)
    return np.asarray(img)
