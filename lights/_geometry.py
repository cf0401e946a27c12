"""Scene-space to camera-space moves shared by the light declarations."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from shadergen.errors import UserError

INF = float("inf")


def to_camera_point(view: np.ndarray | None, p: Sequence[float]) -> tuple[float, float, float]:
    """matV · (p, 1): a light position in camera space."""
    v = np.asarray(p, dtype=np.float64)
    if view is not None:
        v = (np.asarray(view, dtype=np.float64) @ np.append(v, 1.0))[:3]
    return (float(v[0]), float(v[1]), float(v[2]))


def to_camera_direction(view: np.ndarray | None, d: Sequence[float]) -> tuple[float, float, float]:
    """normalize(matV · (d, 0)): a direction in camera space, unit length."""
    v = np.asarray(d, dtype=np.float64)
    if view is not None:
        v = np.asarray(view, dtype=np.float64)[:3, :3] @ v
    v = v / np.linalg.norm(v)
    return (float(v[0]), float(v[1]), float(v[2]))


def check_direction(owner: str, name: str, d: Sequence[float]) -> None:
    if float(np.dot(d, d)) == 0.0:
        raise UserError(f"{owner}.{name} = [0, 0, 0] has no direction")


def unit_or_zero(v: np.ndarray) -> np.ndarray:
    """Rows of ``v`` scaled to unit length in float64; a zero row stays zero (the
    value ``safeNormalize`` gives, and the limit the references use for it)."""
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def rows(value: Sequence[float], n: int) -> np.ndarray:
    """A vec3 parameter broadcast to ``n`` float64 rows."""
    return np.broadcast_to(np.asarray(value, dtype=np.float64), (n, 3))
