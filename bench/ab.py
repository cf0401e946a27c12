"""``python -m bench.ab``: one scene's hand-written shader against its generated pair and
against fragment shaders given as files, interleaved in one process.

Each ``--fragment NAME=FILE`` is drawn with the generated pair's vertex shader, fed by
the same uniforms, in the same rounds as the others (:meth:`bench.draw.Bench.frame_times`).
Prints, per contender, the median frame time and the median and quartiles of its
per-round ratio to the hand-written shader. ``python -m bench.bisect`` builds its
contenders this way.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any


def measure(scene_number: int, fragments: Sequence[tuple[str, str]], size: int = 1024,
            frames: int = 61, warmup: int = 5, compiles: int = 3) -> list[dict[str, Any]]:
    """Rows (name, median_ms, ratio, q1, q3, first_draw_s) for the hand-written shader, the
    generated pair and each (name, fragment source): frame ratios per round to the
    hand-written one; first_draw_s the median of ``compiles`` first draws (program
    creation, link and one 8x8 draw with its finish: llvmpipe compiles at the first
    draw), taken in rounds across the contenders (the command lines turn Mesa's shader
    cache off, so that each one compiles)."""
    import statistics

    import shadergen as sg
    from shadergen.runtime.context import create_headless

    from .draw import Bench, Contender, scene_uniforms
    from .forms import first_draw
    from .scenes import SCENES

    scene = next(s for s in SCENES if s.number == scene_number)
    pair = sg.compose(scene.material, scene.lights, target="glsl450")
    cs = [Contender("hand-written", *scene.handwritten()),
          Contender("generated", pair.vertex, pair.fragment)]
    cs += [Contender(name, pair.vertex, source) for name, source in fragments]
    ctx = create_headless()
    bench = Bench(ctx, (size, size))
    values = scene_uniforms(scene, "fill")
    try:
        firsts: list[list[float]] = [[] for _ in cs]
        for _ in range(compiles):
            for i, c in enumerate(cs):
                firsts[i].append(first_draw(ctx, bench, c, values, 8))
        times = bench.frame_times(cs, values, frames, warmup)
    finally:
        bench.release()
    rows = []
    for c, t in zip(cs, times):
        ratios = [a / b for a, b in zip(t, times[0])]
        q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else [ratios[0]] * 3
        rows.append({"name": c.name, "median_ms": statistics.median(t) * 1e3,
                     "ratio": statistics.median(ratios), "q1": q[0], "q3": q[2],
                     "first_draw_s": statistics.median(firsts[len(rows)])})
    return rows


def print_rows(title: str, rows: list[dict[str, Any]]) -> None:
    print(f"{title}; load average {os.getloadavg()[0]:.2f}")
    for r in rows:
        print(f"{r['name']:>32}: {r['median_ms']:8.2f} ms  / hand-written {r['ratio']:.3f} "
              f"({r['q1']:.3f}-{r['q3']:.3f})  first draw {r['first_draw_s']:.3f} s")


def arguments(p: argparse.ArgumentParser, scene: int = 7) -> None:
    p.add_argument("--scene", type=int, default=scene, help="scene number (bench/scenes.py)")
    p.add_argument("--size", type=int, default=1024, help="frame width and height")
    p.add_argument("--frames", type=int, default=61, help="timed rounds")
    p.add_argument("--warmup", type=int, default=5, help="untimed rounds first")
    p.add_argument("--threads", default="1", help="llvmpipe threads (LP_NUM_THREADS)")
    p.add_argument("--compiles", type=int, default=3, help="first draws per contender")


def setup(args: argparse.Namespace) -> None:
    """Before the first GL context, which reads both: llvmpipe's threads, and no shader
    cache (each first draw compiles)."""
    os.environ.setdefault("LP_NUM_THREADS", args.threads)
    os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.ab", description=__doc__.splitlines()[0])
    arguments(p)
    p.add_argument("--fragment", action="append", default=[], metavar="NAME=FILE",
                   help="one more contender: a fragment shader file (repeatable)")
    args = p.parse_args(argv)
    setup(args)
    from .scenes import SCENES

    if args.scene not in {s.number for s in SCENES}:
        p.error(f"no scene {args.scene}")
    fragments = []
    for item in args.fragment:
        name, sep, file = item.partition("=")
        if not sep:
            p.error(f"--fragment takes NAME=FILE, not {item!r}")
        fragments.append((name, Path(file).read_text(encoding="utf-8")))
    rows = measure(args.scene, fragments, args.size, args.frames, args.warmup, args.compiles)
    print_rows(f"scene {args.scene}, {args.size}x{args.size}, {args.frames} rounds", rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
