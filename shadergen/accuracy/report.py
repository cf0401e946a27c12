"""Measure every variant (errors on seeded samples, frame time) and the stiff
catalogue, and write them as a terminal table, JSON, CSV and a scatter plot."""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import moderngl

from shadergen.files import write_file
from shadergen.registry import DEFAULT_REGISTRY, Registry

from . import samples
from .cases import Case
from .check import TARGET_PRECISIONS, CaseResult, Catalogue, compare, merge
from .probe import ProbeCache
from .timing import DEFAULT_FRAMES, DEFAULT_SIZE, frame_times
from .variants import Variant, model_error, variants

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: samples per variant (spread over its parameter grid)
DEFAULT_SAMPLES = 4096


@dataclass
class Row:
    """One measured variant."""

    model: str
    variant: str
    short: str
    light: str
    target: str
    precision: str
    default: bool
    max_abs: float
    p99_abs: float
    max_rel: float
    p99_rel: float
    #: max |error| / tolerance over the samples: <= 1 is within the derived tolerance
    ratio: float
    nonfinite: int
    samples: int
    #: max |reference - reference of the exact formula| where the variant approximates one
    vs_exact: float | None
    #: median frame time at size^2, seconds
    frame: float = math.nan
    #: frame time / the model's default variant at the same precision
    relative_time: float = math.nan

    @property
    def ok(self) -> bool:
        return self.nonfinite == 0 and self.ratio <= 1.0


@dataclass
class Report:
    size: int
    frames: int
    seed: int
    rows: list[Row] = field(default_factory=list)
    renderer: str = ""

    def as_json(self) -> dict[str, Any]:
        return {"size": self.size, "frames": self.frames, "seed": self.seed,
                "renderer": self.renderer,
                "timing": "median wall time of draw + ctx.finish(), variants interleaved",
                "rows": [asdict(r) for r in self.rows]}


def measure(ctx: moderngl.Context, *, size: int = DEFAULT_SIZE, frames: int = DEFAULT_FRAMES,
            n: int = DEFAULT_SAMPLES, seed: int = samples.SEED,
            chosen: Sequence[Variant] | None = None,
            progress: Callable[[str], None] | None = None,
            registry: Registry = DEFAULT_REGISTRY) -> Report:
    """Every variant of ``registry`` (or the ``chosen`` ones): errors and frame times."""
    cache = ProbeCache(ctx)
    report = Report(size, frames, seed, renderer=str(ctx.info.get("GL_RENDERER", "")))
    draws = []
    for v in chosen if chosen is not None else variants(registry):
        if progress:
            progress(v.name)
        groups = samples.groups(v.material, v.light_kind, n, seed)
        c = merge(compare(cache, groups, v.target, v.precision))
        s = c.stats()
        report.rows.append(Row(v.model, v.label, v.short, v.light_kind, v.target, v.precision,
                               v.is_default, s["max_abs"], s["p99_abs"], s["max_rel"],
                               s["p99_rel"], s["ratio"], s["nonfinite"], s["samples"],
                               model_error(v, groups)))
        draws.append((cache.probe(groups[0], v.target, v.precision), groups[0]))
    if frames > 0:
        # one interleaved session per precision: times are compared within a precision,
        # and a 60 ms mediump draw slows the 3 ms highp draw that follows it
        for prec in sorted({r.precision for r in report.rows}):
            index = [i for i, r in enumerate(report.rows) if r.precision == prec]
            if progress:
                progress(f"timing {len(index)} {prec} variants at {size}x{size}, "
                         f"{frames} frames each")
            times = frame_times(ctx, [draws[i] for i in index], size, frames)
            for i, t in zip(index, times):
                report.rows[i].frame = t
        _relative_times(report.rows)
    return report


def _relative_times(rows: list[Row]) -> None:
    base = {(r.model, r.precision): r.frame for r in rows if r.default}
    for r in rows:
        b = base.get((r.model, r.precision))
        if b:
            r.relative_time = r.frame / b


def _g(x: float | None, digits: int = 2) -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and math.isnan(x):
        return "-"
    if x == 0:
        return "0"
    if math.isinf(x):
        return "inf"
    return f"{x:.{digits}e}"


