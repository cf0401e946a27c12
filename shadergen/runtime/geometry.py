"""Per-vertex normals and tangents computed from triangles (numpy, float64 inside)."""

from __future__ import annotations

import numpy as np


def _normalize_rows(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=1, keepdims=True)
    # where: a vertex used by no triangle (or only degenerate ones) keeps a zero
    # vector, which the shaders' safeNormalize turns into "unlit" rather than NaN
    return np.where(length > 0.0, v / np.where(length > 0.0, length, 1.0), 0.0)


def smooth_normals(positions: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Area-weighted smooth normals: each vertex gets the sum of the cross products
    of its triangles' edges (each |e1 x e2| is twice the triangle's area), normalised."""
    p = positions.astype(np.float64)
    tri = indices.astype(np.int64)
    face = np.cross(p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]])
    acc = np.zeros_like(p)
    for corner in range(3):
        np.add.at(acc, tri[:, corner], face)
    return _normalize_rows(acc).astype(np.float32)


def tangents(positions: np.ndarray, normals: np.ndarray, texcoords: np.ndarray,
             indices: np.ndarray, along: int = 0) -> np.ndarray:
    """Unit tangents along +u (Lengyel's method): per triangle dP/du from the edge
    and texcoord differences, summed per vertex, made orthogonal to the normal
    (``along=1``: the same along +v, the bitangent direction)."""
    p = positions.astype(np.float64)
    uv = texcoords.astype(np.float64)
    n = normals.astype(np.float64)
    tri = indices.astype(np.int64)
    e1, e2 = p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]]
    d1, d2 = uv[tri[:, 1]] - uv[tri[:, 0]], uv[tri[:, 2]] - uv[tri[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    # where: a triangle with degenerate texcoords (det = 0) contributes nothing
    inv = np.where(det != 0.0, 1.0 / np.where(det != 0.0, det, 1.0), 0.0)
    if along == 0:
        face = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * inv[:, None]
    else:
        face = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * inv[:, None]
    acc = np.zeros_like(p)
    for corner in range(3):
        np.add.at(acc, tri[:, corner], face)
    acc -= n * np.sum(acc * n, axis=1, keepdims=True)  # Gram-Schmidt against N
    return _normalize_rows(acc).astype(np.float32)


def bitangents(positions: np.ndarray, normals: np.ndarray, texcoords: np.ndarray,
               indices: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """glTF's bitangents cross(N, T) * w, w the handedness of the texcoords at each vertex
    (the sign of cross(N, T) against dP/dv, summed as :func:`tangents` sums), as
    MikkTSpace's w says."""
    n = normals.astype(np.float64)
    b = np.cross(n, tangent.astype(np.float64))
    along_v = tangents(positions, normals, texcoords, indices, along=1).astype(np.float64)
    w = np.where(np.sum(b * along_v, axis=1, keepdims=True) < 0.0, -1.0, 1.0)
    return (b * w).astype(np.float32)
