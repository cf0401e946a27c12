"""``shadergen accuracy``: error against float64 and frame time of every variant,
and the stiff-case catalogue."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import UserError, show_path
from ..registry import DEFAULT_REGISTRY
from ._common import (MAX_ACCURACY_SAMPLES, check_count, check_frames, check_framebuffer,
                      check_output_file, check_size, load_scene, whole_number)
from ._progress import Steps, wanted

CASE_SETS = ("random", "stiff", "all", "area", "deferred")
#: the flags each --cases set reads, besides --json and --no-progress: another one given
#: is refused before the work, not ignored after minutes of it (``--cases area --case
#: nope`` ran the whole area measurement)
READS = {
    "random": ("csv", "plot", "size", "frames", "samples", "seed"),
    "stiff": ("case", "describe"),
    "all": ("csv", "plot", "size", "frames", "samples", "seed", "case", "describe"),
    "area": ("light", "csv", "plot", "size", "frames", "samples", "seed"),
    "deferred": ("scene", "size", "frames"),
}
#: the targets and precisions of --cases area's rows
AREA_PRECISIONS = (("glsl330", "highp"), ("es300", "mediump"))


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "accuracy", help="error against float64 and frame time of every variant",
        description="Evaluate every BRDF, formula variant, light kind and precision on the "
        "GPU at seeded samples, read the float32 results back and compare them with the "
        "modules' float64 references; time each variant on a full-frame render. "
        "Then the output stage: each tone map and encoding against its float64 reference "
        "and the exact sRGB curve, in 8-bit levels, with its cost per frame. "
        "--cases stiff runs the stiff-case catalogue on every target and precision "
        "instead. Exit status 1 if any sample is NaN/Inf or outside its tolerance.")
    p.add_argument("--cases", default="random", metavar="SET",
                   help="random (the variant table and the output stage's, default), stiff "
                   "(the catalogue), all, or area (every extended light kind x BRDF against "
                   "the float64 integral over the emitter, with frame times; --plot FILE.svg: "
                   "error against time), "
                   "or deferred (each G-buffer's error against forward and the float64 "
                   "reference, with both pipelines' frame times, on the showcase and the "
                   "--scene files)")
    p.add_argument("--scene", action="extend", nargs="+", default=[], metavar="FILE",
                   help="with --cases deferred: scene files (TOML or glTF) measured after the "
                   "showcase")
    p.add_argument("--light", action="append", default=[], metavar="KIND",
                   help="with --cases area: only this area light kind, or every kind of "
                   "this shape (sphere, rect, tube); repeatable")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--csv", metavar="FILE", help="write the variant table as CSV")
    p.add_argument("--plot", metavar="FILE",
                   help="plot of error against frame time: an image (.png, .svg or .pdf) "
                   "for the variant table, an SVG for --cases area")
    p.add_argument("--size", type=whole_number, default=None, metavar="N",
                   help="frame size for timing, N x N pixels (default 1024)")
    p.add_argument("--frames", type=whole_number, default=None, metavar="N",
                   help="timed frames per variant after warm-up, median reported "
                   "(default 25; 0: no timing)")
    p.add_argument("--samples", type=whole_number, default=None, metavar="N",
                   help="random samples per variant (default 4096; --cases area: 512)")
    p.add_argument("--seed", type=int, default=None, metavar="N", help="sample seed")
    p.add_argument("--case", action="append", metavar="NAME",
                   help="with --cases stiff or all: only this stiff case; repeatable")
    p.add_argument("--describe", action="store_true",
                   help="with --cases stiff or all: print each case's inputs, limit and "
                   "tolerance")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar (it shows only when stderr is a terminal and the "
                   "CI variable is not set)")
    p.set_defaults(run=run)


def _positive(name: str, value: int | None, default: int, low: int) -> int:
    if value is None:
        return default
    if value < low:
        raise UserError(f"--{name} {value} must be at least {low}")
    return value


def _need_matplotlib() -> None:
    """--plot draws with matplotlib, the ``plot`` extra: one line if it is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:
        missing = exc.name or "matplotlib"
        what = ("matplotlib is not installed" if missing == "matplotlib"
                else f"matplotlib cannot be imported (no module named {missing!r})")
        raise UserError(f"--plot needs matplotlib (the plot extra): {what}; "
                        "pip install 'shadergen[plot]'") from None


def area_kinds(chosen: list[str]) -> list[str]:
    """The area kinds ``--light`` names, each a kind or a shape (all its kinds), in the
    registry's order; one line naming what the user wrote if it is neither."""
    from ..accuracy.area import area_kinds as every

    known = every(DEFAULT_REGISTRY)
    shapes = {DEFAULT_REGISTRY.light(k).area_shape for k in known}  # type: ignore[attr-defined]
    for name in chosen:
        if name not in known and name not in shapes:
            raise UserError(f"--light {name!r}: not an area light kind or shape; choose from "
                            f"{', '.join(sorted(shapes))} or {', '.join(known)}")
    return [k for k in known
            if k in chosen or DEFAULT_REGISTRY.light(k).area_shape in chosen]  # type: ignore[attr-defined]


