"""Accessors decoded with numpy: componentType, normalized, byteStride, byteOffset.

Every size is checked against the bufferView before a byte is read, so a hostile
``count`` of 10^12 is an error naming the accessor, not a 10 TB allocation. Sparse
accessors are refused (none of the exporters we read writes them for meshes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import show
from .checks import GltfError, boolean, integer, item, text
from .read import Document

#: componentType -> numpy dtype (little-endian, as glTF stores them)
COMPONENTS = {5120: np.dtype("<i1"), 5121: np.dtype("<u1"), 5122: np.dtype("<i2"),
              5123: np.dtype("<u2"), 5125: np.dtype("<u4"), 5126: np.dtype("<f4")}
COMPONENT_NAMES = {5120: "BYTE", 5121: "UNSIGNED_BYTE", 5122: "SHORT",
                   5123: "UNSIGNED_SHORT", 5125: "UNSIGNED_INT", 5126: "FLOAT"}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
#: an accessor without a bufferView is zeros; at most this many bytes of them
MAX_ZERO_BYTES = 64 << 20


@dataclass(frozen=True)
class Rule:
    """What a semantic accepts: accessor types, and componentTypes (normalized or not)."""

    types: tuple[str, ...]
    floats: bool = True  # FLOAT accepted
    normalized: tuple[int, ...] = ()  # integer componentTypes accepted when normalized
    plain: tuple[int, ...] = ()  # integer componentTypes accepted as integers


RULES = {
    "POSITION": Rule(("VEC3",)),
    "NORMAL": Rule(("VEC3",)),
    "TANGENT": Rule(("VEC4",)),
    "TEXCOORD": Rule(("VEC2",), normalized=(5121, 5123)),
    "COLOR": Rule(("VEC3", "VEC4"), normalized=(5121, 5123)),
    "indices": Rule(("SCALAR",), floats=False, plain=(5121, 5123, 5125)),
}


def read_accessor(doc: Document, i: int, semantic: str, where: str) -> np.ndarray:
    """Accessor ``i`` as ``semantic`` reads it (a RULES key): float32 ``(count, width)``
    for attributes, normalized integers mapped to [0, 1]; uint32 ``(count,)`` for
    indices. ``where`` says who refers to it (``mesh 0 primitive 1 POSITION``)."""
    _, acc = item(doc.gltf.accessors, i, where, "accessors")
    at = f"accessor {i} ({semantic})"
    kind = text(acc.type, f"{at}.type", "")
    component = integer(acc.componentType, f"{at}.componentType")
    normalized = boolean(acc.normalized, f"{at}.normalized", False)
    count = integer(acc.count, f"{at}.count", low=1)
    if kind not in WIDTHS or component not in COMPONENTS:
        raise GltfError(f"{at}: type {show(kind)} with componentType {component} is not a "
                        "glTF accessor type")
    rule = RULES[semantic]
    accepted = ((component == 5126 and rule.floats)
                or (normalized and component in rule.normalized)
                or (not normalized and component in rule.plain))
    if kind not in rule.types or not accepted:
        name = COMPONENT_NAMES[component] + (" normalized" if normalized else "")
        raise GltfError(f"{at}: {kind} of {name} is not valid for {semantic}")
    width, dtype = WIDTHS[kind], COMPONENTS[component]
    values = _values(doc, acc, at, count, width, dtype)
    if acc.sparse is not None:
        _substitute(doc, acc.sparse, f"{at}.sparse", values)
    if semantic == "indices":
        return values.reshape(count).astype(np.uint32)
    if component == 5126:
        return values.astype(np.float32)
    return (values.astype(np.float32) / np.float32(np.iinfo(dtype).max)).astype(np.float32)


def _values(doc: Document, acc: Any, at: str, count: int, width: int,
            dtype: np.dtype) -> np.ndarray:
    """The ``(count, width)`` elements as stored, every byte range checked first."""
    element = width * dtype.itemsize
    offset = integer(acc.byteOffset, f"{at}.byteOffset", default=0)
    view_index = acc.bufferView
    if view_index is None:  # the spec: no bufferView means zeros
        if count * element > MAX_ZERO_BYTES:
            raise GltfError(f"{at} has no bufferView and {count} elements: more than "
                            f"{MAX_ZERO_BYTES >> 20} MB of zeros")
        return np.zeros((count, width), dtype)
    view_index = integer(view_index, f"{at}.bufferView")
    data = doc.buffer_view(view_index, f"{at}.bufferView")
    view = doc.gltf.bufferViews[view_index]
    stride = integer(view.byteStride, f"bufferView {view_index}.byteStride", default=0)
    if stride and not element <= stride <= 252:
        raise GltfError(f"bufferView {view_index}.byteStride = {stride} must be in "
                        f"[{element}, 252] for {at}'s {element}-byte elements")
    stride = stride or element
    needed = offset + (count - 1) * stride + element
    if needed > len(data):
        raise GltfError(f"{at} ({count} elements of {element} bytes from byte {offset}, "
                        f"stride {stride}) runs past the end of bufferView {view_index} "
                        f"({len(data)} bytes)")
    out = np.ndarray((count, width), dtype, buffer=data, offset=offset,
                     strides=(stride, dtype.itemsize))
    return out.copy()


def _substitute(doc: Document, sparse: Any, at: str, values: np.ndarray) -> None:
    """``values`` with a sparse accessor's elements put in: ``sparse.count`` indices
    (strictly increasing, below the accessor's count) and as many tightly packed values."""
    count = integer(getattr(sparse, "count", None), f"{at}.count", low=1)
    if count > len(values):
        raise GltfError(f"{at}.count = {count} is more than the accessor's {len(values)} "
                        "elements")
    indices, where = getattr(sparse, "indices", None), f"{at}.indices"
    if indices is None or getattr(sparse, "values", None) is None:
        raise GltfError(f"{at} needs both indices and values")
    component = integer(indices.componentType, f"{where}.componentType")
    if component not in (5121, 5123, 5125):
        raise GltfError(f"{where}.componentType = {component} must be 5121, 5123 or 5125 "
                        "(an unsigned integer)")
    order = _packed(doc, indices, where, count, 1, COMPONENTS[component]).reshape(count)
    order = order.astype(np.int64)
    if (order >= len(values)).any() or (np.diff(order) <= 0).any():
        raise GltfError(f"{where} must increase strictly and stay below the accessor's "
                        f"{len(values)} elements")
    width, dtype = values.shape[1], values.dtype
    values[order] = _packed(doc, sparse.values, f"{at}.values", count, width, dtype)


def _packed(doc: Document, part: object, at: str, count: int, width: int,
            dtype: np.dtype) -> np.ndarray:
    """``count`` tightly packed elements from a sparse part's bufferView."""
    view = integer(getattr(part, "bufferView", None), f"{at}.bufferView")
    data = doc.buffer_view(view, f"{at}.bufferView")
    offset = integer(getattr(part, "byteOffset", None), f"{at}.byteOffset", default=0)
    size = count * width * dtype.itemsize
    if offset + size > len(data):
        raise GltfError(f"{at} ({count} elements from byte {offset}) runs past the end of "
                        f"bufferView {view} ({len(data)} bytes)")
    return np.frombuffer(data, dtype, count * width, offset).reshape(count, width).copy()
