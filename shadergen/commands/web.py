"""``shadergen web``: write a static page that draws a scene (or the showcase) in WebGL."""

from __future__ import annotations

import argparse
import contextlib
import os
import shutil
import tempfile
from collections.abc import Mapping
from pathlib import Path

from .. import scene_file
from ..errors import UserError, show_path
from ..files import TEMP_PREFIX, check_path_text, folder_lock, resolved
from ..targets import PRECISIONS
from ._common import add_gltf_flags, add_light_form_flags, light_form_of, load_scene, print_path
from ._output import add_output_flags, output_of


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("web", help="write a static WebGL page that draws a scene (or the "
                       "showcase)",
                       description="Write DIR/index.html and what it needs (the pairs and "
                       "their manifests, the scene as JSON, the meshes, the textures and "
                       "shadergen.js): a page that draws SCENE in the browser with the "
                       "composed pairs, binding every uniform from the manifests, with orbit "
                       "(drag) and zoom (wheel). It opens from file:// or any static server. "
                       "Without SCENE, the showcase.")
    p.add_argument("scene", nargs="?", help="scene file (TOML) or glTF 2.0 file (.gltf, "
                   ".glb); default: the showcase")
    add_gltf_flags(p)
    p.add_argument("-o", "--output", metavar="DIR",
                   help="output folder, replaced whole if it holds an earlier page and "
                   "nothing else (default: NAME-web, NAME from the scene)")
    p.add_argument("--target", default="es300", metavar="TARGET",
                   help="es300 (WebGL2, default) or es100 (WebGL1)")
    p.add_argument("--precision", default="highp", metavar="PRECISION",
                   help=f"float precision: {', '.join(PRECISIONS)}")
    add_light_form_flags(p, loops_flag=True, scene_default=True)
    add_output_flags(p)  # --exposure, --tone-map, --encoding, --gamma (docs/output.md)
    p.add_argument("--runtime-only", metavar="DIR",
                   help="write only the runtime into DIR (its ES modules, package.json, "
                   "shadergen.d.ts and shadergen.bundle.js, a classic script for file:// "
                   "pages; docs/web.md), no page: with no SCENE")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..web.page import build, check_target

    if args.runtime_only is not None:
        return run_runtime_only(args)
    check_target(args.target)
    light_form_of(args)  # a wrong --light-form before the scene is read
    output_of(args)  # contradicting output flags before the scene is read
    if args.precision not in PRECISIONS:
        from ..errors import unknown_name

        raise unknown_name("precision", args.precision, PRECISIONS)
    if args.output is not None:  # before the scene is read: a wrong -o is the quickest no
        check_output_folder(args.output, "-o")
    if args.scene is None:
        from ..runtime import showcase

        description = showcase.description()
    else:
        description = load_scene(args.scene, args.gltf_brdf, args.gltf_ambient)
    if not description.objects:
        raise UserError(f"{show_path(args.scene)}: no [[objects]]: nothing to draw")
    shown = Path(args.output) if args.output else Path(f"{description.name}-web")
    flag = "-o" if args.output else "the output (NAME-web from the scene)"
    check_output_folder(shown, flag)
    out = resolved_folder(shown, flag)
    from ..runtime.loading import check_scene_files

    check_scene_files(description)
    files = build(description, args.target, args.precision,
                  light_form=light_form_of(args, description.light_form),
                  output=output_of(args, description.output))
    write_folder(out, files, shown)
    print_path(shown / "index.html")
    return 0


def run_runtime_only(args: argparse.Namespace) -> int:
    from ..web.runtime_package import write_runtime

    if args.scene is not None or args.output is not None:
        raise UserError("--runtime-only DIR writes the runtime alone: give no SCENE and no -o")
    for path in write_runtime(args.runtime_only):
        print_path(path)
    return 0


def resolved_folder(path: Path, flag: str) -> Path:
    """The folder ``path`` names, resolved once (``e/../e``, ``../e`` from inside it, a
    symbolic link to a folder: every rename then names the real folder, and a link stays
    a link to the new page); refused when it is the working folder or holds it, which
    renaming away would pull from under the shell that runs this."""
    real = resolved(path, flag)
    shown = show_path(path)
    if real.parent == real:
        raise UserError(f"{flag} {shown}: give a folder below the file system's root")
    here = Path(os.path.realpath(os.getcwd()))
    if real == here or real in here.parents:
        raise UserError(f"{flag} {shown} is the working folder or holds it: the page "
                        "replaces its folder whole; run from outside it, or give another "
                        "folder")
    return real


#: what a page holds: its top-level files, and its folders with the suffixes of theirs
PAGE_FILES = frozenset({"index.html", "data.js", "scene.json", "shadergen.js"})
PAGE_FOLDERS = {"pairs": (".vert", ".frag", ".json"), "meshes": (".bin",),
                "textures": (".png",)}


