"""Error against run time: the two G-buffers on every example scene and the showcase.

    python -m bench.deferred_accuracy [--size 120]

For each scene and G-buffer format: the largest error of the deferred image against
forward and against the float64 reference (interior pixels, MSAA off; against the
reference only where forward is within its own tolerance), the largest error over its
bound (shadergen/deferred/accuracy.py; <= 1 passes), and the frame time of forward and
deferred at 512x512 (medians of 5 frames, LP_NUM_THREADS=1).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def frame_time(ctx: Any, scene: Any, size: tuple[int, int], frames: int = 5) -> float:
    from shadergen.runtime.render import Offscreen

    target = Offscreen(ctx, size, samples=0)
    try:
        target.use()
        scene.draw(size[0] / size[1])
        ctx.finish()
        times = []
        for _ in range(frames):
            start = time.perf_counter()
            scene.draw(size[0] / size[1])
            ctx.finish()
            times.append(time.perf_counter() - start)
    finally:
        target.release()
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.deferred_accuracy", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--size", type=int, default=120, help="compared image width")
    args = p.parse_args(argv)
    os.environ.setdefault("LP_NUM_THREADS", "1")
    from shadergen import scene_file
    from shadergen.runtime import showcase
    from shadergen.runtime.assemble import build_scene
    from shadergen.runtime.context import create_headless
    from shadergen.runtime.deferred_check import compare

    ctx = create_headless()
    scenes = [("showcase", showcase.description())] + [
        (path.name, scene_file.load(path)) for path in sorted((ROOT / "examples").glob("*.toml"))]
    print("| scene | G-buffer | vs forward | vs reference | / bound | forward frame "
          "| deferred frame |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
    w = args.size
    for name, description in scenes:
        scene = build_scene(ctx, description)
        try:
            scene.pipeline = "forward"
            forward = frame_time(ctx, scene, (512, 512))
            for gbuffer in ("precise", "compact"):
                c = compare(scene, (w, w * 3 // 4) if name != "showcase" else (w, w * 5 // 4),
                            gbuffer)
                allowed = np.all(np.abs(c.forward - c.reference) <= c.forward_tolerance,
                                 axis=1)
                d_r = np.abs(c.deferred - c.reference)[allowed]
                worst = c.worst()
                scene.pipeline, scene.deferred.gbuffer = "deferred", gbuffer
                deferred = frame_time(ctx, scene, (512, 512))
                scene.pipeline = "forward"
                print(f"| {name} | {gbuffer} | {worst['against_forward']:.2g} | "
                      f"{float(d_r.max(initial=0.0)):.2g} | {worst['forward_ratio']:.2f} | "
                      f"{forward:.3f} | {deferred:.3f} |", flush=True)
        finally:
            scene.release()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
