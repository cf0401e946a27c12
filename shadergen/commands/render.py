"""``shadergen render``: draw a scene file, or the built-in showcase, into a PNG."""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import scene_file
from ..errors import UserError
from ..files import write_all

DEFAULT_SCENE_SIZE = (800, 600)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("render", help="render a scene (or the built-in showcase) to a PNG",
                       description="Draw SCENE (TOML) offscreen with the composed shaders "
                       "(moderngl, headless EGL: Mesa llvmpipe needs no GPU or display) and "
                       "write a PNG. Without SCENE, the showcase: one row of spheres per "
                       "BRDF, a parameter sweep along each row.")
    p.add_argument("scene", nargs="?", help="scene file (TOML); default: the showcase")
    p.add_argument("-o", "--output", metavar="PNG",
                   help="output file (default: NAME.png, NAME from the scene)")
    add_view_flags(p)
    p.set_defaults(run=run)


def add_view_flags(p: argparse.ArgumentParser) -> None:
    """Flags ``render`` and ``view`` share."""
    p.add_argument("--size", metavar="WxH", type=parse_size,
                   help=f"image size in pixels (default {DEFAULT_SCENE_SIZE[0]}x"
                   f"{DEFAULT_SCENE_SIZE[1]}; the showcase 960x1200)")
    p.add_argument("--samples", type=int, default=4, metavar="N",
                   help="multisampling samples per pixel, 0 for none (default 4)")
    p.add_argument("--gamma", action="store_true",
                   help="sRGB-encode the linear output (gamma-correct); default: linear "
                   "values clamped to [0, 1], as the course's gl_FragColor")


def parse_size(text: str) -> tuple[int, int]:
    w, sep, h = text.lower().partition("x")
    try:
        size = (int(w), int(h)) if sep else None
    except ValueError:
        size = None
    if size is None or min(size) < 1:
        raise argparse.ArgumentTypeError(f"'{text}' is not WxH with two whole numbers >= 1 "
                                         "(e.g. 800x600)")
    return size


def load(scene: str | None) -> tuple[scene_file.SceneDescription, tuple[int, int], bool]:
    """The scene to draw, its default size, and whether it is the showcase."""
    if scene is None:
        from ..runtime import showcase

        return showcase.description(), showcase.DEFAULT_SIZE, True
    return scene_file.load(scene), DEFAULT_SCENE_SIZE, False


def run(args: argparse.Namespace) -> int:
    from ..runtime.assemble import build_scene
    from ..runtime.context import shared_headless
    from ..runtime.render import png_bytes, render_linear, to_8bit

    description, default_size, is_showcase = load(args.scene)
    if not description.objects:
        raise UserError(f"{args.scene}: no [[objects]]: nothing to render")
    size = args.size or default_size
    out = Path(args.output or f"{description.name}.png")
    if out.suffix.lower() != ".png":
        raise UserError(f"-o {args.output}: the output is a PNG file, name it *.png")
    scene = build_scene(shared_headless(), description)
    rgb8 = to_8bit(render_linear(scene, size, args.samples), gamma=args.gamma)
    if is_showcase:
        from ..runtime.showcase import annotate

        rgb8 = annotate(rgb8)
    for path in write_all(out.parent, {out.name: png_bytes(rgb8)}):
        print(path)
    return 0
