"""``python -m bench.frames``: only the frame-time and SPIR-V tables of ``python -m bench``
(every scene, the same interleaved rounds), without the generation, validation and
animation measures: a few minutes where the whole run takes many on a loaded machine."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from dataclasses import replace


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.frames", description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=61, help="timed rounds per scene")
    p.add_argument("--size", type=int, default=1024, help="frame width and height")
    p.add_argument("--threads", default="1", help="llvmpipe threads (LP_NUM_THREADS)")
    args = p.parse_args(argv)
    os.environ.setdefault("LP_NUM_THREADS", args.threads)  # before the first GL context
    from shadergen.runtime.context import create_headless

    from . import report
    from .draw import Bench
    from .run import FULL, frame_rows

    settings = replace(FULL, frames=args.frames, size=args.size)
    bench = Bench(create_headless(), (settings.size, settings.size))
    load = os.getloadavg()[0]
    try:
        rows = frame_rows(bench, settings, lambda _: None)
    finally:
        bench.release()
    results = {"settings": {"size": settings.size, "frames": settings.frames}, "scenes": rows}
    print(f"load average {load:.2f} at the start, {os.getloadavg()[0]:.2f} at the end\n")
    print("\n".join(report.frame_table(results)), end="\n\n")
    print("\n".join(report.spirv_table(results)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
