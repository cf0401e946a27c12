"""Meshes from OBJ, PLY and glTF files through trimesh (the ``meshes`` extra).

A file that holds several parts (a glTF scene, an OBJ with groups) becomes one
mesh with every part placed by its node transform. Normals the file gives are
kept, missing ones are computed (area-weighted); texcoords and vertex colours
are kept when every part has them. Vertex colours in files are sRGB bytes and
become linear RGB, like every colour the shaders read.
"""

from __future__ import annotations

import io
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError, show, show_path
from ..files import check_path_text
from .geometry import smooth_normals
from .mesh import Mesh

MESH_SUFFIXES = (".obj", ".ply", ".gltf", ".glb", ".stl", ".off")


def _trimesh() -> Any:
    try:
        import trimesh
    except ImportError as exc:
        what = ("it is not installed" if exc.name == "trimesh"
                else f"it cannot be imported (no module named {exc.name!r})")
        raise UserError(f"loading mesh files needs trimesh (the meshes extra): {what}; "
                        "pip install 'shadergen[meshes]'") from None
    return trimesh


#: mesh formats that are text only; trimesh decodes them as UTF-8 and otherwise asks
#: charset_normalizer (no dependency of ours) to guess, which blames a missing module
TEXT_FORMATS = {".obj": "OBJ", ".off": "OFF"}


def _check_text(p: Path, given: object) -> bytes | None:
    """A binary file named .obj/.off is reported as such, and an OBJ face that refers to
    what the file does not have, before trimesh reads it. Returns the bytes of a text
    format (None for the others)."""
    fmt = TEXT_FORMATS.get(p.suffix.lower())
    if fmt is None:
        return None
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise UserError(f"cannot read mesh file {given}: {exc.strerror or exc}") from None
    at = data.find(b"\0")
    if at >= 0:
        raise UserError(f"mesh file {given} is a binary file (a NUL byte at offset {at}), "
                        f"not {fmt} text")
    if fmt == "OBJ":
        _check_obj_references(data, given)
    return data


UTF8_BOM = b"\xef\xbb\xbf"

#: OBJ's face elements and the vertex statements their references count (v/vt/vn)
_OBJ_FACE_REFERENCES = ("v", "vt", "vn")


def _obj_for_trimesh(data: bytes) -> bytes | None:
    """The OBJ text trimesh reads, where it would misread this one (None where it reads it
    as is): without a byte-order mark (Windows editors write one; trimesh takes it for part
    of the first statement and loses that vertex), and without comments after the numbers
    of v, vt, vn and f statements (trimesh refuses the whole file for one: "could not be
    read to its end due to unmatched data"). Other statements keep their text: a '#' may
    be part of a material's name."""
    body = data[len(UTF8_BOM):] if data.startswith(UTF8_BOM) else data
    lines = body.splitlines()
    changed = body is not data
    for i, line in enumerate(lines):
        if b"#" in line:
            fields = line.split(None, 1)
            if fields and fields[0] in (b"v", b"vt", b"vn", b"f"):
                lines[i] = line.split(b"#", 1)[0]
                changed = True
    return b"\n".join(lines) + b"\n" if changed else None


def _obj_statements(data: bytes) -> list[tuple[int, str, list[bytes]]]:
    """(line number, keyword, fields) of each statement that is not blank or a comment."""
    out = []
    for number, raw in enumerate(data.splitlines(), 1):
        fields = raw.split(b"#", 1)[0].split()
        if fields:
            out.append((number, fields[0].decode("utf-8", "replace"), fields[1:]))
    return out


