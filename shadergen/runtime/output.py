"""The output stage at run time (docs/output.md): the exposure uniform written, the
background cleared to what the stage makes of it, and the 8-bit read-back.

A forward pair with a stage, or the deferred copy with one, declares ``uExposure``;
writing it is all a change of exposure costs (no program is compiled). The
background is no pair's output, so it is cleared to the stage's float64 value of the
background colour (``Output.apply``), the value a surface of that radiance would get.
"""

from __future__ import annotations

from typing import Any

import moderngl
import numpy as np

from ..glsl import library_for
from ..output import (DITHERS, ENCODINGS, EXPOSURE_UNIFORM, TONE_MAPS, Output, StageModule,
                      srgb_exact, template_stage)

__all__ = ["banding", "display_background", "measure", "output_stage", "probe_xy",
           "run_module", "write_exposure"]

#: the template's stage (shadergen.output.template_stage)
output_stage = template_stage


def write_exposure(prog: moderngl.Program, output: Output | None) -> None:
    """``uExposure`` of ``prog``, where it has one (a pair without a stage has none)."""
    if output is not None and EXPOSURE_UNIFORM in prog:
        prog[EXPOSURE_UNIFORM].write(np.float32(output.exposure).tobytes())


def display_background(scene: Any) -> tuple[float, float, float]:
    """The colour a frame of ``scene`` clears to: its background through its stage."""
    output = getattr(scene, "output", None)
    if output is None:
        return tuple(scene.background)
    r, g, b = (float(x) for x in output.apply(np.asarray(scene.background)))
    return (r, g, b)


# -- the stage's error against its references, on this GL driver ------------------------------

#: the measured inputs: encodings over [0, 1] (every 1/65535), tone maps over 1e-4 to 1e4
#: (log-spaced greys, then random colours of that range) and their stiff inputs
ENCODING_INPUTS = 65536
TONE_MAP_INPUTS = 65536


def module_inputs(module: type[StageModule], encoding: bool) -> np.ndarray:
    """(n, 3) float32 inputs of ``module``: greys, colours, and its stiff values."""
    if encoding:
        grey = np.linspace(0.0, 1.0, ENCODING_INPUTS)
        colours = np.random.default_rng(24).random((ENCODING_INPUTS, 3))
    else:
        grey = np.concatenate([[0.0], np.geomspace(1e-4, 1e4, TONE_MAP_INPUTS - 1)])
        colours = 10.0 ** np.random.default_rng(24).uniform(-4, 4, (TONE_MAP_INPUTS, 3))
    stiff = np.array([s for s, _ in module.stiff] or [0.5])
    stiff = np.concatenate([stiff * f for f in (1 - 1e-6, 1.0, 1 + 1e-6)])
    x = np.concatenate([np.repeat(grey[:, None], 3, 1), colours,
                        np.repeat(stiff[:, None], 3, 1)])
    return x.astype(np.float32)


#: the probe's texture width: input i is the pixel (i % PROBE_WIDTH, i // PROBE_WIDTH)
PROBE_WIDTH = 1024


