"""A .gltf or .glb file to a pygltflib document and its bytes.

The GLB container is read here, not by pygltflib, which reads past a chunk's end
without a word and warns instead of refusing a version-1 file: the header (magic
``glTF``, version 2, the length), each chunk's length against the file's end, the JSON
chunk first, at most one BIN chunk. The JSON is parsed once by :mod:`json` to tell a
glTF file (an object with an ``asset``) from anything else, then by pygltflib.

Buffers are read when an accessor or an image first needs them: the GLB's BIN chunk, a
base64 data URI (strictly: a stray character is an error, not skipped), or a file
next to the .gltf, its path percent-decoded as the spec says.
"""

from __future__ import annotations

import base64
import binascii
import json
import os
import re
import struct
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any
from urllib.parse import unquote

from ..errors import UserError, escape_controls, one_line, show, show_path, type_name
from .checks import GltfError, index, integer, item, text

#: the largest file read (a .gltf, .glb, .bin or image), in bytes
MAX_FILE_BYTES = 1 << 30
GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A  # "JSON" read as a little-endian uint32
CHUNK_BIN = 0x004E4942  # "BIN\0"
NOT_GLTF = "not a glTF file: expected a .gltf JSON or .glb"
#: the top-level properties that hold a list of objects
LISTS = ("accessors", "animations", "bufferViews", "buffers", "cameras", "images",
         "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures")
_VERSION = re.compile(r"2\.[0-9]+")
_SCHEME = re.compile(r"[A-Za-z][A-Za-z0-9+.-]*:")

if TYPE_CHECKING:
    import pygltflib


def shown_name(path: object) -> str:
    """The path as messages begin with it: control characters and undecodable bytes
    escaped, so the message stays one printable line."""
    name = show_path(path)
    try:
        raw = name.encode("utf-8", "surrogateescape")  # a byte the file system kept
    except UnicodeEncodeError:  # a lone surrogate written in a str
        raw = name.encode("utf-8", "backslashreplace")
    return raw.decode("utf-8", "backslashreplace")


@dataclass
class Document:
    """One parsed file: pygltflib's tree, its folder, its GLB BIN chunk, the notes."""

    gltf: pygltflib.GLTF2
    folder: Path
    bin_chunk: memoryview | None
    notes: list[str] = field(default_factory=list)
    images: dict[int, Any] = field(default_factory=dict)  # decoded once (images.py)
    _buffers: dict[int, memoryview] = field(default_factory=dict)

    def buffer(self, i: int) -> memoryview:
        """Buffer ``i``'s bytes, ``byteLength`` of them."""
        if i not in self._buffers:
            where = f"buffer {i}"
            buffer = self.gltf.buffers[i]
            length = integer(buffer.byteLength, f"{where}.byteLength", low=1)
            if buffer.uri is None:
                if i != 0 or self.bin_chunk is None:
                    raise GltfError(f"{where} has no uri and is not a GLB's BIN chunk "
                                    "(only buffer 0 of a .glb may leave uri out)")
                data: bytes | memoryview = self.bin_chunk
            else:
                data = self.uri_bytes(buffer.uri, where)
            if len(data) < length:
                raise GltfError(f"{where} holds {len(data)} bytes but its byteLength says "
                                f"{length}")
            self._buffers[i] = memoryview(data)[:length]  # a view: no copy
        return self._buffers[i]

    def buffer_view(self, i: int, where: str) -> memoryview:
        """The bytes of bufferView ``i``, checked against its buffer's end."""
        _, view = item(self.gltf.bufferViews, i, where, "bufferViews")
        at = f"bufferView {i}"
        b, _ = item(self.gltf.buffers, view.buffer, f"{at}.buffer", "buffers")
        offset = integer(view.byteOffset, f"{at}.byteOffset", default=0)
        length = integer(view.byteLength, f"{at}.byteLength", low=1)
        data = self.buffer(b)
        if offset + length > len(data):
            raise GltfError(f"{at} (bytes {offset} to {offset + length}) runs past the end "
                            f"of buffer {b} ({len(data)} bytes)")
        return data[offset:offset + length]

    def uri_bytes(self, uri: Any, where: str) -> bytes:
        """What a buffer's or image's ``uri`` holds: a data URI or a file beside the .gltf."""
        uri = text(uri, f"{where}.uri", "")
        if uri.startswith("data:"):
            head, comma, payload = uri.partition(",")
            if not comma or not head.endswith(";base64"):
                raise GltfError(f"{where}.uri is a data URI without ';base64,': only "
                                "base64 data URIs are read")
            try:
                return base64.b64decode(payload, validate=True)
            except (binascii.Error, ValueError):
                raise GltfError(f"{where}.uri is a data URI whose base64 is not valid"
                                ) from None
        return read_beside(self.folder, uri, where)