def _check_obj_references(data: bytes, given: object) -> None:
    """Every face of an OBJ file refers to a vertex, texcoord and normal the file has:
    trimesh reports a reference past the end in numpy's words and 0-based (``index 3 is out
    of bounds for axis 0 with size 3`` for a face that wrote 4), and drops a face that
    wrote 0 (OBJ counts from 1), which drew a black image. A negative reference counts back
    from the statements read so far, as the format says; a positive one may name a
    statement further down."""
    statements = _obj_statements(data[len(UTF8_BOM):] if data.startswith(UTF8_BOM) else data)
    totals = dict.fromkeys(_OBJ_FACE_REFERENCES, 0)
    for _, keyword, _ in statements:
        if keyword in totals:
            totals[keyword] += 1
    seen = dict.fromkeys(_OBJ_FACE_REFERENCES, 0)
    where = f"mesh file {show_path(given)}"
    for number, keyword, fields in statements:
        if keyword in seen:
            seen[keyword] += 1
        if keyword != "f":
            continue
        for corner in fields:
            for what, ref in zip(_OBJ_FACE_REFERENCES, corner.split(b"/")):
                if not ref:
                    continue  # v//vn: no texcoord
                text = ref.decode("utf-8", "replace")
                try:
                    index = int(text)
                except ValueError:
                    raise UserError(f"{where} line {number}: the face's {what} reference "
                                    f"{show(text)} is not a whole number") from None
                if index == 0:
                    raise UserError(f"{where} line {number}: the face refers to {what} 0; "
                                    "OBJ counts from 1 (and from -1 backwards)")
                if index > totals[what]:
                    raise UserError(f"{where} line {number}: the face refers to {what} "
                                    f"{index}, but the file has {totals[what]} {what} lines")
                if -index > seen[what]:
                    raise UserError(f"{where} line {number}: the face refers to {what} "
                                    f"{index}, but only {seen[what]} {what} lines come "
                                    "before it")


