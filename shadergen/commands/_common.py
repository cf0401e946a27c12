"""Flag parsing and argument checks shared by sub-commands.

``render``, ``view``, ``accuracy`` and ``bench`` read sizes, samples, frames and
threads through the same validators here, with the same bounds and messages, and
check every output file they will write before any work starts
(:func:`check_output_file`). Bounds that depend on the GL driver are checked once a
context exists (:func:`shadergen.runtime.context.check_gl_limits`).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import tomllib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .. import scenes
from ..errors import UserError, escape_controls, show, show_path
from ..materials.metallic_roughness import MetallicRoughness
from ..files import check_file_name, check_path_text
from ..params import FLOAT32_MAX
from ..targets import DEFAULT_TARGET, PRECISIONS, TARGETS

#: the largest side of a frame: the GL_MAX_RENDERBUFFER_SIZE / GL_MAX_TEXTURE_SIZE that
#: drivers commonly offer (llvmpipe: 16384); the context's own limit is checked too
MAX_SIDE = 16384
#: more multisampling samples than any driver offers (GL_MAX_SAMPLES is 4 to 32)
MAX_SAMPLES = 64
#: frames of a timing or a viewer run
MAX_FRAMES = 1_000_000
#: llvmpipe rasteriser threads (LP_NUM_THREADS; Mesa caps it at 32 or 64 by version)
MAX_THREADS = 64
#: random samples per variant of `shadergen accuracy`
MAX_ACCURACY_SAMPLES = 1 << 22
#: the most memory the framebuffers of one frame and its read-back may take
MAX_FRAMEBUFFER_BYTES = 4 << 30

#: --param keys whose value is a file name or a word, taken as written (bricks.png)
VERBATIM_KEYS = ("texture", "kd_source")


def parse_value(text: str, where: str, verbatim: bool = False) -> Any:
    """``64`` -> 64, ``0.8,0.2,0.2`` or ``[0.8, 0.2, 0.2]`` -> a list, ``course`` -> a
    string; with ``verbatim`` (a file name), the text itself unless it is a quoted TOML
    string."""
    if escape_controls(text) != text:
        raise UserError(f"{where}: the value {show(text)} holds a control character (a "
                        "newline, a tab, a NUL byte)")
    raw = text.strip()
    if verbatim:
        try:
            value = tomllib.loads(f"v = {raw}")["v"]
        except (tomllib.TOMLDecodeError, RecursionError):
            return raw
        return value if isinstance(value, str) else raw
    if "," in raw and not raw.startswith("["):
        raw = f"[{raw}]"
    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except RecursionError:  # [[[[... nested past what the TOML reader recurses
        raise UserError(f"{where}: the value {show(text)} is nested too deeply") from None
    except tomllib.TOMLDecodeError:
        if raw.replace("_", "").isalnum():
            return raw
        raise UserError(f"{where}: cannot read the value {show(text)}") from None


def key_values(items: list[str] | None, flag: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise UserError(f"{flag} {show(item)} must be NAME=VALUE")
        name = name.strip()
        out[name] = parse_value(value, f"{flag} {show(item)}", verbatim=name in VERBATIM_KEYS)
    return out


def add_target_flags(parser: argparse.ArgumentParser, default: str | None = DEFAULT_TARGET) -> None:
    parser.add_argument("--target", default=default, metavar="TARGET",
                        help=f"GLSL dialect: {', '.join(TARGETS)} (default {DEFAULT_TARGET})")
    parser.add_argument("--precision", default="highp", metavar="PRECISION",
                        help=f"float precision on ES targets: {', '.join(PRECISIONS)}")


def add_light_form_flags(parser: argparse.ArgumentParser, loops_flag: bool = False,
                         scene_default: bool = False) -> None:
    """``--light-form`` (and, where it existed, the older ``--light-loops``)."""
    default = "the scene file's light_form, else auto" if scene_default else "auto"
    parser.add_argument("--light-form", metavar="FORM",
                        help="how several lights of a kind are written: auto (by cost), "
                        "unrolled, loops, or loopsK (a loop of K lights per pass); "
                        f"default {default} (docs/lights.md: Light forms)")
    if loops_flag:
        parser.add_argument("--light-loops", action="store_true",
                            help="the same as --light-form loops")


def light_form_of(args: argparse.Namespace, scene_form: str | None = None) -> str:
    """The light form the flags ask for, checked: --light-form, --light-loops, the
    scene file's, or auto."""
    from ..compose.forms import parse_form

    form = getattr(args, "light_form", None)
    if getattr(args, "light_loops", False):
        if form is not None and form != "loops":
            raise UserError(f"--light-loops and --light-form {show(form)} disagree: give one")
        form = "loops"
    if form is None:
        return scene_form or "auto"
    return parse_form(form, "--light-form")


