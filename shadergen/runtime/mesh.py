"""A mesh: vertex arrays in numpy, GPU buffers made lazily (course 4.1).

The course's Mesh creates a VBO only when a material's program asks for that
attribute, once, and keeps it (``getVertexBufferId()`` and friends). Here
:meth:`Mesh.buffer` is that cache, and :meth:`Mesh.vertex_array` caches one
vertex array per program, so the same mesh can be drawn with several
materials in one frame, which the course's design could not do.
"""

from __future__ import annotations

import moderngl
import numpy as np

from ..errors import UserError
from ..params import FLOAT32_MAX
from .geometry import bitangents as geometry_bitangents
from .geometry import smooth_normals, tangents

#: the attributes a program may declare, with their width (floats per vertex)
ATTRIBUTES: dict[str, int] = {"aPosition": 3, "aNormal": 3, "aTexcoord": 2, "aTexcoord1": 2,
                              "aColor": 3, "aTangent": 3, "aBitangent": 3}


class Mesh:
    """Triangles: ``positions`` (n, 3), ``indices`` (m, 3) and optional per-vertex
    ``normals`` (n, 3), ``texcoords`` (n, 2), ``texcoords1`` (n, 2: a second set, for maps
    that read it), ``colors`` (n, 3, linear RGB) and ``tangents`` (n, 3) with
    ``bitangents`` (n, 3). Missing normals are computed
    (area-weighted smooth); missing tangents are computed from texcoords when a program
    needs them, missing bitangents as cross(normal, tangent)."""

    def __init__(self, positions: np.ndarray, indices: np.ndarray, *,
                 normals: np.ndarray | None = None, texcoords: np.ndarray | None = None,
                 colors: np.ndarray | None = None, tangents: np.ndarray | None = None,
                 bitangents: np.ndarray | None = None, texcoords1: np.ndarray | None = None,
                 name: str = "mesh") -> None:
        self.name = name
        self.positions = _vertex_array(positions, 3, "positions", name)
        n = len(self.positions)
        if np.size(indices) % 3:
            raise UserError(f"mesh {name}: {np.size(indices)} indices is not a whole number "
                            "of triangles")
        self.indices = np.ascontiguousarray(indices, dtype=np.uint32).reshape(-1, 3)
        if len(self.indices) and int(self.indices.max()) >= n:
            raise UserError(f"mesh {name}: index {int(self.indices.max())} is past its "
                            f"{n} vertices")
        self.normals = (smooth_normals(self.positions, self.indices) if normals is None
                        else _vertex_array(normals, 3, "normals", name, n))
        self.texcoords = None if texcoords is None else _vertex_array(texcoords, 2, "texcoords",
                                                                      name, n)
        self.texcoords1 = None if texcoords1 is None else _vertex_array(
            texcoords1, 2, "texcoords1", name, n)
        self.colors = None if colors is None else _vertex_array(colors, 3, "colors", name, n)
        self._tangents = None if tangents is None else _vertex_array(tangents, 3, "tangents",
                                                                     name, n)
        self._tangents_given = tangents is not None
        self._bitangents = None if bitangents is None else _vertex_array(
            bitangents, 3, "bitangents", name, n)
        if len(self.indices) and not has_area(self.positions, self.indices):
            raise UserError(f"mesh {name}: all its {len(self.indices)} triangles have zero "
                            "area (their corners on a line or a point): nothing to draw")
        self._ctx: moderngl.Context | None = None
        self._buffers: dict[str, moderngl.Buffer] = {}
        self._index_buffer: moderngl.Buffer | None = None
        self._vertex_arrays: dict[moderngl.Program, moderngl.VertexArray] = {}

    @property
    def vertex_count(self) -> int:
        return len(self.positions)

    @property
    def triangle_count(self) -> int:
        return len(self.indices)

    @property
    def given_tangents(self) -> bool:
        """Tangents were given (glTF's TANGENT), not computed from the texcoords."""
        return self._tangents_given

    @property
    def tangents(self) -> np.ndarray:
        """Per-vertex tangents (along +u), computed from the texcoords on first use."""
        if self._tangents is None:
            if self.texcoords is None:
                raise UserError(f"mesh {self.name} has no texture coordinates: a material "
                                "that needs tangents cannot be drawn with it")
            self._tangents = tangents(self.positions, self.normals, self.texcoords,
                                      self.indices)
        return self._tangents

    @property
    def bitangents(self) -> np.ndarray:
        """Per-vertex bitangents: as given (glTF's cross(normal, tangent) * tangent.w), else
        cross(normal, tangent) turned along +v (geometry.bitangents)."""
        if self._bitangents is None:
            tangent = self.tangents  # computed first where not given (needs texcoords)
            assert self.texcoords is not None
            self._bitangents = geometry_bitangents(self.positions, self.normals,
                                                   self.texcoords, self.indices, tangent)
        return self._bitangents

    def attribute_data(self, name: str) -> np.ndarray:
        """The numpy array behind attribute ``name`` (``aNormal`` ...)."""
        if name == "aPosition":
            return self.positions
        if name == "aNormal":
            return self.normals
        if name == "aTangent":
            return self.tangents
        if name == "aBitangent":
            return self.bitangents
        data = {"aTexcoord": self.texcoords, "aTexcoord1": self.texcoords1,
                "aColor": self.colors}.get(name)
        if data is None:
            what = {"aTexcoord": "texture coordinates",
                    "aTexcoord1": "second texture coordinates (texcoords1)",
                    "aColor": "vertex colours"}.get(name)
            if what is None:
                raise UserError(f"mesh {self.name}: no attribute '{name}'; known: "
                                f"{', '.join(ATTRIBUTES)}")
            raise UserError(f"mesh {self.name} has no {what}, which the material needs")
        return data

    # -- GPU side: created on demand, once --------------------------------------------

    def _check_context(self, ctx: moderngl.Context) -> None:
        if self._ctx is None:
            self._ctx = ctx
        elif self._ctx is not ctx:
            raise ValueError(f"mesh {self.name} already has buffers in another GL context")

    def buffer(self, ctx: moderngl.Context, name: str) -> moderngl.Buffer:
        """The vertex buffer of attribute ``name``: made on first request, then reused."""
        self._check_context(ctx)
        buf = self._buffers.get(name)
        if buf is None:
            buf = ctx.buffer(self.attribute_data(name).tobytes())
            self._buffers[name] = buf
        return buf

    def index_buffer(self, ctx: moderngl.Context) -> moderngl.Buffer:
        self._check_context(ctx)
        if self._index_buffer is None:
            self._index_buffer = ctx.buffer(self.indices.tobytes())
        return self._index_buffer

    @property
    def buffers_created(self) -> frozenset[str]:
        """Names of the attributes that have a GPU buffer so far."""
        return frozenset(self._buffers)

    @property
    def vertex_array_count(self) -> int:
        return len(self._vertex_arrays)

    def vertex_array(self, program: moderngl.Program) -> moderngl.VertexArray:
        """The vertex array binding this mesh's buffers to ``program``'s attributes,
        cached per program: only the attributes the program has get a buffer."""
        vao = self._vertex_arrays.get(program)
        if vao is None:
            ctx = program.ctx
            content = [(self.buffer(ctx, name), f"{width}f", name)
                       for name, width in ATTRIBUTES.items() if name in program]
            vao = ctx.vertex_array(program, content, self.index_buffer(ctx), index_element_size=4)
            self._vertex_arrays[program] = vao
        return vao

    def release(self) -> None:
        """Free the GPU objects (the numpy arrays stay; buffers are made again on demand)."""
        for vao in self._vertex_arrays.values():
            vao.release()
        for buf in self._buffers.values():
            buf.release()
        if self._index_buffer is not None:
            self._index_buffer.release()
        self._vertex_arrays.clear()
        self._buffers.clear()
        self._index_buffer = None
        self._ctx = None


