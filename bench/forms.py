"""``python -m bench.forms``: the light forms against N, measured.

N positional lights under Lambert + Blinn-Phong and Oren-Nayar + Cook-Torrance, each
N drawn in every form: ``unrolled`` (one block per light), ``loops`` (one ``for``
loop), ``loopsK`` (a loop whose body handles K lights, the remainder unrolled), and
``auto`` (the form shadergen.compose.forms picks, reported as the one it is). For
each: the first draw (program creation, link and the first draw with its finish: on
llvmpipe the driver's compile happens there) and the median steady frame, the forms
of one N drawn interleaved in one process. Each first draw is measured ``--repeats``
times, the forms interleaved (A B C, B C A, ...), and the median kept, where the
previous N predicts it under 5 s (once otherwise). An unrolled program whose compile
the previous N predicts past ``--cap`` seconds (compile time grows with N^2 at worst)
is not built: "> cap s, skipped". Mesa's shader cache is off, so every first draw
compiles.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

MATERIALS = {"lambert+blinn_phong": ("lambert", "blinn_phong"),
             "oren_nayar+cook_torrance": ("oren_nayar", "cook_torrance")}
NS = (1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024)


@dataclass
class Measure:
    material: str
    n: int
    form: str
    first_draw: float | None = None  # seconds; None: skipped
    frame: float | None = None  # median seconds
    frames: list[float] = field(default_factory=list)
    note: str = ""


def parse(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m bench.forms", description=__doc__.splitlines()[0])
    p.add_argument("--n", default=",".join(map(str, NS)), help="light counts, comma-separated")
    p.add_argument("--materials", default=",".join(MATERIALS), help="comma-separated")
    p.add_argument("--forms", default="unrolled,loops,loops4,loops8,auto",
                   help="comma-separated: unrolled, loops, loopsK, auto")
    p.add_argument("--size", type=int, default=256, help="frame side in pixels")
    p.add_argument("--frames", type=int, default=5, help="timed frames per form and N")
    p.add_argument("--repeats", type=int, default=3, help="first draws per form and N")
    p.add_argument("--first-size", type=int, default=8,
                   help="side of the first draw's viewport: small, so that the first draw "
                   "is the driver's compile, not the first frame's fragments")
    p.add_argument("--cap", type=float, default=60.0,
                   help="skip an unrolled compile predicted past this many seconds")
    p.add_argument("--target", default="glsl330")
    p.add_argument("--threads", default="1", help="LP_NUM_THREADS (default 1)")
    return p.parse_args(argv)


def lights(n: int):  # type: ignore[no-untyped-def]
    """n positional lights on a shell around the sphere, of equal total power."""
    import numpy as np

    import shadergen as sg

    rng = np.random.default_rng(n)
    out = []
    for _ in range(n):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        d[2] = abs(d[2])  # on the eye's side
        out.append(sg.light("positional", position=tuple(3.0 * d),
                            color=tuple([8.0 / n] * 3)))
    return sg.LightSet(tuple(out))


def run(args: argparse.Namespace) -> list[Measure]:
    os.environ.setdefault("LP_NUM_THREADS", args.threads)
    os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"  # every first draw compiles
    import moderngl

    import shadergen as sg
    from shadergen.compose import forms
    from shadergen.runtime.context import shared_headless

    from .draw import Bench, Contender
    from .scenes import Scene

    ctx = shared_headless()
    bench = Bench(ctx, (args.size, args.size))
    wanted = args.forms.split(",")
    out: list[Measure] = []
    for label in args.materials.split(","):
        diffuse, specular = MATERIALS[label]
        mat = sg.material(diffuse, specular, kd=(0.6, 0.5, 0.4), ks=(0.5, 0.5, 0.5))
        last_unrolled: tuple[int, float] | None = None
        for n in (int(x) for x in args.n.split(",")):
            ls = lights(n)
            scene = Scene(0, "forms", f"{label} x {n}", mat, ls)
            from .draw import scene_uniforms

            values = scene_uniforms(scene)
            picked = forms.choose(mat.structure, ls.counts, args.target)
            contenders, measures = [], []
            for form in wanted:
                name = forms.form_name(picked) if form == "auto" else form
                m = Measure(label, n, form)
                measures.append(m)
                if form == "auto":
                    m.note = f"= {name}"
                    continue
                if form == "unrolled" and last_unrolled is not None:
                    n0, t0 = last_unrolled
                    if t0 * (n / n0) ** 2 > args.cap:
                        m.note = f"> {args.cap:g} s, skipped"
                        continue
                pair = sg.compose(mat, ls, args.target, light_form=form, allow_over_limits=True)
                contenders.append((m, Contender(form, pair.vertex, pair.fragment)))
            drawn: dict[str, list[float]] = {m.form: [] for m, _ in contenders}
            for r in range(args.repeats):
                for k in range(len(contenders)):
                    m, c = contenders[(r + k) % len(contenders)]
                    if r and drawn[m.form][0] > 5.0:
                        continue  # a slow compile is measured once
                    drawn[m.form].append(first_draw(ctx, bench, c, values, args.first_size))
            for m, _ in contenders:
                m.first_draw = statistics.median(drawn[m.form])
                if m.form == "unrolled":
                    last_unrolled = (n, m.first_draw)
                print(f"{label} N={n} {m.form}: first draw {m.first_draw:.3f} s "
                      f"({', '.join(f'{t:.3f}' for t in drawn[m.form])})",
                      file=sys.stderr, flush=True)
            times = bench.frame_times([c for _, c in contenders], values, args.frames, 1) \
                if args.frames else [[] for _ in contenders]
            for (m, _), t in zip(contenders, times):
                m.frames = t
                m.frame = statistics.median(t) if t else None
            by_form = {m.form: m for m in measures}
            auto = by_form.get("auto")
            if auto is not None:
                same = by_form.get(forms.form_name(picked))
                if same is not None:
                    auto.first_draw, auto.frame = same.first_draw, same.frame
            out += measures
            bench.release()
            bench = Bench(ctx, (args.size, args.size))
    bench.release()
    return out


def first_draw(ctx, bench, contender, values, size: int) -> float:  # type: ignore[no-untyped-def]
    """Seconds from the program's creation to the end of its first draw."""
    import moderngl

    start = time.perf_counter()
    prog = bench.ctx.program(vertex_shader=contender.vertex, fragment_shader=contender.fragment)
    vao = bench.bind(prog, values, {})
    with ctx.scope(bench.fbo, enable_only=moderngl.CULL_FACE):
        ctx.viewport = (0, 0, size, size)
        vao.render(moderngl.TRIANGLES)
        ctx.finish()
    took = time.perf_counter() - start
    vao.release()
    prog.release()
    return took


