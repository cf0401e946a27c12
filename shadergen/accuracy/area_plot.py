"""Error against frame time for the extended lights, as an SVG written directly (no
plotting library): one panel per precision, one colour per BRDF, one marker per light
kind, and each BRDF's Pareto front over the kinds of a shape as a line."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from xml.sax.saxutils import escape

from shadergen.files import write_file

from .area import AreaRow, pareto

COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f")
MARKERS = ("circle", "square", "diamond", "triangle", "cross", "star")
W, H, PAD = 560, 420, 62


def _marker(shape: str, x: float, y: float, colour: str) -> str:
    if shape == "circle":
        return f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4.5" fill="{colour}"/>'
    if shape == "square":
        return f'<rect x="{x - 4:.1f}" y="{y - 4:.1f}" width="8" height="8" fill="{colour}"/>'
    if shape == "diamond":
        pts = f"{x},{y - 5.5} {x + 5.5},{y} {x},{y + 5.5} {x - 5.5},{y}"
    elif shape == "triangle":
        pts = f"{x},{y - 5.5} {x + 5},{y + 4} {x - 5},{y + 4}"
    elif shape == "cross":
        return (f'<path d="M{x - 5},{y - 5}L{x + 5},{y + 5}M{x - 5},{y + 5}L{x + 5},{y - 5}" '
                f'stroke="{colour}" stroke-width="2"/>')
    else:
        pts = " ".join(f"{x + r * math.sin(a * math.pi / 5):.1f},"
                       f"{y - r * math.cos(a * math.pi / 5):.1f}"
                       for a, r in zip(range(10), [6, 2.5] * 5))
    return f'<polygon points="{pts}" fill="{colour}"/>'


def _panel(rows: Sequence[AreaRow], precision: str, left: float, shape_of) -> list[str]:
    rows = [r for r in rows if r.precision == precision and math.isfinite(r.frame)
            and r.max_abs > 0]
    if not rows:
        return []
    xs = [math.log10(1e3 * r.frame) for r in rows]
    ys = [math.log10(r.max_abs) for r in rows]
    x0, x1 = math.floor(min(xs) * 4) / 4, math.ceil(max(xs) * 4) / 4 + 0.05
    y0, y1 = math.floor(min(ys)), math.ceil(max(ys))

    def px(v: float) -> float:
        return left + PAD + (v - x0) / (x1 - x0) * (W - 1.5 * PAD)

    def py(v: float) -> float:
        return H - PAD + (v - y0) / (y1 - y0) * (2 * PAD - H)

    out = [f'<rect x="{left + PAD}" y="{PAD}" width="{W - 1.5 * PAD}" height="{H - 2 * PAD}" '
           'fill="none" stroke="#444"/>',
           f'<text x="{left + W / 2:.0f}" y="{PAD - 14}" text-anchor="middle" '
           f'font-size="14">{escape(precision)}</text>']
    for e in range(int(y0), int(y1) + 1):
        out.append(f'<line x1="{left + PAD}" x2="{left + W - PAD / 2}" y1="{py(e):.1f}" '
                   f'y2="{py(e):.1f}" stroke="#ddd"/><text x="{left + PAD - 6}" '
                   f'y="{py(e) + 4:.1f}" text-anchor="end" font-size="11">1e{e}</text>')
    for tick in (0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000):
        v = math.log10(tick)
        if x0 <= v <= x1:
            out.append(f'<line x1="{px(v):.1f}" x2="{px(v):.1f}" y1="{PAD}" y2="{H - PAD}" '
                       f'stroke="#eee"/><text x="{px(v):.1f}" y="{H - PAD + 16}" '
                       f'text-anchor="middle" font-size="11">{tick:g}</text>')
    out.append(f'<text x="{left + W / 2:.0f}" y="{H - 18}" text-anchor="middle" '
               'font-size="12">frame time (ms, log)</text>')
    out.append(f'<text transform="translate({left + 16},{H / 2}) rotate(-90)" '
               'text-anchor="middle" font-size="12">max |error| against the float64 '
               'integral (log)</text>')
    brdfs = sorted({r.brdf for r in rows})
    kinds = sorted({r.kind for r in rows})
    front = pareto(rows, shape_of)
    for i, brdf in enumerate(brdfs):
        colour = COLOURS[i % len(COLOURS)]
        on = sorted((r for r in rows if r.brdf == brdf and (r.kind, r.brdf, r.precision)
                     in front), key=lambda r: r.frame)
        if len(on) > 1:
            pts = " ".join(f"{px(math.log10(1e3 * r.frame)):.1f},{py(math.log10(r.max_abs)):.1f}"
                           for r in on)
            out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" '
                       'stroke-width="1.5" stroke-opacity="0.7"/>')
        for r in rows:
            if r.brdf == brdf:
                out.append(_marker(MARKERS[kinds.index(r.kind) % len(MARKERS)],
                                   px(math.log10(1e3 * r.frame)),
                                   py(math.log10(r.max_abs)), colour))
    return out


def write_svg(rows: Sequence[AreaRow], path: Path, renderer: str = "", shape_of=None) -> None:
    """Panels for highp and mediump; a legend of BRDF colours and kind markers."""
    shape_of = shape_of or (lambda kind: kind.split("_")[0])
    precisions = [p for p in ("highp", "mediump") if any(r.precision == p for r in rows)]
    width = W * max(1, len(precisions))
    body = []
    for i, prec in enumerate(precisions):
        body += _panel(rows, prec, i * W, shape_of)
    brdfs = sorted({r.brdf for r in rows})
    kinds = sorted({r.kind for r in rows})
    y = H + 10
    for i, brdf in enumerate(brdfs):
        body.append(f'<rect x="{20 + 120 * i}" y="{y}" width="12" height="12" '
                    f'fill="{COLOURS[i % len(COLOURS)]}"/><text x="{36 + 120 * i}" '
                    f'y="{y + 11}" font-size="12">{escape(brdf)}</text>')
    for i, kind in enumerate(kinds):
        body.append(_marker(MARKERS[i % len(MARKERS)], 26 + 140 * i, y + 32, "#333"))
        body.append(f'<text x="{36 + 140 * i}" y="{y + 36}" font-size="12">{escape(kind)}</text>')
    body.append(f'<text x="20" y="{y + 62}" font-size="11">Lines: each BRDF\'s Pareto front '
                f'over the kinds of a shape (no other kind both faster and closer). '
                f'{escape(renderer)}</text>')
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{H + 86}" '
           f'font-family="sans-serif"><rect width="100%" height="100%" fill="white"/>'
           + "\n".join(body) + "</svg>\n")
    write_file(path, svg)