def _vertex_array(data: np.ndarray, width: int, what: str, mesh: str,
                  count: int | None = None) -> np.ndarray:
    wide = np.asarray(data, dtype=np.float64)
    if wide.ndim != 2 or wide.shape[1] != width:
        raise UserError(f"mesh {mesh}: {what} must be an array of shape (n, {width}), "
                        f"got {wide.shape}")
    if count is not None and len(wide) != count:
        raise UserError(f"mesh {mesh}: {len(wide)} {what} for {count} vertices")
    if not np.isfinite(wide).all():
        raise UserError(f"mesh {mesh}: {what} contain NaN or infinite values")
    largest = float(np.abs(wide).max(initial=0.0))
    if largest > FLOAT32_MAX:  # the buffer is float32: it would hold inf
        raise UserError(f"mesh {mesh}: {what} reach {largest:g}, past float32's largest "
                        f"({FLOAT32_MAX:.3g})")
    return np.ascontiguousarray(wide, dtype=np.float32)


def has_area(positions: np.ndarray, triangles: np.ndarray) -> bool:
    """Some triangle has a non-zero area: its corners are not on one line. Each triangle's
    edges are scaled by their largest component first (exact in float64 for float32
    positions), so a tiny but real triangle is not taken for a point."""
    p = np.asarray(positions, dtype=np.float64)[np.asarray(triangles)]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    scale = np.maximum(np.abs(e1).max(axis=1), np.abs(e2).max(axis=1))
    real = scale > 0.0
    if not real.any():
        return False
    e1, e2 = e1[real] / scale[real, None], e2[real] / scale[real, None]
    return bool(np.any(np.cross(e1, e2) != 0.0))