def fit(measures: list[Measure], target: str) -> str:
    """Least squares, relative (each residual over its measure), of the unrolled first
    draws on FIXED + E (PER_LIGHT + PER_TOKEN s) + PER_PAIR E^2, E the light
    evaluations, s the code size (shadergen.compose.forms.code_size)."""
    import numpy as np

    import shadergen as sg
    from shadergen.compose import forms
    from shadergen.registry import DEFAULT_REGISTRY

    rows, times = [], []
    for m in measures:
        if m.form != "unrolled" or m.first_draw is None:
            continue
        diffuse, specular = MATERIALS[m.material]
        structure = sg.material(diffuse, specular).structure
        size = forms.code_size(structure, (("positional", m.n),), DEFAULT_REGISTRY)
        rows.append([1.0, m.n, m.n * size, m.n * m.n])
        times.append(m.first_draw)
    if len(rows) < 4:  # four coefficients
        return "too few unrolled first draws to fit"
    a, t = np.array(rows), np.array(times)
    coef, *_ = np.linalg.lstsq(a / t[:, None], np.ones_like(t), rcond=None)
    ratio = (a @ coef) / t
    return (f"fit: FIXED = {coef[0]:.3f} s, PER_LIGHT = {coef[1]:.4f} s, PER_TOKEN = "
            f"{coef[2]:.2e} s, PER_PAIR = {coef[3]:.2e} s (code sizes "
            f"{sorted({int(r[2] / r[1]) for r in rows})} tokens); predicted / measured "
            f"{ratio.min():.2f} to {ratio.max():.2f}; in use: FIXED = {forms.FIXED}, "
            f"PER_LIGHT = {forms.PER_LIGHT}, PER_TOKEN = {forms.PER_TOKEN}, PER_PAIR = "
            f"{forms.PER_PAIR}")


def table(measures: list[Measure]) -> str:
    """One Markdown table per material: first draw and frame per form, and the
    frame of each form over the better of unrolled and loops."""
    lines = []
    for label in dict.fromkeys(m.material for m in measures):
        rows = [m for m in measures if m.material == label]
        forms_ = list(dict.fromkeys(m.form for m in rows))
        ns = list(dict.fromkeys(m.n for m in rows))
        lines += [f"**{label}**", "",
                  "| N | " + " | ".join(f"first draw {f}" for f in forms_) + " | "
                  + " | ".join(f"frame {f}" for f in forms_) + " | auto / best |",
                  "| --- " * (2 * len(forms_) + 2) + "|"]
        for n in ns:
            at = {m.form: m for m in rows if m.n == n}
            first = [_s(at[f].first_draw, at[f].note) for f in forms_]
            frame = [_ms(at[f].frame, at[f].note) for f in forms_]
            base = [at[f].frame for f in ("unrolled", "loops") if f in at and at[f].frame]
            auto = at.get("auto")
            ratio = f"{auto.frame / min(base):.3f}" if auto and auto.frame and base else ""
            lines.append(f"| {n} | " + " | ".join(first) + " | " + " | ".join(frame)
                         + f" | {ratio} |")
        lines.append("")
    return "\n".join(lines)


def _s(v: float | None, note: str) -> str:
    if v is None:
        return note or "-"
    return f"{v:.3f} s" + (f" ({note})" if note else "")


def _ms(v: float | None, note: str) -> str:
    if v is None:
        return "-"
    return f"{1000 * v:.2f} ms" + (f" ({note})" if note else "")


def main(argv: Sequence[str] | None = None) -> int:
    args = parse(argv)
    measures = run(args)
    print(f"llvmpipe, LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS')}, "
          f"{args.size}x{args.size}, {args.frames} frames, target {args.target}")
    print(table(measures))
    print(fit(measures, args.target))
    return 0


if __name__ == "__main__":
    sys.exit(main())
