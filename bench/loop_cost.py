"""``python -m bench.loop_cost``: what a light loop costs per frame, and why.

N positional lights under Oren-Nayar + Cook-Torrance (bench/forms.py's scene), drawn
interleaved in one process: the ``unrolled``, ``loops`` and ``loops4`` pairs, and the
two loop pairs again with every uniform array read at a constant index instead of the
loop's counter (``uPositionalPosition[i + 1]`` -> ``[1]``). Those two draw a wrong image
(every pass reads the first lights); they exist only to time whether reading uniform
arrays at a computed index is what makes a loop slower than the unrolled code. Frame:
the median of FRAMES draws, and its ratio to the unrolled one; LP_NUM_THREADS=1.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
from collections.abc import Sequence

#: a uniform array read at the loop's counter: [i] or [i + k]
_COUNTER_INDEX = re.compile(r"\[i(?: \+ (\d+))?\]")


def constant_indices(fragment: str) -> str:
    """``fragment`` with each ``[i + k]`` read as ``[k]`` (``[i]`` as ``[0]``)."""
    changed = _COUNTER_INDEX.sub(lambda m: f"[{m.group(1) or 0}]", fragment)
    if changed == fragment:
        raise ValueError("no uniform array is read at the loop counter")
    return changed


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.loop_cost",
                                description=(__doc__ or "").splitlines()[0])
    p.add_argument("--n", default="8,32,64", help="light counts, comma-separated")
    p.add_argument("--size", type=int, default=128, help="frame side in pixels")
    p.add_argument("--frames", type=int, default=15)
    args = p.parse_args(argv)
    os.environ.setdefault("LP_NUM_THREADS", "1")

    import shadergen as sg
    from shadergen.runtime.context import shared_headless

    from .draw import Bench, Contender, scene_uniforms
    from .forms import lights
    from .scenes import Scene

    ctx = shared_headless()
    mat = sg.material("oren_nayar", "cook_torrance", kd=(0.6, 0.5, 0.4), ks=(0.5, 0.5, 0.5))
    print(f"Oren-Nayar + Cook-Torrance, {args.size}x{args.size}, llvmpipe LP_NUM_THREADS="
          f"{os.environ['LP_NUM_THREADS']}; frame ms (median of {args.frames}), / unrolled\n")
    print("| N | unrolled | loops | loops4 | loops, constant indices | loops4, constant indices |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: |")
    for n in (int(x) for x in args.n.split(",")):
        ls = lights(n)
        values = scene_uniforms(Scene(0, "loop cost", f"{n} lights", mat, ls))
        pairs = [sg.compose(mat, ls, "glsl330", light_form=form, allow_over_limits=True)
                 for form in ("unrolled", "loops", "loops4")]
        contenders = [Contender(f, q.vertex, q.fragment)
                      for f, q in zip(("unrolled", "loops", "loops4"), pairs)]
        contenders += [Contender(f"{c.name} constant", c.vertex, constant_indices(c.fragment))
                       for c in contenders[1:]]
        bench = Bench(ctx, (args.size, args.size))
        medians = [statistics.median(t) for t in
                   bench.frame_times(contenders, values, args.frames, 1)]
        bench.release()
        cells = [f"{m * 1e3:.2f} ({m / medians[0]:.2f})" for m in medians]
        print(f"| {n} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