# -- argparse types: the form of a value ------------------------------------------------

def whole_number(text: str) -> int:
    """argparse type: a whole number (bounds are checked by the ``check_*`` below)."""
    stripped = text.strip()
    digits = stripped.lstrip("+-")
    if not digits.isdigit() or not digits.isascii() or len(digits) > 18:
        raise argparse.ArgumentTypeError(f"{show(text)} is not a whole number")
    return int(stripped)


whole_number.__name__ = "whole number"


def wxh(text: str) -> tuple[int, int]:
    """argparse type: ``800x600`` (bounds: :func:`check_size`)."""
    w, sep, h = text.lower().partition("x")
    try:
        size = (whole_number(w), whole_number(h)) if sep else None
    except argparse.ArgumentTypeError:
        size = None
    if size is None or min(size) < 1:
        raise argparse.ArgumentTypeError(f"{show(text)} is not WxH with two whole numbers "
                                         ">= 1 (e.g. 800x600)")
    return size


# -- bounds: the same rule and message in every command ---------------------------------

def check_count(value: int | None, flag: str, low: int, high: int) -> int | None:
    """``value`` within [low, high], else ``--flag VALUE: must be LOW to HIGH``."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise UserError(f"{flag} {show(value)}: must be a whole number")
    if not low <= value <= high:
        raise UserError(f"{flag} {value}: must be {low} to {high}")
    return value


def check_size(size: tuple[int, int] | int | None, flag: str = "--size") -> None:
    """A frame size, WxH or N (N x N), each side 1 to MAX_SIDE pixels."""
    if size is None:
        return
    w, h = (size, size) if isinstance(size, int) else size
    if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
        shown = str(size) if isinstance(size, int) else f"{w}x{h}"
        raise UserError(f"{flag} {shown}: each side must be 1 to {MAX_SIDE} pixels")


def check_samples(samples: int | None, flag: str = "--samples") -> None:
    """Multisampling samples per pixel: 0 (none) to MAX_SAMPLES; the driver's own
    GL_MAX_SAMPLES is checked once a context exists."""
    check_count(samples, flag, 0, MAX_SAMPLES)
    if samples is not None and samples > 1 and samples & (samples - 1):
        # moderngl takes powers of two only; 3 came back as a driver error blamed on --size
        raise UserError(f"{flag} {samples} must be 0, 1 or a power of two (2, 4, 8, ...)")


def check_frames(frames: int | None, flag: str = "--frames", low: int = 1) -> None:
    check_count(frames, flag, low, MAX_FRAMES)


def check_threads(threads: int | None, flag: str = "--threads") -> None:
    check_count(threads, flag, 0, MAX_THREADS)


def framebuffer_bytes(size: tuple[int, int], samples: int) -> int:
    """About what one frame takes: RGBA32F colour and 32-bit depth per sample, the
    resolved colour, and the float read-back with its 8-bit conversion."""
    w, h = size
    s = max(samples, 1)
    per_pixel = 20 * s + (16 if samples > 1 else 0) + 40
    return w * h * per_pixel


def check_framebuffer(size: tuple[int, int] | int, samples: int = 0,
                      flags: str | None = None) -> None:
    """Refuse a frame whose buffers would take more than MAX_FRAMEBUFFER_BYTES, before
    anything is allocated."""
    wh = (size, size) if isinstance(size, int) else size
    check_size(size)
    need = framebuffer_bytes(wh, samples)
    if need > MAX_FRAMEBUFFER_BYTES:
        told = flags or (f"--size {wh[0]}x{wh[1]}" + (f" --samples {samples}" if samples > 1
                                                        else ""))
        raise UserError(f"{told}: the frame would take {need / 2**30:.1f} GiB of memory, "
                        f"more than the {MAX_FRAMEBUFFER_BYTES >> 30} GiB allowed; lower "
                        "--size" + (" or --samples" if samples > 1 else ""))


def check_output_file(path: str | os.PathLike[str] | None, flag: str,
                      suffixes: Sequence[str] = (), kind: str = "") -> Path | None:
    """Check, before any work, that ``path`` can be written: a file name (not a
    folder) with one of ``suffixes``, in an existing folder this process can write."""
    if path is None:
        return None
    p = check_path_text(path, flag)
    shown = show_path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        names = " or ".join(f"*{s}" for s in suffixes)
        what = kind or f"a {suffixes[0].lstrip('.').upper()} file"
        raise UserError(f"{flag} {shown}: the output is {what}, name it {names}")
    parent = p.parent
    try:  # a folder without search permission: stat raises where exists() would not
        os.stat(parent)
        p.is_dir()
    except PermissionError as exc:
        raise UserError(f"{flag} {shown}: cannot look into folder {show_path(parent)}: "
                        f"{exc.strerror}") from None
    except OSError:
        pass  # missing, a file, a loop: told below
    if p.is_dir():
        raise UserError(f"{flag} {shown} is a folder: give a file name")
    # the rule every output file is written under (files.write_all), before any work
    check_file_name(p.name, f"{flag} file name")
    if not parent.exists():
        raise UserError(f"{flag} {shown}: folder {show_path(parent)} does not exist")
    if not parent.is_dir():
        raise UserError(f"{flag} {shown}: {show_path(parent)} is a file, not a folder")
    try:  # the real test: root passes os.access, a read-only file system does not
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as exc:
        raise UserError(f"{flag} {shown}: cannot write into folder {show_path(parent)}: "
                        f"{exc.strerror}") from None
    if p.exists() and not p.is_file():
        # a device, pipe or socket: the file would be renamed over it (as root, /dev/full
        # itself), and the text would not reach it
        raise UserError(f"{flag} {shown} is not a regular file (a device, pipe or socket): "
                        "give a file name")
    if p.exists() and not os.access(p, os.W_OK):
        raise UserError(f"{flag} {shown}: the file exists and cannot be written")
    return p


def print_path(path: str | os.PathLike[str]) -> None:
    """A written file's path on standard output, in whatever encoding that has: what
    it cannot spell (a non-ASCII folder under PYTHONIOENCODING=ascii, a name's bytes
    that are not UTF-8) as a backslash escape, so that a run that wrote every file
    ends with status 0, not with an encoding error after the work."""
    text = os.fspath(path)
    encoding = getattr(sys.stdout, "encoding", None) or "utf-8"
    try:
        text = text.encode(encoding, "backslashreplace").decode(encoding)
    except LookupError:  # an encoding name Python does not know: plain ASCII then
        text = text.encode("ascii", "backslashreplace").decode("ascii")
    print(text)


def gbuffer_of(args: Any) -> str:
    """--gbuffer's format, which only the deferred pipeline has: given with the forward
    one it changed nothing, silently."""
    if args.gbuffer is not None and args.pipeline != "deferred":
        raise UserError(f"--gbuffer {args.gbuffer} goes with --pipeline deferred (this "
                        f"pipeline, {args.pipeline}, has no G-buffer)")
    return str(args.gbuffer or "precise")



def add_gltf_flags(p: argparse.ArgumentParser) -> None:
    """--gltf-brdf: how a glTF file's metallic-roughness materials are shaded."""
    p.add_argument("--gltf-brdf", choices=MetallicRoughness.options["combine"], default="mix",
                   help="a glTF file's metallic-roughness BRDF: mix (glTF 2.0's definition, "
                   "Appendix B, as three.js computes it; default), lerp_f0 (its "
                   "implementation notes, Khronos's Sample Viewer) or filament (no 1 - F on "
                   "the diffuse, Filament's direct light)")
    p.add_argument("--gltf-ambient", metavar="E",
                   help="add to a glTF file's lights an ambient light of irradiance E (one "
                   "number, or R,G,B; linear), as a three.js page adds an AmbientLight: the "
                   "indirect light its occlusionTexture darkens (glTF has none)")


def gltf_ambient_of(text: str | None) -> tuple[float, float, float] | None:
    """--gltf-ambient's irradiance: one number (grey) or three, each from 0 to the
    largest float32 (a uniform's)."""
    if text is None:
        return None
    try:
        parts = [float(x) for x in text.split(",")]
    except ValueError:
        parts = []
    if len(parts) not in (1, 3) or not all(0 <= x <= FLOAT32_MAX for x in parts):
        raise UserError(f"--gltf-ambient {show(text)}: give one number or R,G,B, each "
                        f"from 0 to {FLOAT32_MAX:.3g} (an irradiance, linear)")
    r, g, b = parts * 3 if len(parts) == 1 else parts
    return (r, g, b)


def load_scene(path: str, gltf_brdf: str = "mix", gltf_ambient: str | None = None) -> Any:
    """The scene of a TOML or glTF file (shadergen.scenes); a glTF file's notes, what it
    draws without, go to stderr, one line each. ``gltf_ambient``: --gltf-ambient's text."""
    description = scenes.load(path, gltf_brdf=gltf_brdf,
                              gltf_ambient=gltf_ambient_of(gltf_ambient))
    for note in description.notes:
        print(f"shadergen: note: {note}", file=sys.stderr)
    return description
