"""What a frame reads of a scene, in either pipeline: its placed objects, and the
camera's matV and matP (course 4.2: matVM = matV · matM for each object)."""

from __future__ import annotations

from dataclasses import dataclass, field

import moderngl
import numpy as np

from ..material import Material
from ..scene_file import Camera
from .binding import MaterialBinding
from .mesh import Mesh
from .transforms import look_at, perspective


def view_matrix(camera: Camera) -> np.ndarray:
    return look_at(camera.position, camera.look_at, camera.up)


def projection_matrix(camera: Camera, aspect: float) -> np.ndarray:
    return perspective(camera.fov, aspect, camera.near, camera.far)


@dataclass
class SceneObject:
    """A mesh placed by ``matM`` and drawn with a material."""

    name: str
    mesh: Mesh
    binding: MaterialBinding
    matM: np.ndarray = field(default_factory=lambda: np.eye(4))
    #: cull back faces (a glTF material that is not doubleSided); else both sides drawn
    cull_back: bool = False

    @property
    def material(self) -> Material:
        return self.binding.material

    @material.setter
    def material(self, material: Material) -> None:
        self.binding.material = material


def cull_faces(ctx: moderngl.Context, obj: SceneObject) -> None:
    """Back faces culled for an object that asks (a mirroring matM, a negative determinant,
    turns its winding: its front faces are then clockwise, glTF's rule); else none."""
    if not obj.cull_back:
        ctx.disable(moderngl.CULL_FACE)
        return
    ctx.enable(moderngl.CULL_FACE)
    ctx.cull_face = "back"
    ctx.front_face = "cw" if np.linalg.det(obj.matM[:3, :3]) < 0 else "ccw"
