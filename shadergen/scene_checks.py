"""The checks of a scene's numbers, at load (``scene_file``) and once its meshes are read
(the runtime's and the web page's): a camera that sees something, a depth range the depth
buffer resolves, and camera-space values that stay finite in float32 on the GPU.

The scene's own types live in ``scene_file``, which calls these; the checks read them
through the Protocols below, so that this module imports nothing above it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from .errors import UserError, show
from .lightset import LightSet
from .runtime.transforms import finite32, look_at, model_matrix, normal_matrix, perspective

Vec3 = tuple[float, float, float]


class SceneCamera(Protocol):
    """A scene's camera (scene_file.Camera), as its checks read it."""

    @property
    def position(self) -> Vec3: ...
    @property
    def look_at(self) -> Vec3: ...
    @property
    def up(self) -> Vec3: ...
    @property
    def fov(self) -> float: ...
    @property
    def near(self) -> float: ...
    @property
    def far(self) -> float: ...


class PlacedObject(Protocol):
    """An object of a scene file (scene_file.SceneObject): its name, mesh and transform."""

    @property
    def name(self) -> str: ...
    @property
    def mesh(self) -> str: ...
    @property
    def translate(self) -> Vec3: ...
    @property
    def rotate(self) -> Vec3: ...
    @property
    def scale(self) -> Vec3: ...
    @property
    def matrix(self) -> np.ndarray | None: ...


def object_matrix(obj: PlacedObject) -> np.ndarray:
    """The object's matM: its matrix, else T R S."""
    return obj.matrix if obj.matrix is not None else \
        model_matrix(obj.translate, obj.rotate, obj.scale)


class PlacedScene(Protocol):
    """A scene description (scene_file.SceneDescription): its camera and objects."""

    @property
    def camera(self) -> SceneCamera: ...
    @property
    def objects(self) -> Sequence[PlacedObject]: ...


class MeshPositions(Protocol):
    """A mesh (runtime.mesh.Mesh): its vertex positions, (n, 3)."""

    @property
    def positions(self) -> np.ndarray: ...


def check_camera_frame(position: Sequence[float], target: Sequence[float],
                       up: Sequence[float], where: str) -> None:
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


def check_camera_space(camera: SceneCamera, lights: LightSet,
                       objects: Sequence[PlacedObject], where: str) -> None:
    """Refuse values each finite on its own whose camera-space transforms are not (a light
    at 3e38 seen from -3e38): the GPU would read inf, and draw NaN or black."""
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
        with np.errstate(all="ignore"):  # the module's values, unchecked: told here per file
            values = item.module.uniform_values(item.params, mat_v)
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
            mat_vm = mat_v @ object_matrix(obj)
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


def check_object_meshes(description: PlacedScene, meshes: Mapping[str, MeshPositions]
                        ) -> None:
    """Every object's mesh, placed and seen by the scene's camera, stays within float32
    (``meshes``: the description's meshes by the names its objects give); the UserError
    names the object."""
    camera = description.camera
    mat_v = look_at(camera.position, camera.look_at, camera.up)
    mat_p = perspective(camera.fov, 1.0, camera.near, camera.far)
    for i, obj in enumerate(description.objects):
        check_mesh_in_camera_space(mat_v, object_matrix(obj),
                                   meshes[obj.mesh].positions, mat_p,
                                   f"objects[{i}] ({obj.name}, mesh {obj.mesh})")