def read_beside(folder: Path, uri: str, where: str) -> bytes:
    """A file a relative URI names, beside the .gltf (percent-decoded)."""
    if not uri or any(ord(c) < 32 or ord(c) == 127 for c in uri):
        raise GltfError(f"{where}.uri = {show(uri)} is not a file name")
    if _SCHEME.match(uri):
        raise GltfError(f"{where}.uri = {show(uri)}: only files beside the glTF file and "
                        "data URIs are read, not other URI schemes")
    name = unquote(uri)
    if "\0" in name or Path(name).is_absolute():
        raise GltfError(f"{where}.uri = {show(uri)} must be a relative path")
    path = folder / name
    try:
        if not path.is_file():
            raise GltfError(f"{where}: file {show(name)} not found beside the glTF file"
                            if not path.exists() else
                            f"{where}: {show(name)} is not a regular file")
        if path.stat().st_size > MAX_FILE_BYTES:
            raise GltfError(f"{where}: {show(name)} is larger than "
                            f"{MAX_FILE_BYTES >> 30} GB")
        return path.read_bytes()
    except OSError as exc:
        raise GltfError(f"{where}: cannot read {show(name)}: {exc.strerror}") from None


def read_file(path: object) -> Document:
    """The file at ``path``, parsed; a UserError (its name first) if it is not glTF 2."""
    shown = shown_name(path)
    p = _checked_path(path, shown)
    try:
        if p.is_dir():
            raise UserError(f"{shown}: is a folder, not a .gltf or .glb file")
        if not p.exists():
            raise UserError(f"{shown}: glTF file not found")
        if not p.is_file():
            raise UserError(f"{shown}: not a regular file (a device, pipe or socket)")
        with p.open("rb") as fh:  # the size known first: read(n) allocates n bytes
            data = fh.read(min(p.stat().st_size, MAX_FILE_BYTES) + 1)
    except OSError as exc:
        raise UserError(f"{shown}: cannot read the file: {exc.strerror}") from None
    if len(data) > MAX_FILE_BYTES:
        raise UserError(f"{shown}: larger than {MAX_FILE_BYTES >> 30} GB")
    try:
        if data[:4] == GLB_MAGIC:
            json_text, bin_chunk = split_glb(data)
        elif p.suffix.lower() == ".glb":
            raise GltfError(f"{NOT_GLTF} (a .glb starts with 'glTF', this one with "
                            f"{show(data[:4])})")
        else:
            json_text, bin_chunk = decode_text(data), None
        return Document(parse_json(json_text), p.parent, bin_chunk)
    except GltfError as exc:
        raise UserError(one_line(f"{shown}: {exc}")) from None


def _checked_path(path: object, shown: str) -> Path:
    """``path`` as a Path; refused (the name first) when no file system can take it."""
    if isinstance(path, (str, bytes, os.PathLike)):
        text_ = os.fsdecode(path)
    else:
        raise UserError(f"{show(path)}: a glTF file's path must be a string or a path, "
                        f"not {type_name(path)}")
    if not text_:
        raise UserError("'': a glTF file's path is empty")
    if "\0" in text_:
        raise UserError(f"{shown}: a path cannot hold a NUL byte")
    try:
        os.fsencode(text_)
    except UnicodeEncodeError:
        raise UserError(f"{shown}: the path is not valid text (a lone surrogate)") from None
    return Path(text_)