def _area(args: argparse.Namespace) -> int:
    """--cases area: the extended lights' error against run time (shadergen/accuracy/area.py)."""
    import dataclasses

    from ..accuracy import area, area_plot
    from ..accuracy import report as rep

    check_size(args.size)
    check_frames(args.frames, low=0)
    check_count(args.samples, "--samples", 1, MAX_ACCURACY_SAMPLES)
    size = _positive("size", args.size, 256, 1)
    check_framebuffer(size)
    frames = _positive("frames", args.frames, 15, 0)
    n = _positive("samples", args.samples, 512, 1)
    for flag, suffixes in (("json", ()), ("csv", ()), ("plot", (".svg",))):
        check_output_file(getattr(args, flag), f"--{flag}", suffixes, "an SVG image")
    if args.plot and frames == 0:
        raise UserError("--plot needs frame times: --frames must be at least 1")
    kinds = area_kinds(args.light) if args.light else None
    from ..runtime.context import check_gl_limits, shared_headless

    ctx = shared_headless()
    check_gl_limits(ctx, (size, size))

    steps = (len(kinds or area.area_kinds(DEFAULT_REGISTRY))
             * len(area.brdf_materials(DEFAULT_REGISTRY)) + (frames > 0)) * len(AREA_PRECISIONS)
    with Steps(steps, "accuracy area", wanted(args.no_progress)) as progress:
        rows = area.measure(ctx, n=n, size=size, frames=frames, progress=progress, kinds=kinds,
                            precisions=AREA_PRECISIONS, registry=DEFAULT_REGISTRY,
                            seed=area.SEED if args.seed is None else args.seed)
    print(area.table(rows, lambda kind: DEFAULT_REGISTRY.light(kind).area_shape))  # type: ignore[attr-defined]
    renderer = str(ctx.info.get("GL_RENDERER", ""))
    if args.json:
        rep.write_json(Path(args.json), {"renderer": renderer, "size": size, "frames": frames,
                                         "rows": [dataclasses.asdict(r) for r in rows]})
    if args.csv and rows:
        rep.write_rows_csv([dataclasses.asdict(r) for r in rows], Path(args.csv))
    if args.plot:
        area_plot.write_svg(rows, Path(args.plot), renderer)
    bad = sum(r.nonfinite for r in rows)
    if bad:
        print(f"shadergen accuracy: {bad} samples NaN/Inf", file=sys.stderr)
        return 1
    return 0


def _deferred(args: argparse.Namespace) -> int:
    """--cases deferred: each G-buffer's error against forward and the reference, with
    frame times (shadergen/runtime/deferred_rows.py)."""
    import dataclasses

    from .. import scene_file
    from ..accuracy import report as rep

    check_size(args.size)
    check_frames(args.frames, low=0)
    size = _positive("size", args.size, 512, 1)
    check_framebuffer(size)
    frames = _positive("frames", args.frames, 5, 0)
    check_output_file(args.json, "--json", (), "")
    # every scene file is read before anything is drawn: a bad one costs no GL time
    scenes = [(Path(f).name, load_scene(f)) for f in args.scene]
    for f, (_, description) in zip(args.scene, scenes):
        if not description.objects:  # 0 pixels compared: a row that passed vacuously
            raise UserError(f"--scene {show_path(f)}: no [[objects]]: nothing to compare")
    from ..runtime import deferred_rows, showcase
    from ..runtime.context import check_gl_limits, shared_headless

    ctx = shared_headless()
    check_gl_limits(ctx, (size, size))

    measured = [("showcase", showcase.description()), *scenes]
    with Steps(len(measured) * len(deferred_rows.GBUFFERS), "accuracy deferred",
               wanted(args.no_progress)) as progress:
        rows = deferred_rows.measure(ctx, measured, size=size, frames=frames,
                                     progress=progress)
    print(deferred_rows.table(rows))
    if args.json:
        rep.write_json(Path(args.json), {"renderer": str(ctx.info.get("GL_RENDERER", "")),
                                         "size": size, "frames": frames,
                                         "rows": [dataclasses.asdict(r) for r in rows]})
    bad = [r for r in rows if not r.ok]
    if bad:
        print(f"shadergen accuracy: {len(bad)} scene x G-buffer rows outside their bound "
              "or NaN/Inf", file=sys.stderr)
        return 1
    return 0


def given(args: argparse.Namespace, flag: str) -> bool:
    """Whether ``--flag`` is on the command line (``--seed 0`` and ``--frames 0`` too)."""
    value = getattr(args, flag)
    return value is not None and value is not False and value != []  # 0 == False


