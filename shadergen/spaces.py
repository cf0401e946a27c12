"""Scene space to camera space: how a point and a direction move with matV."""

from __future__ import annotations

from typing import Any

import numpy as np

from .params import PARAM_KINDS


def to_camera_point(view: np.ndarray | None, p: Any) -> tuple[float, float, float]:
    """matV · (p, 1): a scene-space point in camera space."""
    v = np.asarray(p, dtype=np.float64)
    if view is not None:
        v = (np.asarray(view, dtype=np.float64) @ np.append(v, 1.0))[:3]
    return (float(v[0]), float(v[1]), float(v[2]))


def to_camera(kind: str, view: np.ndarray | None, value: Any) -> Any:
    """A parameter's value in camera space by its kind's transform (PARAM_KINDS): a
    point, a direction or a vector moves with matV, a colour or a number stays as it is."""
    move = PARAM_KINDS[kind].transform
    if move == "point":
        return to_camera_point(view, value)
    if move == "direction":
        return to_camera_direction(view, value)
    if move == "vector":
        return to_camera_vector(view, value)
    return value


def to_camera_vector(view: np.ndarray | None, d: Any) -> tuple[float, float, float]:
    """matV · (d, 0): a scene-space vector (a length along a direction) in camera space."""
    v = np.asarray(d, dtype=np.float64)
    if view is not None:
        v = np.asarray(view, dtype=np.float64)[:3, :3] @ v
    return (float(v[0]), float(v[1]), float(v[2]))


def to_camera_direction(view: np.ndarray | None, d: Any) -> tuple[float, float, float]:
    """normalize(matV · (d, 0)): a scene-space direction in camera space, unit length."""
    v = np.asarray(d, dtype=np.float64)
    if view is not None:
        v = np.asarray(view, dtype=np.float64)[:3, :3] @ v
    v = v / np.linalg.norm(v)
    return (float(v[0]), float(v[1]), float(v[2]))