def split_glb(data: bytes) -> tuple[str, memoryview | None]:
    """A GLB's JSON text and its BIN chunk, every length checked."""
    if len(data) < 12:
        raise GltfError(f"truncated GLB: {len(data)} bytes, less than its 12-byte header")
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise GltfError(f"GLB version {version}: only version 2 is read")
    if length > len(data):
        raise GltfError(f"truncated GLB: its header says {length} bytes, the file has "
                        f"{len(data)}")
    chunks: list[tuple[int, memoryview]] = []
    at = 12
    while at < length:
        if at + 8 > length:
            raise GltfError(f"truncated GLB: chunk {len(chunks)}'s header at byte {at} "
                            f"runs past the end ({length} bytes)")
        size, kind = struct.unpack_from("<II", data, at)
        if at + 8 + size > length:
            raise GltfError(f"GLB chunk {len(chunks)}'s length ({size} bytes from byte "
                            f"{at + 8}) runs past the end of the file ({length} bytes)")
        chunks.append((kind, memoryview(data)[at + 8:at + 8 + size]))  # no copy
        at += 8 + size
    if not chunks or chunks[0][0] != CHUNK_JSON:
        raise GltfError("the GLB's first chunk is not JSON (a GLB's JSON chunk comes "
                        "first)")
    kinds = [kind for kind, _ in chunks]
    if kinds.count(CHUNK_JSON) > 1 or kinds.count(CHUNK_BIN) > 1:
        raise GltfError("the GLB has more than one JSON or BIN chunk")
    bins = [chunk for kind, chunk in chunks if kind == CHUNK_BIN]
    return decode_text(bytes(chunks[0][1])), (bins[0] if bins else None)


def decode_text(data: bytes) -> str:
    try:
        out = data.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError:
        raise GltfError(f"{NOT_GLTF} (it is not UTF-8 text)") from None
    if not out.lstrip().startswith("{"):
        raise GltfError(f"{NOT_GLTF} (it does not start with a JSON object)")
    return out


def parse_json(json_text: str) -> pygltflib.GLTF2:
    """The JSON, checked to be glTF 2 (``asset.version``), as pygltflib's tree."""
    try:
        raw = json.loads(json_text)
    except json.JSONDecodeError as exc:
        raise GltfError(f"malformed JSON: {exc.msg} at line {exc.lineno} column "
                        f"{exc.colno}") from None
    except RecursionError:
        raise GltfError("malformed JSON: arrays or objects nested too deeply") from None
    except ValueError as exc:  # an integer past int's digit limit (sys.set_int_max_str_digits)
        raise GltfError(f"malformed JSON: {escape_controls(str(exc))[:100]}") from None
    if not isinstance(raw, dict) or not isinstance(raw.get("asset"), dict):
        raise GltfError(f"{NOT_GLTF} (the JSON has no 'asset' object)")
    version = raw["asset"].get("version")
    if not isinstance(version, str) or not _VERSION.fullmatch(version):
        raise GltfError(f"asset.version = {show(version)}: only glTF 2.x is read")
    minimum = raw["asset"].get("minVersion")
    if minimum is not None and minimum != "2.0":
        raise GltfError(f"asset.minVersion = {show(minimum)}: only glTF 2.0 is read")
    for key in LISTS:
        value = raw.get(key)
        if value is not None and not (isinstance(value, list)
                                      and all(isinstance(v, dict) for v in value)):
            raise GltfError(f"{key} must be a list of JSON objects")
    # imported here, where a file is read: its import is 60 ms of every command's
    # start-up (build_parser imports every command, and scene files place glTF files)
    import pygltflib

    try:  # pygltflib raises whatever its decoding meets (AttributeError, TypeError, ...)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gltf = pygltflib.GLTF2.from_json(json_text, infer_missing=True)
    except Exception as exc:  # noqa: BLE001 - any failure here is the file's
        detail = escape_controls(str(exc))[:120]
        raise GltfError(f"malformed glTF (pygltflib: {type(exc).__name__}: {detail})"
                        ) from None
    if not isinstance(gltf, pygltflib.GLTF2):
        raise GltfError("malformed glTF (pygltflib read nothing)")
    return gltf


def scene_nodes(doc: Document) -> list[int]:
    """The nodes drawn: the default scene's, else scene 0's, else every root node."""
    gltf = doc.gltf
    count = len(gltf.nodes or [])
    if gltf.scene is not None or gltf.scenes:
        s, scene = item(gltf.scenes, 0 if gltf.scene is None else gltf.scene, "scene",
                        "scenes")
        nodes = scene.nodes or []
        if not isinstance(nodes, list):
            raise GltfError(f"scenes[{s}].nodes must be a list of indices")
        return [index(n, count, f"scenes[{s}].nodes[{k}]", "nodes")
                for k, n in enumerate(nodes)]
    children = {c for node in gltf.nodes or [] for c in (node.children or [])
                if isinstance(c, int)}
    return [n for n in range(count) if n not in children]