def table(report: Report) -> str:
    head = ["variant", "prec", "max abs", "p99 abs", "max rel", "p99 rel", "err/tol",
            "vs exact", "ms", "x dflt"]
    lines = []
    for r in report.rows:
        name = ("* " if r.default else "  ") + r.variant
        lines.append([name, r.precision, _g(r.max_abs), _g(r.p99_abs), _g(r.max_rel),
                      _g(r.p99_rel), f"{r.ratio:.3f}" if math.isfinite(r.ratio) else "NaN/Inf",
                      _g(r.vs_exact), "-" if math.isnan(r.frame) else f"{1e3 * r.frame:.2f}",
                      "-" if math.isnan(r.relative_time) else f"{r.relative_time:.2f}"])
    widths = [max(len(h), *(len(line[i]) for line in lines)) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" if i < 2 else f"{{:>{w}}}" for i, w in enumerate(widths))
    out = [fmt.format(*head), fmt.format(*["-" * w for w in widths])]
    out += [fmt.format(*line) for line in lines]
    out.append("")
    out.append(f"* default variant. Errors against the float64 reference over "
               f"{report.rows[0].samples if report.rows else 0} seeded samples (seed "
               f"{report.seed}); rel where |ref| >= 1e-4; err/tol <= 1: within the "
               "tolerance derived from GLSL's precision rules; vs exact: how far the "
               "formula itself is from the one it approximates; ms: median of "
               f"{report.frames} frames at {report.size}x{report.size} on "
               f"{report.renderer or 'this GL'}; x dflt: time / the default's.")
    return "\n".join(out)


def write_csv(report: Report, path: Path) -> None:
    write_rows_csv([asdict(r) for r in report.rows], path)


def write_rows_csv(rows: list[dict[str, Any]], path: Path) -> None:
    """``rows`` (dicts of the same keys) as CSV, the whole file or none (files.write_file)."""
    f = io.StringIO(newline="")
    w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else [])
    w.writeheader()
    w.writerows(rows)
    write_file(path, f.getvalue())


#: the plot's panel rows, top to bottom: a title and which rows it shows. A light row is
#: the base diffuse BRDF under one light kind; the others vary a BRDF (or the quantizer)
#: under a directional light: the two never share a panel
PANELS: tuple[tuple[str, Callable[[Row], bool]], ...] = (
    ("BRDF and toon variants (directional light)", lambda r: r.model != "light"),
    ("light kinds", lambda r: r.model == "light"),
)
#: the points' number labels: their offsets from the point (points), nearest first;
#: past LEADER a line joins number and point
_RADII = (6.0, 9.0, 13.0, 18.0, 24.0, 32.0, 42.0, 55.0)
_ANGLES = (0, 45, -45, 90, -90, 135, -135, 180)
LEADER = 13.0


def plot_rows(report: Report, panel: Callable[[Row], bool], precision: str) -> list[Row]:
    """The rows one panel shows: timed, of ``precision``, chosen by ``panel`` (a PANELS
    test). The directional-light row is the Lambert row (the same program): left out."""
    return [r for r in report.rows if r.precision == precision and not math.isnan(r.frame)
            and not (r.model == "light" and r.light == "directional") and panel(r)]


