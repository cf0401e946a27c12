"""What a frame reads of a scene, in either pipeline: its placed objects, and the
camera's matV and matP (course 4.2: matVM = matV · matM for each object)."""

from __future__ import annotations

from dataclasses import dataclass, field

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

    @property
    def material(self) -> Material:
        return self.binding.material

    @material.setter
    def material(self, material: Material) -> None:
        self.binding.material = material
