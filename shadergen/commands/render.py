"""``shadergen render``: draw a scene file, or the built-in showcase, into a PNG."""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import scene_file
from ..errors import UserError, show, show_path
from ..files import write_all
from ._output import add_output_flags, output_of
from ._common import (add_gltf_flags, load_scene, print_path, add_light_form_flags, check_framebuffer, check_output_file, gbuffer_of,
                      check_samples, check_size, light_form_of, whole_number, wxh)

DEFAULT_SCENE_SIZE = (800, 600)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("render", help="render a scene (or the built-in showcase) to a PNG",
                       description="Draw SCENE (TOML) offscreen with the composed shaders "
                       "(moderngl, headless EGL: Mesa llvmpipe needs no GPU or display) and "
                       "write a PNG. Without SCENE, the showcase: one row of spheres per "
                       "BRDF, a parameter sweep along each row.")
    p.add_argument("scene", nargs="?", help="scene file (TOML) or glTF 2.0 file (.gltf, "
                   ".glb); default: the showcase")
    p.add_argument("-o", "--output", metavar="PNG",
                   help="output file (default: NAME.png, NAME from the scene)")
    add_view_flags(p)
    p.set_defaults(run=run)


def add_view_flags(p: argparse.ArgumentParser) -> None:
    """Flags ``render`` and ``view`` share."""
    p.add_argument("--size", metavar="WxH", type=parse_size,
                   help=f"image size in pixels (default {DEFAULT_SCENE_SIZE[0]}x"
                   f"{DEFAULT_SCENE_SIZE[1]}; the showcase 960x1200)")
    p.add_argument("--samples", type=whole_number, default=4, metavar="N",
                   help="multisampling samples per pixel, 0 for none (default 4)")
    p.add_argument("--pipeline", choices=("forward", "deferred"), default="forward",
                   help="forward: one program per material draws each object lit; "
                   "deferred: a G-buffer, then the lights added from it (one sample per "
                   "pixel: --samples does not smooth its edges). Default: forward")
    p.add_argument("--gbuffer", choices=("precise", "compact"), default=None,
                   help="the deferred G-buffer: precise (32-bit float channels) or compact "
                   "(16-bit channels, the position rebuilt from depth). Default: precise")
    add_light_form_flags(p, scene_default=True)
    add_gltf_flags(p)
    add_output_flags(p)  # --exposure, --tone-map, --encoding, --gamma (docs/output.md)


def check_deferred_frame(description: scene_file.SceneDescription, size: tuple[int, int],
                         gbuffer: str) -> None:
    """The G-buffer this scene's materials need and the float light target within the
    frame memory allowed, before anything is allocated."""
    from ..deferred import compose_deferred
    from ..runtime.assemble import runtime_target
    from ._common import MAX_FRAMEBUFFER_BYTES

    structures = [obj.material.structure for obj in description.objects]
    layout = compose_deferred(structures, description.lights,
                              runtime_target(description.target), gbuffer).layout
    per_pixel = layout.bytes_per_pixel + (16 if gbuffer == "precise" else 8)
    need = size[0] * size[1] * per_pixel
    if need > MAX_FRAMEBUFFER_BYTES:
        raise UserError(f"--size {size[0]}x{size[1]} --pipeline deferred: the G-buffer and "
                        f"light target would take {need / 2**30:.1f} GiB of memory, more "
                        f"than the {MAX_FRAMEBUFFER_BYTES >> 30} GiB allowed; lower --size")


def driver_error(exc: Exception, size: tuple[int, int], samples: int) -> UserError:
    """The driver's refusal as one line that blames what it was: a program it did not
    compile or link (a module's GLSL: --size had nothing to do with it), else the
    frame's memory."""
    text = " ".join(str(exc).split())
    if any(word in text.lower() for word in ("compil", "link", "shader")):
        return UserError(f"the GL driver did not compile a program of this scene (a "
                         f"module's GLSL): {text}")
    return UserError(f"--size {size[0]}x{size[1]} --samples {samples}: the GL driver could "
                     f"not draw the frame: {text}")


#: ``WxH`` (the shared validator of commands/_common.py)
parse_size = wxh


def check_view_args(args: argparse.Namespace, default_size: tuple[int, int]
                    ) -> tuple[int, int]:
    """The bounds ``render`` and ``view`` share, before any GL work; the frame size."""
    size = args.size or default_size
    check_size(size)
    check_samples(args.samples)
    check_framebuffer(size, args.samples)
    return size


def load(scene: str | None, gltf_brdf: str = "mix", gltf_ambient: str | None = None
         ) -> tuple[scene_file.SceneDescription, tuple[int, int], bool]:
    """The scene to draw, its default size, and whether it is the showcase; a glTF file's
    notes (what it leaves out) go to stderr."""
    if scene is None:
        if gltf_ambient is not None:
            raise UserError(f"--gltf-ambient {show(gltf_ambient)} goes with a glTF file, and "
                            "none is given (the showcase is drawn)")
        from ..runtime import showcase

        return showcase.description(), showcase.DEFAULT_SIZE, True
    return load_scene(scene, gltf_brdf, gltf_ambient), DEFAULT_SCENE_SIZE, False


def run(args: argparse.Namespace) -> int:
    light_form_of(args)  # a wrong --light-form before the scene is read
    args.gbuffer = gbuffer_of(args)  # --gbuffer alone was ignored: it needs the pipeline
    if args.output is not None:  # before the scene is read: a wrong -o is the quickest no
        check_output_file(args.output, "-o", (".png",), "a PNG file")
    check_samples(args.samples)
    if args.size is not None:
        check_size(args.size)
    output_of(args)  # contradicting output flags before the scene is read
    description, default_size, is_showcase = load(args.scene, args.gltf_brdf, args.gltf_ambient)
    form = light_form_of(args, description.light_form)
    output = output_of(args, getattr(description, "output", None))
    if not description.objects:
        raise UserError(f"{show_path(args.scene)}: no [[objects]]: nothing to render")
    size = check_view_args(args, default_size)
    if args.pipeline == "deferred":
        check_deferred_frame(description, size, args.gbuffer)
    out = Path(args.output) if args.output else Path(f"{description.name}.png")
    check_output_file(out, "-o" if args.output else "the output (NAME.png from the scene)",
                      (".png",), "a PNG file")

    import moderngl

    from ..runtime.assemble import build_scene
    from ..runtime.context import check_gl_limits, shared_headless
    from ..runtime.loading import check_scene_files
    from ..runtime.render import png_bytes, render_linear, to_8bit

    textures = check_scene_files(description)
    ctx = shared_headless()
    check_gl_limits(ctx, size, args.samples, textures)
    scene = build_scene(ctx, description, pipeline=args.pipeline, gbuffer=args.gbuffer,
                        light_form=form, output=output)
    if args.pipeline == "deferred":
        print(scene.deferred.programs.layout.summary())
    try:
        linear = render_linear(scene, size, args.samples)
    except moderngl.Error as exc:  # memory past what its limits allow, or a user
        # module's GLSL the driver's compiler refused: the driver's words say which
        raise driver_error(exc, size, args.samples) from None
    finally:
        scene.release()
    # with a stage the shader wrote display values: to_8bit clamps and rounds alone
    rgb8 = to_8bit(linear)
    if is_showcase:
        from ..runtime.showcase import annotate

        rgb8 = annotate(rgb8)
    for path in write_all(out.parent, {out.name: png_bytes(rgb8)}):
        print_path(path)
    return 0