def probe_xy(n: int) -> np.ndarray:
    """The window coordinates (gl_FragCoord.xy, pixel centres) of the probe's n inputs."""
    i = np.arange(n)
    return np.stack([i % PROBE_WIDTH + 0.5, i // PROBE_WIDTH + 0.5], axis=1)


def run_module(ctx: moderngl.Context, module: type[StageModule], x: np.ndarray) -> np.ndarray:
    """``module``'s GLSL function on each row of ``x`` (float32 in, RGBA32F out), input i
    at the pixel :func:`probe_xy` gives."""
    from ..templating import read_snippet, render

    path = module.path()
    if path is None:
        return x.astype(np.float64)
    source = read_snippet(path)
    fragment = render("output_probe.glsl.j2", {
        "version_line": "#version 330 core", "title": module.title, "origin": path.name,
        "source": source, "function": module.function,
        "constants": library_for([source], "highp").constants})
    vertex = render("screen_vertex.glsl.j2", {"version_line": "#version 330 core", "es": False,
                                               "generator": "shadergen", "key": "-",
                                               "title": f"output probe: {module.title}"})
    width = PROBE_WIDTH
    height = -(-len(x) // width)
    padded = np.zeros((width * height, 3), np.float32)
    padded[:len(x)] = x
    texture = ctx.texture((width, height), 3, padded.tobytes(), dtype="f4")
    target = ctx.framebuffer(ctx.renderbuffer((width, height), 4, dtype="f4"))
    prog = ctx.program(vertex_shader=vertex, fragment_shader=fragment)
    vao = ctx.vertex_array(prog, [])
    try:
        target.use()
        ctx.viewport = (0, 0, width, height)
        texture.use(0)
        prog["uInput"].value = 0
        vao.render(moderngl.TRIANGLES, vertices=3)
        out = np.frombuffer(target.read(components=3, dtype="f4"), np.float32)
        return out.reshape(-1, 3)[:len(x)].astype(np.float64)
    finally:
        for thing in (vao, prog, target.color_attachments[0], target, texture):
            thing.release()


#: the banding measure's gradient: display values rising by BANDING_LEVELS levels across
#: the probe's width (a band every PROBE_WIDTH / BANDING_LEVELS pixels without a dither),
#: BANDING_ROWS rows high, read as the eye does a fine pattern: each BANDING_TILE^2 tile's
#: mean
BANDING_LEVELS = 8
BANDING_ROWS = 64
BANDING_TILE = 8


def banding(ctx: moderngl.Context, module: type[StageModule]) -> float:
    """The largest error, in levels, of a BANDING_TILE^2 tile's mean 8-bit level against
    the mean of the exact values it shows, over a slow gradient of display values written
    through ``module`` (a dither, or none) and rounded to 8 bits as a UNORM8 target does.
    Without a dither a tile inside a band is up to half a level off (the steps); an ordered
    dither over its whole period makes the tile's mean the value's."""
    n = PROBE_WIDTH * BANDING_ROWS
    column = np.arange(n) % PROBE_WIDTH
    v = (16.0 + BANDING_LEVELS * column / (PROBE_WIDTH - 1)) / 255.0  # from level 16 up
    x = np.repeat(v[:, None], 3, 1).astype(np.float32)
    shown = np.rint(255.0 * np.clip(run_module(ctx, module, x), 0.0, 1.0))[:, 0]
    exact = 255.0 * x[:, 0].astype(np.float64)
    return float(np.abs(_tile_means(shown) - _tile_means(exact)).max())


def _tile_means(a: np.ndarray) -> np.ndarray:
    t = BANDING_TILE
    return a.reshape(BANDING_ROWS // t, t, PROBE_WIDTH // t, t).mean(axis=(1, 3))


def measure(ctx: moderngl.Context) -> list[dict[str, Any]]:
    """Each module's largest error on GL against its float64 reference, in 8-bit levels
    (x 255) of its output; encodings also against the exact sRGB curve, with the share
    of inputs whose rounded 8-bit level differs from exact sRGB's; dithers (none among
    them) with the banding they leave (:func:`banding`)."""
    rows = []
    for name, module in {**TONE_MAPS, **ENCODINGS}.items():
        encoding = name in ENCODINGS
        x = module_inputs(module, encoding)
        got = run_module(ctx, module, x)
        want = module.reference(x.astype(np.float64))
        row: dict[str, Any] = {"kind": "encoding" if encoding else "tone map", "name": name,
                               "title": module.title,
                               "vs_reference": float(np.abs(got - want).max() * 255)}
        if encoding:
            exact = srgb_exact(x.astype(np.float64))
            row["vs_srgb"] = float(np.abs(got - exact).max() * 255)
            row["levels_off"] = float((np.rint(got * 255) != np.rint(exact * 255)).mean())
        rows.append(row)
    for name, module in DITHERS.items():
        x = module_inputs(module, True)
        got = run_module(ctx, module, x)
        want = module.reference(x.astype(np.float64), probe_xy(len(x)))
        rows.append({"kind": "dither", "name": name, "title": module.title,
                     "vs_reference": float(np.abs(got - want).max() * 255),
                     "banding": banding(ctx, module)})
    return rows
