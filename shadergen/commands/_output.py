"""The output stage's flags, shared by render, view, generate and web (docs/output.md)."""

from __future__ import annotations

import argparse

from ..errors import UserError
from ..output import DITHERS, ENCODINGS, TONE_MAPS, Output, check_exposure


def _exposure(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    try:
        return check_exposure(value, "--exposure")
    except UserError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_output_flags(p: argparse.ArgumentParser, gamma: bool = True) -> None:
    """--exposure, --tone-map, --encoding (and --gamma, the older spelling of
    --encoding srgb). None given: the scene's [output], else no stage at all."""
    g = p.add_argument_group(
        "output stage", "exposure, tone mapping and encoding, in the fragment shader (the "
        "deferred copy in deferred frames). None of these flags: the scene file's [output], "
        "else linear unclamped radiance as before (docs/output.md)")
    g.add_argument("--exposure", type=_exposure, metavar="X",
                   help="linear scale on the radiance before tone mapping (default 1: as "
                   "shaded); a uniform, changing it compiles nothing")
    g.add_argument("--tone-map", choices=sorted(TONE_MAPS), metavar="NAME",
                   help="none (clamp to [0, 1], the default), "
                   + ", ".join(f"{n} ({TONE_MAPS[n].title})" for n in sorted(TONE_MAPS)
                               if n != "none"))
    g.add_argument("--encoding", choices=sorted(ENCODINGS), metavar="NAME",
                   help="linear (the default), srgb (exact, IEC 61966-2-1), gamma22 "
                   "(pow(x, 1/2.2)), srgb_sqrt (three sqrt, Taylor 2012)")
    g.add_argument("--dither", choices=sorted(DITHERS), metavar="NAME",
                   help="none (the default), bayer (ordered dithering, an 8 x 8 Bayer "
                   "matrix, before the 8-bit write: no bands in slow gradients)")
    if gamma:
        g.add_argument("--gamma", action="store_true",
                       help="the same as --encoding srgb (kept as its older spelling): "
                       "sRGB-encode the output in the shader")


def output_of(args: argparse.Namespace, scene_output: Output | None = None) -> Output | None:
    """The stage the flags ask for, over the scene's own; None: no flag and no [output]."""
    gamma = getattr(args, "gamma", False)
    encoding = args.encoding
    if gamma:
        if encoding not in (None, "srgb"):
            raise UserError(f"--gamma is --encoding srgb: it contradicts --encoding {encoding}")
        encoding = "srgb"
    dither = getattr(args, "dither", None)
    if args.exposure is None and args.tone_map is None and encoding is None and dither is None:
        return scene_output
    base = scene_output or Output()
    return Output(args.tone_map or base.tone_map, encoding or base.encoding,
                  args.exposure if args.exposure is not None else base.exposure,
                  dither or base.dither)
