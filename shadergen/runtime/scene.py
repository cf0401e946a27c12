"""A scene (course 4.2's Scene.onDrawFrame): objects with matM, a camera, lights.

Each frame the camera gives matV and a perspective matP; each object's
matVM = matV · matM; the lights are moved into camera space once, on the CPU
(``LightSet.uniform_values(matV)``), and handed to every object's material.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import moderngl
import numpy as np

from ..compose.forms import parse_form
from ..lightset import LightSet
from ..material import Material
from ..scene_file import Camera
from ..targets import DEFAULT_TARGET
from ..deferred import check_format, check_pipeline
from .binding import MaterialBinding
from .deferred import DeferredRenderer
from .mesh import Mesh
from .resources import Resources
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


class Scene:
    """Draws into whatever framebuffer is bound on ``ctx`` (a window's, or offscreen)."""

    def __init__(self, ctx: moderngl.Context, lights: LightSet, camera: Camera | None = None, *,
                 target: str = DEFAULT_TARGET, background: tuple[float, float, float] =
                 (0.0, 0.0, 0.0), resources: Resources | None = None,
                 folder: Path | None = None, light_loops: bool = False,
                 light_form: str = "auto", pipeline: str = "forward", gbuffer: str = "precise") -> None:
        self.ctx = ctx
        self.lights = lights
        self.camera = camera or Camera()
        self.target = target
        #: how every object's pair writes several lights of a kind (compose's light_form;
        #: ``light_loops``, the older spelling, is the form ``loops``)
        self.light_form = "loops" if light_loops else parse_form(light_form)
        self.light_loops = self.light_form == "loops"
        self.background = background
        self.resources = resources or Resources(ctx)
        self.folder = folder
        self.objects: list[SceneObject] = []
        #: "forward" (one pair per object) or "deferred" (a G-buffer, then the lights);
        #: ``gbuffer``: the deferred G-buffer's format, "precise" or "compact"
        self.pipeline = check_pipeline(pipeline)
        self.deferred = DeferredRenderer(self, check_format(gbuffer))

    @property
    def compilations(self) -> int:
        """Programs compiled so far: one per material structure × light set."""
        return self.resources.compilations

    def add(self, mesh: Mesh, material: Material, matM: np.ndarray | None = None,
            name: str = "") -> SceneObject:
        binding = MaterialBinding(self.resources, material, self.lights, target=self.target,
                                  folder=self.folder, light_form=self.light_form)
        obj = SceneObject(name or f"object{len(self.objects)}", mesh, binding,
                          np.eye(4) if matM is None else np.asarray(matM, dtype=np.float64))
        self.objects.append(obj)
        return obj

    def draw(self, aspect: float, clear: bool = True) -> None:
        """One frame: clear, then every object with this frame's matrices and lights."""
        if self.pipeline == "deferred":
            self.deferred.draw(aspect, clear)
            return
        if clear:
            self.ctx.clear(*self.background, 1.0, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST)
        mat_v = view_matrix(self.camera)
        mat_p = projection_matrix(self.camera, aspect)
        light_values = self.lights.uniform_values(mat_v)  # once per frame, on the CPU
        for obj in self.objects:
            obj.binding.set_lights(self.lights, light_values)
            obj.binding.draw(obj.mesh, mat_p, mat_v @ obj.matM)

    def release(self) -> None:
        """Free every GPU object this scene made: its meshes' buffers and vertex arrays,
        and its programs and textures (the numpy data stays)."""
        for mesh in {id(obj.mesh): obj.mesh for obj in self.objects}.values():
            mesh.release()
        self.deferred.release()
        self.resources.release()
