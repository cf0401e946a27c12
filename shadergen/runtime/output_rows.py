"""``shadergen accuracy``'s output-stage table (docs/output.md): each tone map against
its float64 reference, each encoding against its own and against the exact sRGB curve,
in 8-bit levels, with the time of a full-frame pass of each module on this GL.

The errors are :func:`shadergen.runtime.output.measure`'s. A row passes when its module's
GLSL is within ``TOLERANCE_LEVELS`` of its own reference; an encoding's distance from
exact sRGB is what the approximation costs in the picture, reported, never failed.
"""

from __future__ import annotations

import math
import random
import statistics
import time
from dataclasses import dataclass

import moderngl
import numpy as np

from ..accuracy.timing import WARMUP
from ..glsl import library_for
from ..output import DITHERS, ENCODINGS, TONE_MAPS, StageModule
from ..templating import read_snippet, render
from .output import BANDING_LEVELS, BANDING_TILE, PROBE_WIDTH, measure

__all__ = ["OutputRow", "TOLERANCE_LEVELS", "measure_rows", "table"]

#: the largest error a module's GLSL may have against its reference, in 8-bit levels:
#: float32 evaluation is 1e-4 levels off (AgX's log and matrices 0.0075), a wrong
#: formula whole levels
TOLERANCE_LEVELS = 0.05


@dataclass
class OutputRow:
    kind: str  # "tone map", "encoding" or "dither"
    name: str
    title: str
    vs_reference: float  # largest error against the module's float64 reference, levels
    vs_srgb: float = math.nan  # an encoding's, against the exact sRGB curve
    levels_off: float = math.nan  # share of inputs whose 8-bit level differs from sRGB's
    ms: float = math.nan  # median time of one full-frame pass of the module alone
    ms_over_copy: float = math.nan  # that, less the linear encoding's (a copy)
    banding: float = math.nan  # a dither's: the largest 8 x 8 tile-mean error on a gradient

    @property
    def ok(self) -> bool:
        return self.vs_reference <= TOLERANCE_LEVELS  # NaN fails


def _program(ctx: moderngl.Context, module: type[StageModule]) -> moderngl.Program:
    """``module`` alone on a texture of inputs; with no function (linear), a copy."""
    path = module.path()
    source = read_snippet(path) if path is not None else ""
    fragment = render("output_probe.glsl.j2", {
        "version_line": "#version 330 core", "title": module.title,
        "origin": path.name if path is not None else "-", "source": source,
        "function": module.function, "constants": library_for([source], "highp").constants})
    vertex = render("screen_vertex.glsl.j2", {"version_line": "#version 330 core", "es": False,
                                               "generator": "shadergen", "key": "-",
                                               "title": f"output timing: {module.title}"})
    return ctx.program(vertex_shader=vertex, fragment_shader=fragment)


def pass_times(ctx: moderngl.Context, modules: list[type[StageModule]], size: int,
               frames: int) -> list[float]:
    """Median seconds of a size x size pass of each module (inputs in a float texture,
    an RGBA8 target as a screen's), interleaved in a new order each round, after
    ``WARMUP`` rounds (llvmpipe compiles at the first draw), as accuracy/timing.py does."""
    values = 10.0 ** np.random.default_rng(24).uniform(-3, 1, (size * size, 3))
    texture = ctx.texture((size, size), 3, values.astype(np.float32).tobytes(), dtype="f4")
    target = ctx.framebuffer(ctx.renderbuffer((size, size), 4))
    progs = [_program(ctx, m) for m in modules]
    vaos = [ctx.vertex_array(p, []) for p in progs]
    times: list[list[float]] = [[] for _ in modules]
    order = list(range(len(modules)))
    try:
        target.use()
        ctx.viewport = (0, 0, size, size)
        texture.use(0)
        for round_ in range(WARMUP + frames):
            random.Random(round_).shuffle(order)
            for i in order:
                start = time.perf_counter()
                vaos[i].render(moderngl.TRIANGLES, vertices=3)
                ctx.finish()
                if round_ >= WARMUP:
                    times[i].append(time.perf_counter() - start)
    finally:
        for thing in (*vaos, *progs, target.color_attachments[0], target, texture):
            thing.release()
    return [statistics.median(t) for t in times]


def measure_rows(ctx: moderngl.Context, size: int = 1024, frames: int = 0) -> list[OutputRow]:
    """A row per tone map and encoding of the catalogue; ``frames`` > 0 times them."""
    rows = [OutputRow(r["kind"], r["name"], r["title"], r["vs_reference"],
                      r.get("vs_srgb", math.nan), r.get("levels_off", math.nan),
                      banding=r.get("banding", math.nan))
            for r in measure(ctx)]
    if frames > 0:
        # the linear encoding has no function: its pass is the copy the others add to
        # (and no dither's pass is that copy too)
        kinds = {"tone map": TONE_MAPS, "encoding": ENCODINGS, "dither": DITHERS}
        modules = [(kind, m) for kind, catalogue in kinds.items() for m in catalogue.values()]
        seconds = pass_times(ctx, [m for _, m in modules], size, frames)
        by_name = {(kind, m.name): s for (kind, m), s in zip(modules, seconds)}
        copy = by_name[("encoding", "linear")]
        for row in rows:
            row.ms = 1e3 * by_name[(row.kind, row.name)]
            row.ms_over_copy = row.ms - 1e3 * copy
    return rows


def _f(x: float, digits: str = ".5f") -> str:
    return "-" if math.isnan(x) else format(x, digits)


def table(rows: list[OutputRow], size: int, frames: int, renderer: str) -> str:
    head = ["output stage", "module", "vs reference", "vs sRGB", "levels off", "banding", "ok",
            "ms", "+ms"]
    lines = [[r.kind, r.name, _f(r.vs_reference), _f(r.vs_srgb, ".4g"),
              "-" if math.isnan(r.levels_off) else f"{100 * r.levels_off:.3g} %",
              _f(r.banding, ".3f"), "ok" if r.ok else "FAIL", _f(r.ms, ".2f"),
              _f(r.ms_over_copy, "+.2f")]
             for r in rows]
    widths = [max(len(h), *(len(line[i]) for line in lines)) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" if i < 2 else f"{{:>{w}}}" for i, w in enumerate(widths))
    out = [fmt.format(*head), fmt.format(*["-" * w for w in widths])]
    out += [fmt.format(*line) for line in lines]
    timed = (f"ms: median of {frames} full-frame passes of the module alone at "
             f"{size}x{size} on {renderer or 'this GL'}; +ms: less the linear "
             "encoding's, a pass that copies its input" if frames > 0
             else "no timing (--frames 0)")
    out += ["", "Largest error on GL in 8-bit levels (x 255): a tone map against its float64 "
            "reference over 0 and 1e-4 to 1e4, an encoding against its own and against the "
            "exact sRGB curve over [0, 1]; levels off: inputs whose 8-bit level differs from "
            f"exact sRGB's; banding: a dither's (none among them) largest error of the mean "
            f"8-bit level of a tile of {BANDING_TILE} x {BANDING_TILE} pixels, on a gradient "
            f"of {BANDING_LEVELS} levels over {PROBE_WIDTH} pixels; ok: within "
            f"{TOLERANCE_LEVELS} levels of its reference; {timed}."]
    return "\n".join(out)
