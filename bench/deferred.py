"""Forward against deferred shading under many bounded lights.

    python -m bench.deferred                      # 16x16 spheres, 1024x1024, N = 1 ... 1024
    python -m bench.deferred --grid 4 --size 256 --counts 1,16,64 --frames 3   # quick

A GRID x GRID grid of unit spheres on a floor (they overlap in depth from the
camera's view), lit by N positional lights with a range and no other light,
scattered through the grid at a fixed seed. Lambert + Blinn-Phong on every object
(one material structure). For each N, interleaved in one process: forward in the
loops form (the unrolled form's compile time explodes past 64 lights), and deferred
with the precise and the compact G-buffer, each with its bounded lights drawn over
a scissor rectangle or a proxy sphere. First draw is the first frame with its
program compilations; frame time the median of FRAMES frames after it (glFinish
after each). llvmpipe is run with one rasteriser thread (LP_NUM_THREADS=1, set here
before the context exists) so that times do not depend on the machine's load.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

DEFAULT_COUNTS = (1, 4, 16, 64, 256, 1024)


def build(ctx: Any, grid: int, count: int, pipeline: str, gbuffer: str = "precise") -> Any:
    import shadergen as s
    from shadergen.compose import compose
    from shadergen.runtime.primitives import plane, uv_sphere
    from shadergen.runtime.scene import Scene
    from shadergen.runtime.transforms import model_matrix
    from shadergen.scene_file import Camera

    spacing = 2.5
    extent = spacing * grid / 2
    rng = np.random.default_rng(13)
    lights = []  # N bounded lights and nothing else (a light set holds at most 1,024)
    # each light reaches about one and a half spacings; brighter when there are fewer
    reach = 1.5 * spacing
    for _ in range(count):
        x, z = rng.uniform(-extent, extent, 2)
        colour = tuple(float(c) for c in rng.uniform(0.5, 1.5, 3) * 4.0)
        lights.append(s.light("positional", position=(float(x), float(rng.uniform(0.3, 2.5)),
                                                      float(z)), color=colour, range=reach))
    light_set = s.LightSet(tuple(lights))
    camera = Camera(position=(0.0, extent * 0.9, extent * 1.6), look_at=(0.0, 0.0, 0.0),
                    fov=45.0, near=0.1, far=10.0 * extent)
    scene = Scene(ctx, light_set, camera, light_loops=True, pipeline=pipeline,
                  gbuffer=gbuffer)
    sphere = uv_sphere(segments=32, rings=16)
    floor = plane()
    material = s.material("lambert", "blinn_phong", specular_params={"ns": 32})
    for i in range(grid):
        for j in range(grid):
            centre = ((i - (grid - 1) / 2) * spacing, 1.0, (j - (grid - 1) / 2) * spacing)
            kd = tuple(float(c) for c in rng.uniform(0.2, 0.9, 3))
            scene.add(sphere, material.with_params(kd=kd), model_matrix(centre, (0, 0, 0), (1.0, 1.0, 1.0)))
    scene.add(floor, material.with_params(kd=(0.5, 0.5, 0.5)),
              model_matrix((0, 0, 0), (0, 0, 0), (extent + spacing, 1.0, extent + spacing)))
    if pipeline == "forward":
        # one pair for every object; over the uniform budget past ~126 lights, which
        # llvmpipe links anyway (up to 2,729 positional lights)
        pair = compose(material, light_set, scene.target, light_loops=True,
                       allow_over_limits=True)
        for obj in scene.objects:
            obj.binding._pair = pair
    return scene


def measure(ctx: Any, scene: Any, size: tuple[int, int], frames: int) -> dict[str, float]:
    from shadergen.runtime.render import Offscreen

    target = Offscreen(ctx, size, samples=0)
    try:
        target.use()
        aspect = size[0] / size[1]
        start = time.perf_counter()
        scene.draw(aspect)
        ctx.finish()
        first = time.perf_counter() - start
        times = []
        for _ in range(frames):
            start = time.perf_counter()
            scene.draw(aspect)
            ctx.finish()
            times.append(time.perf_counter() - start)
        image = target.read()
    finally:
        target.release()
    out = {"first_draw_s": first, "frame_s": statistics.median(times),
           "finite": bool(np.isfinite(image).all())}
    if scene.pipeline == "deferred":
        out["volume_pixels"] = scene.deferred.volume_pixels
    return out


#: (name, pipeline, G-buffer, light volumes)
CONTENDERS = (("forward", "forward", "precise", "scissor"),
              ("deferred", "deferred", "precise", "scissor"),
              ("deferred_compact", "deferred", "compact", "scissor"),
              ("deferred_sphere", "deferred", "precise", "sphere"),
              ("compact_sphere", "deferred", "compact", "sphere"))


def run(counts: tuple[int, ...], grid: int, size: tuple[int, int], frames: int,
        log: Callable[[str], None], only: tuple[str, ...] = (),
        forward_max: int = 1024, rounds: int = 1) -> list[dict[str, Any]]:
    """Per N, ``rounds`` rounds of every contender in turn; each figure is the median
    over the rounds (a shared machine's load drifts between contenders)."""
    from shadergen.runtime.context import create_headless

    ctx = create_headless()
    rows = []
    for count in counts:
        runs: dict[str, list[dict[str, Any]]] = {}
        for _ in range(rounds):
            for name, pipeline, gbuffer, volumes in CONTENDERS:
                if only and name not in only or name == "forward" and count > forward_max:
                    continue
                scene = build(ctx, grid, count, pipeline, gbuffer)
                scene.deferred.volumes = volumes
                # forward takes seconds a frame past 16 lights: one timed frame after
                # the first
                n = frames if count <= 16 or pipeline == "deferred" else 1
                try:
                    m = measure(ctx, scene, size, n)
                finally:
                    scene.release()
                runs.setdefault(name, []).append(m)
                log(f"N={count:5d} {name:17s} first {m['first_draw_s']:8.3f} s  "
                    f"frame {m['frame_s']:8.3f} s")
        row: dict[str, Any] = {"lights": count}
        for name, ms in runs.items():
            row[name] = {**ms[-1], **{k: statistics.median(m[k] for m in ms)
                                      for k in ("first_draw_s", "frame_s")}}
        rows.append(row)
    return rows


def table(rows: list[dict[str, Any]], grid: int, size: tuple[int, int]) -> str:
    names = [c[0] for c in CONTENDERS if any(c[0] in r for r in rows)]
    lines = [f"{grid}x{grid} spheres on a floor, {size[0]}x{size[1]}, llvmpipe "
             "LP_NUM_THREADS=1; seconds (medians); first draw / frame",
             "",
             "| N | " + " | ".join(names) + " | forward / best deferred |",
             "| ---: | " + " | ".join("---:" for _ in names) + " | ---: |"]
    for r in rows:
        cells = [f"{r[n]['first_draw_s']:.2f} / {r[n]['frame_s']:.3f}" if n in r else "-"
                 for n in names]
        deferred = [r[n]["frame_s"] for n in names if n != "forward" and n in r]
        ratio = f"{r['forward']['frame_s'] / min(deferred):.2f}" if "forward" in r and \
            deferred else "-"
        lines.append(f"| {r['lights']} | " + " | ".join(cells) + f" | {ratio} |")
    crossing = next((r["lights"] for r in rows if "forward" in r and "deferred" in r
                     and r["deferred"]["frame_s"] < r["forward"]["frame_s"]), None)
    lines += ["", f"Crossover: deferred (precise) is faster from N = {crossing} on"
              if crossing is not None else "Crossover: none in this range"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.deferred", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--counts", default=",".join(map(str, DEFAULT_COUNTS)),
                   help="light counts, comma-separated (default %(default)s)")
    p.add_argument("--grid", type=int, default=16, help="spheres per side (default 16)")
    p.add_argument("--size", type=int, default=1024, help="square frame side (default 1024)")
    p.add_argument("--frames", type=int, default=5, help="timed frames per case (default 5)")
    p.add_argument("--only", default="", help="contenders to run, comma-separated "
                   "(forward, deferred, deferred_compact, deferred_sphere, "
                   "compact_sphere; default: all)")
    p.add_argument("--forward-max", type=int, default=256,
                   help="largest N forward is drawn at (default 256: at 1,024 lights a "
                   "forward frame takes minutes on llvmpipe)")
    p.add_argument("--rounds", type=int, default=1,
                   help="rounds of every contender per N; figures are medians over them")
    p.add_argument("--json", help="write the rows to this file")
    args = p.parse_args(argv)
    try:
        counts = tuple(int(c) for c in args.counts.split(","))
    except ValueError:
        p.error(f"--counts {args.counts!r}: give whole numbers separated by commas")
    if not all(1 <= c <= 1024 for c in counts) or not 1 <= args.grid <= 64 \
            or not 16 <= args.size <= 4096 or not 1 <= args.frames <= 1000:
        p.error("--counts 1 to 1024 each, --grid 1 to 64, --size 16 to 4096, --frames 1 to 1000")
    os.environ.setdefault("LP_NUM_THREADS", "1")
    size = (args.size, args.size)
    only = tuple(n for n in args.only.split(",") if n)
    unknown = [n for n in only if n not in {c[0] for c in CONTENDERS}]
    if unknown:
        p.error(f"--only {args.only!r}: unknown contender {unknown[0]!r}")
    rows = run(counts, args.grid, size, args.frames,
               lambda line: print(line, file=sys.stderr, flush=True), only, args.forward_max,
               max(1, args.rounds))
    print(table(rows, args.grid, size))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump({"grid": args.grid, "size": size, "rows": rows}, fh, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