def _undecodable(p: Path, given: object) -> UserError:
    """trimesh met bytes that are not UTF-8 (and has no charset_normalizer to guess)."""
    where = ""
    try:
        p.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        where = f" (byte 0x{exc.object[exc.start]:02x} at offset {exc.start})"
    except OSError:
        pass
    binary = ("" if p.suffix.lower() in TEXT_FORMATS
              else f", nor a binary {p.suffix.lstrip('.').upper()} file")
    return UserError(f"cannot read mesh file {given}: not UTF-8 text{where}{binary}; "
                     "save it as UTF-8")


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """The sRGB decoding function (IEC 61966-2-1), for values in [0, 1]."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def load_mesh(path: str | Path) -> Mesh:
    """One :class:`Mesh` from a mesh file."""
    p = check_path_text(path, "mesh")
    if p.is_dir():
        raise UserError(f"mesh {show_path(path)} is a folder, not a mesh file")
    if p.exists() and not p.is_file():
        raise UserError(f"mesh file {show_path(path)} is not a regular file (a device, pipe "
                        "or socket)")
    if not p.is_file():
        raise UserError(f"mesh file not found: {show_path(path)}")
    trimesh = _trimesh()
    data = _check_text(p, path)
    cleaned = None if data is None or p.suffix.lower() != ".obj" else _obj_for_trimesh(data)
    try:
        if cleaned is not None:
            # the resolver finds an mtllib next to the file
            loaded = trimesh.load(io.BytesIO(cleaned), file_type="obj", process=False,
                                  resolver=trimesh.resolvers.FilePathResolver(str(p)))
        else:
            loaded = trimesh.load(str(p), process=False)
    except ImportError as exc:  # a module trimesh wants for this file, not a bad file
        if exc.name == "charset_normalizer":
            raise _undecodable(p, path) from None
        raise UserError(f"cannot read mesh file {path}: trimesh needs the module "
                        f"{exc.name!r} for it: pip install {exc.name}") from None
    except Exception as exc:  # trimesh raises many kinds for a malformed or unknown file
        # some carry no message (a glTF accessor longer than its buffer): name the kind
        said = str(exc).strip() or f"{type(exc).__name__} (trimesh gave no reason)"
        if "escapes resolver root" in said:  # trimesh's advice is for its Python API
            said = (f"it refers to {said.split(' escapes', 1)[0]}, outside its folder: the "
                    "files a mesh names must be beside it or below it")
        raise UserError(f"cannot read mesh file {show_path(path)}: {said}") from None
    parts = loaded.dump() if isinstance(loaded, trimesh.Scene) else [loaded]
    parts = [m for m in parts if isinstance(m, trimesh.Trimesh) and len(m.faces)]
    if not parts:
        raise UserError(f"{show_path(path)} holds no triangles")
    for part in parts:
        _check_faces(part, path)
    return _concatenate(parts, p.stem)


def _check_faces(part: Any, given: object) -> None:
    """Every face of a part refers to one of its vertices: trimesh keeps a PLY face that
    names vertex 5 of 3 as it is (process=False), and the normals then failed in numpy."""
    faces = np.asarray(part.faces)
    count = len(part.vertices)
    low, high = int(faces.min()), int(faces.max())
    if low < 0 or high >= count:
        bad = low if low < 0 else high
        raise UserError(f"mesh file {show_path(given)}: a face refers to vertex {bad} "
                        f"(counting from 0), but the file has {count} vertices")


def _normals(m: Any) -> np.ndarray:
    # _cache: trimesh keeps the file's normals there, and would otherwise compute its
    # own (angle-weighted) on access; ours are area-weighted, as the issue asks
    if "vertex_normals" in m._cache:
        return np.asarray(m.vertex_normals, dtype=np.float64)
    return smooth_normals(np.asarray(m.vertices), np.asarray(m.faces))


def _texcoords(m: Any) -> np.ndarray | None:
    uv = getattr(m.visual, "uv", None)
    return None if uv is None or len(uv) != len(m.vertices) else np.asarray(uv)[:, :2]


def _colors(m: Any) -> np.ndarray | None:
    if getattr(m.visual, "kind", None) != "vertex":
        return None
    return srgb_to_linear(np.asarray(m.visual.vertex_colors)[:, :3] / 255.0)


def _all_or_none(arrays: list[np.ndarray | None]) -> np.ndarray | None:
    """Concatenated when every part has the attribute, else None."""
    if any(a is None for a in arrays):
        return None
    return np.concatenate(arrays)  # type: ignore[arg-type]


def _concatenate(parts: list[Any], name: str) -> Mesh:
    offsets = np.cumsum([0] + [len(m.vertices) for m in parts[:-1]])
    return Mesh(np.concatenate([np.asarray(m.vertices) for m in parts]),
                np.concatenate([np.asarray(m.faces) + o for m, o in zip(parts, offsets)]),
                normals=np.concatenate([_normals(m) for m in parts]),
                texcoords=_all_or_none([_texcoords(m) for m in parts]),
                colors=_all_or_none([_colors(m) for m in parts]), name=name)


def mesh_from_name(name: str, folder: Path | None = None) -> Mesh:
    """A primitive (``sphere``, ``cube``, ``plane``, ``torus``) or a mesh file, a
    relative path being looked for in ``folder`` (a scene file's folder)."""
    from .primitives import PRIMITIVES, primitive

    if name in PRIMITIVES:
        return primitive(name)
    return load_mesh(mesh_path(name, folder))


def mesh_path(name: str, folder: Path | None = None) -> Path:
    """The file a mesh name that is not a primitive refers to (checked for its suffix)."""
    from .primitives import PRIMITIVES

    p = check_path_text(name, "mesh")
    if not p.is_absolute() and folder is not None:
        p = folder / p
    if p.is_dir():
        raise UserError(f"mesh {show_path(name)} is a folder, not a mesh file")
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise UserError(f"mesh {show(name)} is neither a primitive ({', '.join(PRIMITIVES)}) "
                        f"nor a mesh file ({', '.join(MESH_SUFFIXES)})")
    return p


def texture_size(path: str | Path, shown: str | Path | None = None) -> tuple[int, int]:
    """Width and height from an image file's header, without decoding it; a UserError
    for a missing file, a folder, an unreadable image, or one past the decoding budget
    (Pillow's MAX_IMAGE_PIXELS, against decompression bombs)."""
    from PIL import Image, UnidentifiedImageError

    p = check_path_text(path, "texture")
    path = path if shown is None else shown  # what the messages name: what the user wrote
    if p.is_dir():
        raise UserError(f"texture {show_path(path)} is a folder, not an image file")
    if p.exists() and not p.is_file():
        raise UserError(f"texture {show_path(path)} is not a regular file (a device, pipe "
                        "or socket)")
    if not p.is_file():
        raise UserError(f"texture not found: {show_path(path)}")
    budget = Image.MAX_IMAGE_PIXELS
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            Image.MAX_IMAGE_PIXELS = None  # read the header's claim, check it here
            try:
                with Image.open(p) as img:
                    w, h = img.size
                    mode = img.mode
            finally:
                Image.MAX_IMAGE_PIXELS = budget
    except UnidentifiedImageError:
        raise UserError(f"cannot read texture {show_path(path)}: not an image file Pillow "
                        "reads (PNG, JPEG, ...)") from None
    except (OSError, ValueError, SyntaxError) as exc:
        said = str(exc).replace(str(p), show_path(path))
        raise UserError(f"cannot read texture {show_path(path)}: {said}") from None
    if budget is not None and w * h > budget:
        raise UserError(f"texture {show_path(path)} is {w}x{h} ({w * h / 1e6:.0f} million "
                        f"pixels): more than the {budget / 1e6:.0f} million decoded safely")
    if mode in WIDE_MODES:
        raise UserError(f"texture {show_path(path)} holds {WIDE_MODES[mode]} pixels (Pillow "
                        f"mode {mode}), which have no 8-bit sRGB meaning; save it as an 8- "
                        "or 16-bit PNG, or a JPEG")
    return w, h


#: Pillow modes of 32-bit pixels: convert("RGBA") clips them at 255 (a float image in
#: [0, 1] became black), and no range says what they mean as an sRGB colour
WIDE_MODES = {"I": "32-bit integer", "F": "32-bit float"}


def texture_rgba(path: str | Path, shown: str | Path | None = None) -> np.ndarray:
    """An image file's pixels as 8-bit RGBA (height, width, 4), top row first, after the
    header's checks (:func:`texture_size`). 16-bit greys are rounded to 8 bits: Pillow's
    convert("RGBA") clips them at 255, which made a 16-bit grey PNG white."""
    from PIL import Image, UnidentifiedImageError

    texture_size(path, shown)
    shown = path if shown is None else shown
    try:
        with Image.open(path) as img:
            if img.mode.startswith("I;16"):
                grey = np.asarray(img, dtype=np.float64) / 65535.0
                level = np.rint(grey * 255.0).astype(np.uint8)
                return np.dstack([level, level, level, np.full_like(level, 255)])
            return np.asarray(img.convert("RGBA"))
    except FileNotFoundError:
        raise UserError(f"texture not found: {show_path(shown)}") from None
    except (OSError, UnidentifiedImageError, Image.DecompressionBombError) as exc:
        raise UserError(f"cannot read texture {show_path(shown)}: {exc}") from None


def check_scene_files(description: Any) -> list[tuple[str, tuple[int, int]]]:
    """Before any GL work: every mesh file of a scene exists (and is not a folder), every
    texture's header reads and is within the decoding budget. Returns the textures'
    paths (as written) and sizes, for :func:`shadergen.runtime.context.check_gl_limits`."""
    from .primitives import PRIMITIVES

    textures: dict[Path, tuple[str, tuple[int, int]]] = {}
    held = getattr(description, "meshes", {})
    images = getattr(description, "images", {})
    for obj in description.objects:
        if obj.mesh not in PRIMITIVES and obj.mesh not in held:
            p = mesh_path(obj.mesh, description.folder)
            if p.exists() and not p.is_file():
                raise UserError(f"mesh file {show_path(obj.mesh)} is not a regular file (a "
                                "device, pipe or socket)")
            if not p.is_file():
                raise UserError(f"mesh file not found: {show_path(obj.mesh)}")
        texture = obj.material.texture
        if texture is not None and texture in images:  # held in memory: decoded and checked
            height, width = images[texture].shape[:2]
            textures[Path(description.folder) / texture] = (texture, (width, height))
        elif texture is not None:
            t = check_path_text(texture, "texture")
            if not t.is_absolute():
                t = Path(description.folder) / t
            if t not in textures:
                textures[t] = (texture, texture_size(t, texture))
    return list(textures.values())