def figure(report: Report) -> Figure:
    """Scatter of max relative error (log) against frame time: a panel per PANELS row and
    precision, each point numbered and a key beside its panel (number, colour, label),
    the numbers placed where they overlap no other text and no point."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(16, 10), dpi=110)
    FigureCanvasAgg(fig)
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    # the keys wide enough for "glTF metallic-roughness filament" beside the next panel
    grid = fig.add_gridspec(len(PANELS), 4, width_ratios=(3, 1.8, 3, 1.8), left=0.05,
                            right=0.995, bottom=0.07, top=0.9, wspace=0.2, hspace=0.3)
    models = sorted({r.model for r in report.rows})
    colours = {m: _colour(i) for i, m in enumerate(models)}
    for i, (title, panel) in enumerate(PANELS):
        for j, prec in enumerate(("highp", "mediump")):
            ax = fig.add_subplot(grid[i, 2 * j])
            key = fig.add_subplot(grid[i, 2 * j + 1])
            key.axis("off")
            _panel(ax, key, plot_rows(report, panel, prec), colours, renderer)
            target = "glsl330" if prec == "highp" else "es300"
            ax.set_title(f"{title}, {prec} ({target})", fontsize=10)
            ax.set_xlabel(f"median frame time at {report.size}x{report.size} (ms)", fontsize=9)
            ax.set_ylabel("max relative error (float64 reference)", fontsize=9)
    fig.suptitle(f"shadergen accuracy: error against frame time, {report.renderer} "
                 f"({report.rows[0].samples if report.rows else 0} seeded samples per variant; "
                 "a star is a model's default variant; llvmpipe runs part of mediump in fp16)",
                 fontsize=10)
    return fig


def _colour(i: int) -> tuple[float, float, float, float]:
    import matplotlib

    return matplotlib.colormaps["tab10"](i % 10)  # type: ignore[no-any-return]


def _panel(ax: Axes, key: Axes, rows: Sequence[Row],
           colours: dict[str, tuple[float, float, float, float]], renderer: Any) -> None:
    """One panel's points, their numbers and its key (in the ``key`` axes beside it)."""
    from matplotlib.lines import Line2D

    ax.grid(True, which="both", alpha=0.3)
    if not rows:
        ax.set_yscale("log")
        ax.text(0.5, 0.5, "no rows", transform=ax.transAxes, ha="center", va="center")
        return
    xy = [(1e3 * r.frame, max(r.max_rel, 1e-9)) for r in rows]
    for (x, y), r in zip(xy, rows):
        ax.scatter(x, y, color=colours[r.model], s=110 if r.default else 35,
                   marker="*" if r.default else "o", edgecolor="black" if r.default else "none",
                   zorder=3, gid=r.variant)
    ax.set_yscale("log")  # after the points: one point alone has no log range
    # the limits are fixed before the numbers are placed (their window boxes depend on them),
    # with room around the points for a number on any side
    ax.margins(0.12, 0.15)
    ax.set_xlim(*ax.get_xlim())
    ax.set_ylim(*ax.get_ylim())
    _number(ax, xy, renderer)
    handles = [Line2D([], [], color=colours[r.model], linestyle="", marker="*" if r.default
                      else "o", markersize=9 if r.default else 5,
                      markeredgecolor="black" if r.default else "none",
                      label=f"{k}  {r.short}") for k, r in enumerate(rows, 1)]
    key.legend(handles=handles, loc="upper left", frameon=False, fontsize=8,
               handletextpad=0.3, borderaxespad=0.0)


def _number(ax: Axes, xy: Sequence[tuple[float, float]], renderer: Any) -> None:
    """Number the points 1, 2, ...: each number at the nearest offset (_RADII x _ANGLES)
    where its box overlaps no number placed before it and no point, inside the axes if it
    can be; from LEADER on, a line to its point."""
    from matplotlib.transforms import Bbox

    inside = ax.get_window_extent(renderer)
    pixels = ax.transData.transform(xy)
    # a marker's half-width in pixels (a star of s=110 is about 10 points across)
    half = 5.0 * ax.figure.dpi / 72  # type: ignore[union-attr]
    taken = [Bbox.from_extents(px - half, py - half, px + half, py + half) for px, py in pixels]
    offsets = [(r * math.cos(math.radians(a)), r * math.sin(math.radians(a)))
               for r in _RADII for a in _ANGLES]
    for k, (x, y) in enumerate(xy, 1):
        label = ax.annotate(str(k), (x, y), xytext=offsets[0], textcoords="offset points",
                            fontsize=8, ha="center", va="center")
        fits = []
        for off in offsets:
            label.xyann = off
            box = label.get_window_extent(renderer)
            if not any(box.overlaps(t) for t in taken):
                fits.append((off, box))
                if _within(box, inside):
                    fits = [(off, box)]
                    break
        off, box = fits[0] if fits else (offsets[-1], label.get_window_extent(renderer))
        label.remove()
        leader = math.hypot(*off) >= LEADER
        ax.annotate(str(k), (x, y), xytext=off, textcoords="offset points", fontsize=8,
                    ha="center", va="center",
                    arrowprops=dict(arrowstyle="-", lw=0.5, color="0.4", shrinkA=0,
                                    shrinkB=3) if leader else None)
        taken.append(box)


