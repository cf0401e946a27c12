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


# -- checks of a scene's numbers, at load (shadergen.scene_file) -------------------------

def check_camera_frame(position: Vec3, target: Vec3, up: Vec3, where: str) -> None:
    """A camera that sees something: look_at away from position, up not along the view
    (matV = look_at(position, look_at, up) would be NaN)."""
    e, t, u = (np.asarray(v, dtype=np.float64) for v in (position, target, up))
    with np.errstate(all="ignore"):
        forward = t - e
        length = float(np.linalg.norm(forward))
        scale = max(float(np.abs(e).max()), float(np.abs(t).max()), 1e-300)
        if not (np.isfinite(length) and length > 1e-12 * scale):
            raise UserError(f"{where}: position = {show(position)} is at look_at = "
                            f"{show(target)}: the camera looks nowhere; move one of them")
        up_length = float(np.linalg.norm(u))
        side = float(np.linalg.norm(np.cross(forward / length, u / up_length))) \
            if up_length > 0 else 0.0
    if not side > 1e-6:
        raise UserError(f"{where}: up = {show(up)} is parallel to the view direction "
                        f"(look_at - position = {show(forward.tolist())}): the camera's roll "
                        "is undefined; pick another up")


#: the largest far / near a frame resolves. Window depth at a distance d is
#: 1 - near (far - d) / (d (far - near)); the vertex shader's float32 z and the 24-bit depth
#: buffer both keep 24 bits, so where that gap falls to about 2^-24 a surface lands on the
#: far plane's depth, fails the depth test against the cleared 1.0 and is not drawn (a
#: black image: llvmpipe lost a sphere at 4 with near = 1e-7, far = 100, and a square at
#: 0.8 far with far / near = 2^22). At 2^20, a surface out to 0.8 far keeps at least 2^-22
#: (4 steps) from the far plane's depth; 0.1 to 100 is 1e3
MAX_DEPTH_RANGE = 2.0 ** 20


def check_depth_range(near: float, far: float, where: str) -> None:
    """Refuse a near plane so close that the depth buffer cannot tell far surfaces from the
    far plane (they would be lost: a black image)."""
    if far > near * MAX_DEPTH_RANGE:
        least = far / MAX_DEPTH_RANGE
        step = 10.0 ** (math.floor(math.log10(least)) - 2)
        least = math.ceil(least / step) * step  # 3 digits, rounded up: that near is accepted
        raise UserError(f"{where}: near = {near:g} is too small for far = {far:g}: the depth "
                        f"buffer (24 bits, like float32) holds far / near up to 2^20 "
                        f"({MAX_DEPTH_RANGE:.3g}); farther surfaces would be lost at the far "
                        f"plane's depth; raise near to {least:.3g} or more, or lower far")


def finite32(values: Any) -> bool:
    """Every number of ``values`` is finite once it is a float32, as the GPU reads it."""
    with np.errstate(all="ignore"):
        a = np.asarray(values, dtype=np.float64)
        return bool(np.all(np.isfinite(a)) and np.all(np.abs(a) <= FLOAT32_MAX))


def check_camera_space(camera: Any, lights: Any, objects: Any, where: str) -> None:
    """Refuse values each finite on its own whose camera-space transforms are not (a light
    at 3e38 seen from -3e38): the GPU would read inf, and draw NaN or black. ``camera`` is
    a scene_file.Camera, ``lights`` a LightSet, ``objects`` scene_file.SceneObjects."""
    with np.errstate(all="ignore"):
        mat_v = look_at(camera.position, camera.look_at, camera.up)
        mat_p = perspective(camera.fov, 1.0, camera.near, camera.far)
    if not finite32(mat_v):
        raise UserError(f"{where}: camera.position = {show(camera.position)} is too far "
                        "from the origin: matV is not finite in float32")
    if not finite32(mat_p[:2]):  # 1 / tan(fov / 2) and its share of the aspect
        raise UserError(f"{where}: camera.fov = {camera.fov:g} is too narrow: the projection "
                        "matP (1 / tan(fov / 2)) is not finite in float32")
    if not finite32(mat_p):
        raise UserError(f"{where}: camera.near = {camera.near:g}, far = {camera.far:g}: the "
                        "projection matP is not finite in float32")
    for i, item in enumerate(lights.lights):
        with np.errstate(all="ignore"):
            values = item.uniform_values(mat_v)
        for suffix, value in values.items():
            if not finite32(value):
                field = suffix[:1].lower() + suffix[1:]  # the uniform's suffix: Position
                given = ", ".join(f"{k} = {show(v)}" for k, v in item.params.items()
                                  if isinstance(v, tuple))
                raise UserError(f"{where}: lights[{i}]: the {item.kind} light's {field} in "
                                f"camera space is not finite in float32 ({given}); move it "
                                "or the camera closer")
    for i, obj in enumerate(objects):
        with np.errstate(all="ignore"):
            mat_vm = mat_v @ model_matrix(obj.translate, obj.rotate, obj.scale)
            try:
                mat_n = normal_matrix(mat_vm)
            except np.linalg.LinAlgError:
                mat_n = np.full((3, 3), np.inf)
        if not (finite32(mat_vm) and finite32(mat_n)):
            raise UserError(f"{where}: objects[{i}] ({show(obj.name)}): translate = "
                            f"{show(obj.translate)}, scale = {show(obj.scale)} give a "
                            "camera-space transform (matVM or matN) that is not finite in "
                            "float32; move it or the camera closer, or scale it less")


#: how far below float32's largest a clip coordinate stays: the clipper subtracts and
#: interpolates clip coordinates, which doubles them at most; 8 is 3 bits to spare
CLIP_HEADROOM = 8.0


def check_mesh_in_camera_space(mat_v: np.ndarray, mat_m: np.ndarray, positions: np.ndarray,
                               mat_p: np.ndarray, where: str) -> None:
    """The corners of a mesh's bounds stay finite in float32 through matVM and matP, as the
    vertex shader computes them, with CLIP_HEADROOM to spare for the clipper's differences:
    a vertex at 3e38 (finite on its own) seen from a camera at 5 became inf, and its
    triangles vanished (a black image); at 1e38 (clip x 2.4e38) llvmpipe lost part of a
    triangle, at 1e37 none."""
    low, high = np.min(positions, axis=0), np.max(positions, axis=0)
    corners = np.array([[x, y, z, 1.0] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])])
    with np.errstate(all="ignore"):
        camera_space = corners @ (mat_v @ mat_m).T
        clip = camera_space @ np.asarray(mat_p).T
    if not (finite32(camera_space * CLIP_HEADROOM) and finite32(clip * CLIP_HEADROOM)):
        extent = float(np.abs(positions).max())
        raise UserError(f"{where}: its mesh reaches {extent:g} from its origin, which in "
                        "camera space (matVM, then matP) passes float32's range (an eighth "
                        "of 3.4e38, for the clipper); scale it down, or move it or the camera")


def check_object_meshes(description: Any, meshes: Any) -> None:
    """Every object's mesh, placed and seen by the scene's camera, stays within float32
    (``description`` a scene_file.SceneDescription, ``meshes`` its meshes by the names its
    objects give); the UserError names the object."""
    camera = description.camera
    mat_v = look_at(camera.position, camera.look_at, camera.up)
    mat_p = perspective(camera.fov, 1.0, camera.near, camera.far)
    for i, obj in enumerate(description.objects):
        check_mesh_in_camera_space(mat_v, model_matrix(obj.translate, obj.rotate, obj.scale),
                                   meshes[obj.mesh].positions, mat_p,
                                   f"objects[{i}] ({obj.name}, mesh {obj.mesh})")
