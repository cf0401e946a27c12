"""``python -m bench.bisect``: which change costs scene 7's frame (Oren-Nayar alone under 4
directional lights, issue 22), measured interleaved in one process.

Each contender is the generated fragment shader of scene 7 with one change undone or
made, as text (a change this module no longer finds in the generated code is an error,
not a silent copy): the below-horizon view as a select, as it was written before, or no
below-horizon view at all (the image then differs at the silhouette); no output clamp;
the view struct computed once in main and passed to shade(), as a light loop does; and
the hand-written shader without its below-horizon view. Prints medians and quartiles of
the per-round ratios to the hand-written shader (bench.ab).
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence

SEEN = "    vec3 seen = safeNormalize(V - N * min(VoN, 0.0));\n"
SELECT = "    vec3 seen = VoN < 0.0 ? safeNormalize(V - N * VoN) : V;\n"
CLAMPED = "fragColor = vec4(min(color, MAX_VALUE), 1.0);"
SHADE = """vec3 shade(vec3 N, vec3 L, vec3 V)
{
    return uKd * orenNayar(N, L, orenNayarView(N, V, uOrenNayarSigma2));
}"""
HOISTED = """vec3 shade(vec3 N, vec3 L, vec3 V, OrenNayarView viewOrenNayar)
{
    return uKd * orenNayar(N, L, viewOrenNayar);
}"""
HAND_SEEN = ("    vec3 Vd = dotNV < 0.0 ? tangent * inversesqrt(max(dot(tangent, tangent), "
             "1.0e-12)) : V;\n")


def _edit(text: str, old: str, new: str) -> str:
    if old not in text:
        raise SystemExit(f"bench.bisect: the generated code no longer holds {old.strip()!r}")
    return text.replace(old, new)


def select(t: str) -> str:
    return _edit(t, SEEN, SELECT)


def no_view_below(t: str) -> str:
    return _edit(t, SEEN, "    vec3 seen = V;\n")


def no_clamp(t: str) -> str:
    return _edit(t, CLAMPED, "fragColor = vec4(color, 1.0);")


def hoisted(t: str) -> str:
    t = _edit(_edit(t, SHADE, HOISTED), "    vec3 V = -safeNormalize(vPosition);\n",
              "    vec3 V = -safeNormalize(vPosition);\n"
              "    OrenNayarView viewOrenNayar = orenNayarView(N, V, uOrenNayarSigma2);\n")
    return re.sub(r"shade\(N, (uDirectionalDirection\[\d\]), V\)",
                  r"shade(N, \1, V, viewOrenNayar)", t)


def contenders() -> list[tuple[str, str]]:
    import shadergen as sg

    from .scenes import SCENES

    scene = next(s for s in SCENES if s.number == 7)
    g = sg.compose(scene.material, scene.lights, target="glsl450").fragment
    hand = scene.handwritten()[1]
    return [
        ("below horizon as a select", select(g)),
        ("no below-horizon view", no_view_below(g)),
        ("no output clamp", no_clamp(g)),
        ("view hoisted out of shade()", hoisted(g)),
        ("select, view hoisted", hoisted(select(g))),
        ("no below-horizon view, no clamp", no_clamp(no_view_below(g))),
        ("hand-written, no below-horizon", _edit(hand, HAND_SEEN, "    vec3 Vd = V;\n")),
    ]


def main(argv: Sequence[str] | None = None) -> int:
    from .ab import arguments, measure, print_rows, setup

    p = argparse.ArgumentParser(prog="python -m bench.bisect",
                                description=__doc__.splitlines()[0])
    arguments(p)
    args = p.parse_args(argv)
    setup(args)
    rows = measure(7, contenders(), args.size, args.frames, args.warmup, args.compiles)
    print_rows(f"scene 7, {args.size}x{args.size}, {args.frames} rounds", rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