def check_flags(args: argparse.Namespace) -> None:
    """Refuse, before any work, a flag that the chosen --cases set would not read."""
    if args.scene and args.cases != "deferred":
        raise UserError("--scene goes with --cases deferred")
    if args.light and args.cases != "area":
        raise UserError("--light goes with --cases area")
    for flag in ("case", "describe"):
        if given(args, flag) and args.cases not in ("stiff", "all"):
            raise UserError(f"--{flag} goes with --cases stiff or all (the stiff catalogue), "
                            f"not --cases {args.cases}")
    if args.cases == "stiff":
        for flag, says in (("plot", "needs"), ("csv", "writes")):
            if given(args, flag):
                raise UserError(f"--{flag} {says} the variant table: leave out --cases stiff")
    for flag in ("csv", "plot", "size", "frames", "samples", "seed"):
        if given(args, flag) and flag not in READS[args.cases]:
            sets = " or ".join(c for c in CASE_SETS if flag in READS[c] and c != "all")
            raise UserError(f"--{flag} does not go with --cases {args.cases} (it goes with "
                            f"--cases {sets})")


def run(args: argparse.Namespace) -> int:
    from ..accuracy import cases as catalogue
    from ..accuracy import report, samples, timing
    from ..accuracy.variants import variants

    if args.cases not in CASE_SETS:
        raise UserError(f"--cases {args.cases!r}: choose random, stiff, all, area or deferred")
    # numpy's generators take a seed in [0, 2^128): -1 was a traceback
    check_count(args.seed, "--seed", 0, 2 ** 128 - 1)
    check_flags(args)
    if args.cases == "deferred":
        return _deferred(args)
    if args.cases == "area":
        return _area(args)
    check_size(args.size)  # the validators render, view and bench use too
    check_frames(args.frames, low=0)
    check_count(args.samples, "--samples", 1, MAX_ACCURACY_SAMPLES)
    size = _positive("size", args.size, timing.DEFAULT_SIZE, 1)
    check_framebuffer(size)
    frames = _positive("frames", args.frames, timing.DEFAULT_FRAMES, 0)
    n = _positive("samples", args.samples, report.DEFAULT_SAMPLES, 1)
    seed = args.seed if args.seed is not None else samples.SEED
    tables = args.cases in ("random", "all")
    stiff = args.cases in ("stiff", "all")
    if args.plot and frames == 0:
        raise UserError("--plot needs frame times: --frames must be at least 1")
    registry = DEFAULT_REGISTRY  # with the modules --module loaded into it
    known = [c.name for c in catalogue.catalogue(registry)]
    for name in args.case or []:
        if name not in known:
            from ..errors import unknown_name
            raise unknown_name("stiff case", name, known)
    for flag, suffixes in (("json", ()), ("csv", ()), ("plot", (".png", ".svg", ".pdf"))):
        check_output_file(getattr(args, flag), f"--{flag}", suffixes, "an image")
    if args.plot:
        _need_matplotlib()  # before minutes of measuring, not after

    import dataclasses

    from ..runtime import output_rows
    from ..runtime.context import check_gl_limits, shared_headless

    ctx = shared_headless()
    check_gl_limits(ctx, (size, size))

    chosen = variants(registry) if tables else []
    cases = catalogue.by_name(args.case, registry) if stiff else []
    timed = len({v.precision for v in chosen}) if frames > 0 else 0
    # the bar ends before the tables are printed: the two would share a terminal
    with Steps(len(chosen) + timed + len(cases) + tables, f"accuracy {args.cases}",
               wanted(args.no_progress)) as progress:
        rep = report.measure(ctx, size=size, frames=frames, n=n, seed=seed, chosen=chosen,
                             progress=progress, registry=registry) if tables else None
        if tables:
            progress("the output stage")
        outputs = output_rows.measure_rows(ctx, size, frames) if tables else []
        results = report.run_catalogue(ctx, cases, progress=progress) if stiff else []
    payload: dict[str, object] = {}
    failed = 0
    if rep is not None:
        print(report.table(rep))
        from ..accuracy.variants import no_reference, no_reference_lines
        for line in no_reference_lines(registry):  # a module with nothing to compare with
            print(line)
        payload["variants"] = rep.as_json()
        payload["no_reference"] = [name for _, name in no_reference(registry)]
        failed += sum(not r.ok for r in rep.rows)
        if args.csv:
            report.write_csv(rep, Path(args.csv))
        if args.plot:
            report.plot(rep, Path(args.plot))
        print()
        print(output_rows.table(outputs, size, frames, str(ctx.info.get("GL_RENDERER", ""))))
        payload["output"] = [dataclasses.asdict(r) for r in outputs]
        failed += sum(not r.ok for r in outputs)
    if stiff:
        if tables:
            print()
        print(report.stiff_table(results))
        if args.describe:
            print()
            print(report.describe_cases(cases))
        payload["stiff"] = report.stiff_json(results)
        failed += sum(not r.ok for r in results)
    if args.json:
        report.write_json(Path(args.json), payload)
    if failed:
        print(f"shadergen accuracy: {failed} variants or cases outside their tolerance or "
              "not finite", file=sys.stderr)
        return 1
    return 0
