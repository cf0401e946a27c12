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
from typing import Any

import moderngl

from shadergen.files import write_file
from shadergen.registry import DEFAULT_REGISTRY, Registry

from . import samples
from .cases import Case
from .check import TARGET_PRECISIONS, CaseResult, Catalogue, compare, merge
from .probe import ProbeCache
from .timing import DEFAULT_FRAMES, DEFAULT_SIZE, frame_times
from .variants import Variant, model_error, variants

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


def plot(report: Report, path: Path) -> None:
    """Scatter of max relative error (log) against frame time, one point per variant
    and one panel per precision. The directional-light row is the Lambert row (the
    same program): it is left out."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(14, 6.5))
    models = sorted({r.model for r in report.rows})
    colours = {m: plt.get_cmap("tab10")(i % 10) for i, m in enumerate(models)}
    for ax, prec in zip(axes, ("highp", "mediump")):
        rows = [r for r in report.rows if r.precision == prec and not math.isnan(r.frame)
                and not (r.model == "light" and r.light == "directional")]
        rows.sort(key=lambda r: (r.max_rel, r.frame))
        for k, r in enumerate(rows):
            err = max(r.max_rel, 1e-9)
            ax.scatter(1e3 * r.frame, err, color=colours[r.model], s=110 if r.default else 35,
                       marker="*" if r.default else "o",
                       edgecolor="black" if r.default else "none", zorder=3)
            # neighbours in error alternate above and below their point
            ax.annotate(r.short, (1e3 * r.frame, err), fontsize=7.5,
                        xytext=(5, 3 if k % 2 else -9), textcoords="offset points")
        ax.set_yscale("log")
        ax.set_xlabel(f"median frame time at {report.size}x{report.size} (ms)")
        ax.set_ylabel("max relative error against the float64 reference")
        ax.set_title(f"{prec} ({'glsl330' if prec == 'highp' else 'es300'})")
        ax.grid(True, which="both", alpha=0.3)
        lo, hi = ax.get_xlim()
        ax.set_xlim(lo, hi + 0.25 * (hi - lo))  # room for the labels
    handles = [plt.Line2D([], [], color=colours[m], marker="o", linestyle="", label=m)
               for m in models]
    handles.append(plt.Line2D([], [], color="grey", marker="*", markeredgecolor="black",
                              linestyle="", markersize=11, label="default variant"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(f"shadergen accuracy: error against frame time, {report.renderer} "
                 f"({report.rows[0].samples if report.rows else 0} seeded samples per variant; "
                 "llvmpipe runs part of mediump in fp16)", fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=110)
    write_file(path, image.getvalue())
    plt.close(fig)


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