def _within(box: Any, outer: Any) -> bool:
    return bool(box.x0 >= outer.x0 and box.x1 <= outer.x1 and box.y0 >= outer.y0
                and box.y1 <= outer.y1)


def plot(report: Report, path: Path) -> None:
    """figure(report) as an image at ``path`` (its suffix gives the format: png, svg,
    pdf), the whole file or none (files.write_file)."""
    fig = figure(report)
    image = io.BytesIO()
    fig.savefig(image, format=path.suffix.lstrip(".").lower() or "png", dpi=fig.dpi)
    write_file(path, image.getvalue())


# -- the stiff catalogue --------------------------------------------------------------


def run_catalogue(ctx: moderngl.Context, cases: Sequence[Case],
                  targets: Sequence[tuple[str, str]] = TARGET_PRECISIONS,
                  progress: Callable[[str], None] | None = None) -> list[CaseResult]:
    """Each case on each target; a case is drawn from its own registry (catalogue())."""
    runner = Catalogue(ProbeCache(ctx))
    out = []
    for case in cases:
        if progress:
            progress(case.name)
        for target, prec in targets:
            out.append(runner.run(case, target, prec))
    return out


def stiff_table(results: Sequence[CaseResult],
                targets: Sequence[tuple[str, str]] = TARGET_PRECISIONS) -> str:
    """Cases down, target-precisions across: the worst err/tol over the case's models."""
    cols = [f"{t}{'' if p == 'highp' else '-m'}" for t, p in targets]
    by: dict[str, dict[tuple[str, str], CaseResult]] = {}
    for r in results:
        by.setdefault(r.case.name, {})[(r.target, r.precision)] = r
    name_w = max([len("case")] + [len(n) for n in by])
    col_w = max(9, *(len(c) for c in cols))
    out = ["  ".join(["case".ljust(name_w), *[c.rjust(col_w) for c in cols], "models"])]
    out.append("-" * len(out[0]))
    for name, per in by.items():
        cells = []
        for tp in targets:
            cell = per.get(tp)
            if cell is None:
                cells.append("-".rjust(col_w))
                continue
            worst = max(c.ratio for c in cell.by_material.values())
            bad = sum(c.nonfinite for c in cell.by_material.values())
            text = "NaN/Inf" if bad else f"{worst:.3f}"
            if not cell.ok:
                text += "!"
            cells.append(text.rjust(col_w))
        models = len(next(iter(per.values())).by_material)
        out.append("  ".join([name.ljust(name_w), *cells, str(models)]))
    out.append("")
    out.append("cells: worst |GPU - reference| / tolerance over every sample and model of the "
               "case (<= 1 passes; '!' marks a failure, NaN/Inf any non-finite output); "
               "-m: mediump.")
    return "\n".join(out)


def describe_cases(cases: Sequence[Case]) -> str:
    out = []
    for c in cases:
        out += [f"{c.name}", f"    inputs:    {c.inputs}", f"    limit:     {c.limit}",
                f"    tolerance: {c.tolerance}"]
    return "\n".join(out)


def stiff_json(results: Sequence[CaseResult]) -> list[dict[str, Any]]:
    out = []
    for r in results:
        out.append({"case": r.case.name, "inputs": r.case.inputs, "limit": r.case.limit,
                    "tolerance": r.case.tolerance, "target": r.target,
                    "precision": r.precision, "ok": r.ok, "limit_gap": r.limit_gap,
                    "models": {k: c.stats() for k, c in r.by_material.items()}})
    return out


def write_json(path: Path, payload: dict[str, Any]) -> None:
    def clean(x: Any) -> Any:
        if isinstance(x, float) and not math.isfinite(x):
            return str(x)
        if isinstance(x, dict):
            return {k: clean(v) for k, v in x.items()}
        if isinstance(x, list):
            return [clean(v) for v in x]
        return x

    write_file(path, json.dumps(clean(payload), indent=2) + "\n")
