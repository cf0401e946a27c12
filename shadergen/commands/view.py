"""``shadergen view``: a window over a scene file or the showcase, edited live."""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from ..errors import UserError, show_path
from ..files import write_all
from ..scene_file import SceneDescription
from ._common import (check_frames, check_output_file, check_samples, check_size,
                      light_form_of, whole_number)
from ._output import output_of
from .render import add_view_flags, check_view_args, load


def register(sub: argparse._SubParsersAction) -> None:
    from ..runtime.view import HELP

    p = sub.add_parser("view", help="open a window on a scene (or the showcase)",
                       description="Open a glfw window on SCENE (TOML) or the showcase. "
                       f"{HELP}. The title shows the frame time.")
    p.add_argument("scene", nargs="?", help="scene file (TOML); default: the showcase")
    add_view_flags(p)
    p.add_argument("--frames", type=whole_number, metavar="N",
                   help="quit after N frames (scripts and tests)")
    p.add_argument("--screenshot", metavar="PNG",
                   help="with --frames: write the last frame, read back from the window")
    p.set_defaults(run=run)


def _with_form(description: SceneDescription, args: argparse.Namespace) -> SceneDescription:
    """The scene with --light-form's form, where the flag is given (reloads keep it)."""
    return replace(description, light_form=light_form_of(args, description.light_form))


def run(args: argparse.Namespace) -> int:
    check_frames(args.frames)
    if args.screenshot and args.frames is None:
        raise UserError("--screenshot needs --frames N (the frame to write)")
    check_output_file(args.screenshot, "--screenshot", (".png",), "a PNG file")
    check_samples(args.samples)
    if args.size is not None:
        check_size(args.size)
    output_of(args)  # contradicting output flags before the scene is read
    description, default_size, _ = load(args.scene, args.gltf_brdf, args.gltf_ambient)
    light_form_of(args)  # the flag's form checked before any window opens
    description = _with_form(description, args)
    if not description.objects:
        raise UserError(f"{show_path(args.scene)}: no [[objects]]: nothing to view")
    size = check_view_args(args, default_size)

    from ..runtime.loading import check_scene_files
    from ..runtime.render import png_bytes
    from ..runtime.view import HELP, Viewer

    check_scene_files(description)
    loader = (lambda: _with_form(load(args.scene, args.gltf_brdf, args.gltf_ambient)[0],
                                 args)) if args.scene else None
    # the viewer switches pipelines live (a key): --gbuffer goes with either
    viewer = Viewer(description, size, args.samples, loader=loader,
                    pipeline=args.pipeline, gbuffer=args.gbuffer or "precise",
                    output=output_of(args, getattr(description, "output", None)))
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
