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
from ..output import (ENCODINGS, EXPOSURE_UNIFORM, TONE_MAPS, Output, StageModule, srgb_exact,
                      template_stage)

__all__ = ["display_background", "measure", "output_stage", "run_module", "write_exposure"]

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


def run_module(ctx: moderngl.Context, module: type[StageModule], x: np.ndarray) -> np.ndarray:
    """``module``'s GLSL function on each row of ``x`` (float32 in, RGBA32F out)."""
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
    width = 1024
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


def measure(ctx: moderngl.Context) -> list[dict[str, Any]]:
    """Each module's largest error on GL against its float64 reference, in 8-bit levels
    (x 255) of its output; encodings also against the exact sRGB curve, with the share
    of inputs whose rounded 8-bit level differs from exact sRGB's."""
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
    return rows
