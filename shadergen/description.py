"""What a scene is, whatever file it came from: the camera, the objects (a mesh, a
material, a transform), the lights, and the meshes and images held in memory (a glTF
file's). scene_file reads them from TOML, gltf_scene from glTF."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import UserError
from .lightset import LightSet
from .material import Material
from .output import Output
from .params import Param
from .scene_checks import check_camera_frame, check_depth_range


@dataclass(frozen=True)
class Camera:
    position: tuple[float, float, float] = (0.0, 0.0, 5.0)
    look_at: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov: float = 45.0
    near: float = 0.1
    far: float = 100.0

    def __post_init__(self) -> None:
        """The checks of a scene file's [camera], for the runtime API's cameras too (a
        UserError naming the field): a near plane past the depth buffer, or a camera at
        its look-at point, drew a black image through Scene(camera=Camera(...))."""
        values = {p.name: p.check("camera", getattr(self, p.name)) for p in CAMERA_PARAMS}
        if values["near"] >= values["far"]:
            raise UserError(f"camera.near ({values['near']:g}) must be < far "
                            f"({values['far']:g})")
        check_depth_range(values["near"], values["far"], "camera")  # type: ignore[arg-type]
        check_camera_frame(values["position"], values["look_at"], values["up"],  # type: ignore[arg-type]
                           "camera")
        for name, value in values.items():  # floats and tuples of floats, as checked
            object.__setattr__(self, name, value)


CAMERA_PARAMS = (
    Param("position", "vec3", Camera.position, -math.inf, math.inf, "eye position"),
    Param("look_at", "vec3", Camera.look_at, -math.inf, math.inf, "point looked at"),
    Param("up", "vec3", Camera.up, -math.inf, math.inf, "up direction"),
    Param("fov", "float", Camera.fov, 0.0, 179.0, "vertical field of view", "°", open_low=True),
    Param("near", "float", Camera.near, 0.0, math.inf, "near plane", open_low=True),
    Param("far", "float", Camera.far, 0.0, math.inf, "far plane", open_low=True),
)

@dataclass(frozen=True)
class SceneObject:
    name: str
    #: a primitive name, a file path (resolved against the scene's folder), or the name of
    #: one of the description's ``meshes``
    mesh: str
    translate: tuple[float, float, float]
    rotate: tuple[float, float, float]
    scale: tuple[float, float, float]
    material: Material
    #: matM (4, 4), row-major, in place of translate, rotate and scale (a glTF node's
    #: world matrix, which may shear); None: T R S
    matrix: np.ndarray | None = field(default=None, compare=False)
    #: back faces are drawn (True, a scene file's objects) or culled (a glTF material that
    #: is not doubleSided)
    double_sided: bool = True


@dataclass(frozen=True)
class MeshArrays:
    """A mesh held in memory (a glTF primitive), by name in SceneDescription.meshes:
    ``indices`` (m, 3), and the optional vertex streams of runtime.mesh.Mesh."""

    positions: np.ndarray
    indices: np.ndarray
    normals: np.ndarray | None = None
    texcoords: np.ndarray | None = None
    colors: np.ndarray | None = None  # linear RGB
    tangents: np.ndarray | None = None  # (n, 3)
    bitangents: np.ndarray | None = None  # (n, 3), glTF's cross(normal, tangent) * w
    texcoords1: np.ndarray | None = None  # (n, 2), the maps' second set (or transform)


@dataclass(frozen=True)
class SceneDescription:
    name: str
    target: str
    camera: Camera
    lights: LightSet
    objects: tuple[SceneObject, ...]
    folder: Path = field(default_factory=Path.cwd)
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)
    #: how several lights of a kind are written (compose's light_form)
    light_form: str = "auto"
    #: the scene's [output] stage (docs/output.md); None: linear unclamped radiance
    output: Output | None = None
    #: meshes and images held in memory (a glTF file's), by the names objects and
    #: materials give (``SceneObject.mesh``, ``Material.texture``); images RGBA8 (h, w, 4)
    #: with row 0 at the top, as an image file's
    meshes: Mapping[str, MeshArrays] = field(default_factory=dict)
    images: Mapping[str, np.ndarray] = field(default_factory=dict, compare=False)
    #: what the file holds that the scene leaves out or changes, one line each
    notes: tuple[str, ...] = ()
