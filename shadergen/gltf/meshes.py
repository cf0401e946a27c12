"""Mesh primitives: their attributes read and checked, strips and fans turned into
triangles. Points and lines are left out with a note (not an error: the rest of the
file still draws)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .accessors import read_accessor
from .checks import GltfError, index, integer, text
from .read import Document

TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 4, 5, 6
MODE_NAMES = {0: "POINTS", 1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP"}


@dataclass(frozen=True)
class Shape:
    """One primitive's vertex data, before a node places it."""

    name: str
    positions: np.ndarray
    normals: np.ndarray | None
    tangents: np.ndarray | None
    texcoords: tuple[np.ndarray, ...]
    colors: np.ndarray | None
    indices: np.ndarray | None
    material: int | None


def read_mesh(doc: Document, m: int) -> list[Shape]:
    """Mesh ``m``'s drawable primitives (a note for each one left out)."""
    mesh = doc.gltf.meshes[m]
    name = text(mesh.name, f"mesh {m}.name", "") or f"mesh{m}"
    primitives = mesh.primitives or []
    if not isinstance(primitives, list) or not primitives:
        raise GltfError(f"mesh {m} has no primitives")
    out = []
    for j, primitive in enumerate(primitives):
        shape = _read_primitive(doc, primitive, f"mesh {m} primitive {j}", f"{name}/{j}")
        if shape is not None:
            out.append(shape)
    return out


def _read_primitive(doc: Document, primitive: object, where: str, name: str) -> Shape | None:
    mode = integer(getattr(primitive, "mode", None), f"{where}.mode", default=TRIANGLES)
    if mode in MODE_NAMES:
        doc.notes.append(f"{where} ({name}) is {MODE_NAMES[mode]}: only triangles are "
                         "drawn, it is left out")
        return None
    if mode not in (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN):
        raise GltfError(f"{where}.mode = {mode} is not a glTF primitive mode (0 to 6)")
    attributes = getattr(primitive, "attributes", None)
    attrs = {k: v for k, v in vars(attributes).items() if v is not None} if attributes else {}
    if "POSITION" not in attrs:
        raise GltfError(f"{where} has no POSITION attribute")
    if getattr(primitive, "targets", None):
        doc.notes.append(f"{where} ({name}) has morph targets: drawn as its base mesh")
    count = len(doc.gltf.accessors or [])

    def attribute(semantic: str, rule: str) -> np.ndarray:
        a = index(attrs[semantic], count, f"{where}.attributes.{semantic}", "accessors")
        return read_accessor(doc, a, rule, f"{where}.attributes.{semantic}")

    def optional(semantic: str, rule: str) -> np.ndarray | None:
        return attribute(semantic, rule) if semantic in attrs else None

    positions = attribute("POSITION", "POSITION")
    values = {"NORMAL": optional("NORMAL", "NORMAL"),
              "TANGENT": optional("TANGENT", "TANGENT"),
              "TEXCOORD_0": optional("TEXCOORD_0", "TEXCOORD"),
              "TEXCOORD_1": optional("TEXCOORD_1", "TEXCOORD"),
              "COLOR_0": optional("COLOR_0", "COLOR")}
    n = len(positions)
    for semantic, array in {"POSITION": positions, **values}.items():
        if array is None:
            continue
        if len(array) != n:
            raise GltfError(f"{where}: {semantic} has {len(array)} elements, POSITION {n}")
        if not np.isfinite(array).all():
            bad = int(np.argwhere(~np.isfinite(array))[0][0])
            raise GltfError(f"{where}: {semantic} (accessor {attrs[semantic]}) holds NaN or "
                            f"infinity (element {bad})")
    indices = _triangles(doc, primitive, where, mode, n)
    colors = values["COLOR_0"]
    if colors is not None and colors.shape[1] == 3:
        colors = np.concatenate([colors, np.ones((n, 1), np.float32)], axis=1)
    material = getattr(primitive, "material", None)
    if material is not None:
        material = index(material, len(doc.gltf.materials or []), f"{where}.material",
                         "materials")
    texcoords = tuple(t for t in (values["TEXCOORD_0"], values["TEXCOORD_1"]) if t is not None)
    if values["TEXCOORD_0"] is None and values["TEXCOORD_1"] is not None:
        raise GltfError(f"{where} has TEXCOORD_1 without TEXCOORD_0")
    return Shape(name, *(_frozen(a) for a in (positions, values["NORMAL"],
                                              values["TANGENT"])),
                 tuple(_frozen(t) for t in texcoords), _frozen(colors), _frozen(indices),
                 material)


def _triangles(doc: Document, primitive: object, where: str, mode: int, n: int,
               ) -> np.ndarray | None:
    """The primitive's triangle list: its indices checked below ``n``, a strip or a fan
    turned into triangles; None for a non-indexed triangle list."""
    i = getattr(primitive, "indices", None)
    if i is None:
        order = None
        total = n
    else:
        i = index(i, len(doc.gltf.accessors or []), f"{where}.indices", "accessors")
        order = read_accessor(doc, i, "indices", f"{where}.indices")
        total = len(order)
        if order.size and int(order.max()) >= n:
            raise GltfError(f"{where}: index {int(order.max())} (accessor {i}) is past the "
                            f"{n} vertices")
    if mode == TRIANGLES:
        if total % 3:
            raise GltfError(f"{where}: {total} {'indices' if order is not None else 'vertices'}"
                            " is not a multiple of 3 (TRIANGLES)")
        return order
    if total < 3:
        raise GltfError(f"{where}: a strip or fan of {total} vertices draws nothing")
    k = np.arange(total - 2)
    if mode == TRIANGLE_STRIP:  # the spec: triangle k is (k, k + 1 + k%2, k + 2 - k%2)
        corners = np.stack([k, k + 1 + k % 2, k + 2 - k % 2], axis=1)
    else:  # TRIANGLE_FAN, the spec: triangle k is (k + 1, k + 2, 0)
        corners = np.stack([k + 1, k + 2, np.zeros_like(k)], axis=1)
    source = np.arange(total, dtype=np.uint32) if order is None else order
    return source[corners.reshape(-1)].astype(np.uint32)


def _frozen(array: np.ndarray | None) -> np.ndarray | None:
    if array is not None:
        array.setflags(write=False)
    return array
