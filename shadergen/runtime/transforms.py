"""4x4 matrices in row-major math (``M @ v``), float64, as the course writes them.

GL wants column-major: :func:`gl_bytes` writes ``M.T`` as float32, which is
what ``glUniformMatrix*`` with ``transpose = false`` reads.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import UserError, show
from ..params import FLOAT32_MAX

Vec3 = Sequence[float]


def translate(t: Vec3) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = t
    return m


def scale(s: Vec3) -> np.ndarray:
    return np.diag([float(s[0]), float(s[1]), float(s[2]), 1.0])


def rotate_xyz(degrees: Vec3) -> np.ndarray:
    """Rotation about x, then y, then z (degrees): Rz · Ry · Rx."""
    ax, ay, az = (math.radians(float(a)) for a in degrees)
    cx, sx, cy, sy, cz, sz = (math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay),
                              math.cos(az), math.sin(az))
    rx = np.array([[1, 0, 0, 0], [0, cx, -sx, 0], [0, sx, cx, 0], [0, 0, 0, 1]])
    ry = np.array([[cy, 0, sy, 0], [0, 1, 0, 0], [-sy, 0, cy, 0], [0, 0, 0, 1]])
    rz = np.array([[cz, -sz, 0, 0], [sz, cz, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    return rz @ ry @ rx


def model_matrix(translation: Vec3 = (0, 0, 0), rotation: Vec3 = (0, 0, 0),
                 scaling: Vec3 = (1, 1, 1)) -> np.ndarray:
    """matM = T · R · S: scale first, then rotate, then move."""
    return translate(translation) @ rotate_xyz(rotation) @ scale(scaling)


def look_at(eye: Vec3, target: Vec3, up: Vec3) -> np.ndarray:
    """matV: scene space to camera space, the camera at the origin looking down -z."""
    e, t, u = (vector3(v, f"look_at({name})") for v, name in
               ((eye, "eye"), (target, "target"), (up, "up")))
    with np.errstate(over="raise", invalid="raise"):
        try:
            return _look_at(e, t, u)
        except FloatingPointError:  # 1e308 - (-1e308): an overflow warning, then inf
            raise UserError(f"look_at: eye {show(e.tolist())} and target "
                            f"{show(t.tolist())} are too far apart for float64") from None


def vector3(value: object, where: str) -> np.ndarray:
    """Three finite numbers as float64, or a UserError naming ``where`` (a str was a numpy
    ValueError, two numbers a broadcast error)."""
    try:
        v = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise UserError(f"{where} = {show(value)} must be 3 numbers") from None
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise UserError(f"{where} = {show(value)} must be 3 finite numbers")
    return v


def _look_at(e: np.ndarray, t: np.ndarray, u: np.ndarray) -> np.ndarray:
    f = t - e
    length = np.linalg.norm(f)
    if not length > 0.0:  # 0 or NaN: normalising would make the whole matrix NaN
        raise UserError(f"camera position {show(e.tolist())} is at look_at "
                        f"{show(t.tolist())}: the camera looks nowhere")
    f /= length
    s = np.cross(f, u)
    side = np.linalg.norm(s)
    if not side > 1e-12 * np.linalg.norm(u):
        raise UserError(f"camera up {show(u.tolist())} is parallel to the view direction "
                        f"{show(f.tolist())}: the camera's roll is undefined")
    s /= side
    u2 = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u2, -f
    m[:3, 3] = -m[:3, :3] @ e
    return m


def perspective(fov_y_degrees: float, aspect: float, near: float, far: float) -> np.ndarray:
    """matP: the OpenGL perspective projection (gluPerspective)."""
    f = 1.0 / math.tan(math.radians(fov_y_degrees) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def normal_matrix(mat_vm: np.ndarray) -> np.ndarray:
    """matN: the inverse transpose of the upper-left 3x3 of matVM (course 4.2)."""
    return np.linalg.inv(np.asarray(mat_vm, dtype=np.float64)[:3, :3]).T


def gl_bytes(m: np.ndarray) -> bytes:
    """Column-major float32 bytes of a row-major matrix, for a mat3/mat4 uniform."""
    return np.ascontiguousarray(np.asarray(m, dtype=np.float64).T, dtype=np.float32).tobytes()


def finite32(values: Any) -> bool:
    """Every number of ``values`` is finite once it is a float32, as the GPU reads it."""
    with np.errstate(all="ignore"):
        a = np.asarray(values, dtype=np.float64)
        return bool(np.all(np.isfinite(a)) and np.all(np.abs(a) <= FLOAT32_MAX))
