"""``shadergen view``: a window over a scene file or the showcase, edited live."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import UserError
from ..files import write_all
from .render import add_view_flags, load


def register(sub: argparse._SubParsersAction) -> None:
    from ..runtime.view import HELP

    p = sub.add_parser("view", help="open a window on a scene (or the showcase)",
                       description="Open a glfw window on SCENE (TOML) or the showcase. "
                       f"{HELP}. The title shows the frame time.")
    p.add_argument("scene", nargs="?", help="scene file (TOML); default: the showcase")
    add_view_flags(p)
    p.add_argument("--frames", type=int, metavar="N",
                   help="quit after N frames (scripts and tests)")
    p.add_argument("--screenshot", metavar="PNG",
                   help="with --frames: write the last frame, read back from the window")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..runtime.render import png_bytes
    from ..runtime.view import HELP, Viewer

    if args.frames is not None and args.frames < 1:
        raise UserError(f"--frames {args.frames} must be at least 1")
    if args.screenshot and args.frames is None:
        raise UserError("--screenshot needs --frames N (the frame to write)")
    if args.samples < 0:
        raise UserError(f"--samples {args.samples} must be 0 or more")
    description, default_size, _ = load(args.scene)
    if not description.objects:
        raise UserError(f"{args.scene}: no [[objects]]: nothing to view")
    loader = (lambda: load(args.scene)[0]) if args.scene else None
    viewer = Viewer(description, args.size or default_size, args.samples, args.gamma, loader)
    try:
        if args.frames is None:
            print(HELP)
        last = viewer.run(args.frames)
    finally:
        viewer.close()
    if args.screenshot and last is not None:
        out = Path(args.screenshot)
        for path in write_all(out.parent, {out.name: png_bytes(last)}):
            print(path)
    return 0