def is_page_folder(path: Path) -> bool:
    """Whether ``path`` is empty or holds a page this command wrote (so may be replaced)."""
    from ..web.page import GENERATOR

    try:
        entries = list(path.iterdir())
        if not entries:
            return True
        return GENERATOR in (path / "index.html").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False


def foreign_entries(path: Path) -> list[str]:
    """What in an earlier page's folder the page did not write (a user's notes, a folder
    of their own): replacing the folder would delete them."""
    foreign = []
    for entry in sorted(path.iterdir()):
        if entry.name in PAGE_FILES and entry.is_file() and not entry.is_symlink():
            continue
        suffixes = PAGE_FOLDERS.get(entry.name)
        if suffixes is not None and entry.is_dir() and not entry.is_symlink():
            foreign += [f"{entry.name}/{inner.name}" for inner in sorted(entry.iterdir())
                        if inner.is_symlink() or not inner.is_file()
                        or inner.suffix not in suffixes]
            continue
        foreign.append(entry.name + ("/" if entry.is_dir() else ""))
    return foreign


def check_output_folder(path: str | os.PathLike[str], flag: str,
                        written: str | os.PathLike[str] | None = None) -> Path:
    """A folder this command may write: new (in an existing, writable folder), empty, or
    an earlier page of ours; never a file or a folder of other things. Messages name
    ``written`` (what the user wrote) when given, else ``path``."""
    p = check_path_text(path, flag)
    shown = show_path(path if written is None else written)
    if p.exists() and not p.is_dir():
        raise UserError(f"{flag} {shown} is a file: give a folder")
    if p.is_dir() and not is_page_folder(p):
        raise UserError(f"{flag} {shown} holds other files (no index.html of shadergen web): "
                        "give a new or empty folder")
    if p.is_dir():
        # an earlier page is replaced whole: it silently deleted a user's notes.txt in it
        try:
            foreign = foreign_entries(p)
        except OSError as exc:  # a folder of the page this user may not list
            raise UserError(f"{flag} {shown}: cannot read what it holds: "
                            f"{exc.strerror}") from None
        if foreign:
            listed = ", ".join(show_path(f) for f in foreign[:3]) + \
                (f" and {len(foreign) - 3} more" if len(foreign) > 3 else "")
            raise UserError(f"{flag} {shown} holds an earlier page and files it did not "
                            f"write ({listed}), which replacing it would delete: move them, "
                            "or give a new or empty folder")
    parent = p.absolute().parent
    if not parent.is_dir():
        raise UserError(f"{flag} {shown}: folder {show_path(parent)} does not exist")
    if p.absolute() == parent:  # the file system's root
        raise UserError(f"{flag} {shown}: give a folder below it")
    try:
        with tempfile.TemporaryDirectory(prefix=TEMP_PREFIX, dir=parent):
            pass
    except OSError as exc:
        raise UserError(f"{flag} {shown}: cannot write into folder {show_path(parent)}: "
                        f"{exc.strerror}") from None
    return p


def write_folder(out: Path, files: Mapping[str, bytes], shown: Path | None = None) -> None:
    """Write the folder whole or not at all: the files go into a temporary folder beside
    ``out``, which is then renamed to ``out`` (an earlier page there is renamed away
    first and removed after) under the parent folder's lock, with Ctrl-C held off
    during the renames. On any failure the temporary folder is removed, and an earlier
    page is back in its place. ``out`` is resolved (:func:`resolved_folder`); ``shown``,
    what the user wrote, is what messages name."""
    from ..files import _file_mode, _signals_held

    out = Path(os.path.realpath(out))  # one name for every rename below
    shown = out if shown is None else shown
    parent = out.parent
    mode = _file_mode()
    with folder_lock(parent):
        check_output_folder(out, "-o", shown)  # again, under the lock
        tmp = Path(tempfile.mkdtemp(prefix=TEMP_PREFIX, dir=parent))
        old: Path | None = None
        try:
            for rel, content in files.items():
                target = tmp / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(content)
                target.chmod(mode)
            for folder in {tmp, *(p for p in tmp.rglob("*") if p.is_dir())}:
                folder.chmod(mode | ((mode & 0o444) >> 2))  # r -> x: folders can be entered
            with _signals_held():
                if out.exists():
                    old = parent / f"{TEMP_PREFIX}old-{tmp.name[len(TEMP_PREFIX):]}"
                    os.rename(out, old)
                os.rename(tmp, out)
        except OSError as exc:
            if old is not None and not out.exists():
                with contextlib.suppress(OSError):
                    os.rename(old, out)
                old = None
            raise UserError(f"cannot write {show_path(shown)}: {exc.strerror}") from None
        finally:
            with contextlib.suppress(OSError):
                if tmp.exists():
                    shutil.rmtree(tmp)
            if old is not None:
                shutil.rmtree(old, ignore_errors=True)
