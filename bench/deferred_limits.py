"""What a deferred frame spends its time on, measured stage by stage.

    python -m bench.deferred_limits                # 16x16 spheres, 1024x1024, N = 1 and 256
    python -m bench.deferred_limits --grid 4 --size 256 --counts 1,16

For each N and G-buffer format, the scene of bench/deferred.py drawn with glFinish
after each stage: the geometry pass (G-buffer writes, with the scene's overdraw),
the light passes, and the copy into the bound framebuffer; the light passes again
without blending (a wrong image, drawn only to time what blending costs); the
pixels the bounded lights' passes covered, in screens; and the G-buffer's bytes per
pixel. Medians of FRAMES frames; LP_NUM_THREADS=1.
"""

from __future__ import annotations

import argparse
import os
import statistics
from typing import Any

from .deferred import build


def stages(ctx: Any, scene: Any, size: tuple[int, int], frames: int, blend: bool
           ) -> dict[str, float]:
    from shadergen.runtime.render import Offscreen

    target = Offscreen(ctx, size, samples=0)
    renderer = scene.deferred
    renderer.profile, renderer.blend = True, blend
    laps: dict[str, list[float]] = {}
    try:
        target.use()
        scene.draw(size[0] / size[1])  # compiles
        for _ in range(frames):
            scene.draw(size[0] / size[1])
            for k, v in renderer.timings.items():
                laps.setdefault(k, []).append(v)
    finally:
        renderer.profile, renderer.blend = False, True
        target.release()
    return {k: statistics.median(v) for k, v in laps.items()}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.deferred_limits", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--counts", default="1,256")
    p.add_argument("--grid", type=int, default=16)
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--frames", type=int, default=3)
    args = p.parse_args(argv)
    os.environ.setdefault("LP_NUM_THREADS", "1")
    from shadergen.runtime.context import create_headless

    ctx = create_headless()
    size = (args.size, args.size)
    print(f"{args.grid}x{args.grid} spheres, {args.size}x{args.size}, llvmpipe "
          "LP_NUM_THREADS=1, seconds (medians)\n")
    print("| N | G-buffer | bytes/pixel | geometry pass | light passes | unblended | copy "
          "| light pixels (screens) |")
    print("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for count in (int(c) for c in args.counts.split(",")):
        for gbuffer in ("precise", "compact"):
            scene = build(ctx, args.grid, count, "deferred", gbuffer)
            try:
                blended = stages(ctx, scene, size, args.frames, True)
                plain = stages(ctx, scene, size, args.frames, False)
                layout = scene.deferred.programs.layout
                screens = scene.deferred.volume_pixels / (size[0] * size[1])
            finally:
                scene.release()
            print(f"| {count} | {gbuffer} | {layout.bytes_per_pixel} | "
                  f"{blended['geometry']:.3f} | {blended['lighting']:.3f} | "
                  f"{plain['lighting']:.3f} | {blended['copy']:.3f} | {screens:.1f} |",
                  flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
