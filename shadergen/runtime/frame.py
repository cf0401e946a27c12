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


def draw_order(objects: list[SceneObject], mat_v: np.ndarray) -> list[SceneObject]:
    """The objects in the order a frame draws them: the opaque and masked ones as given,
    then the blended ones (alpha mode "blend") back to front by the camera-space depth of
    their bounds' centre, as glTF asks of BLEND (and three.js sorts its transparent
    objects). Ties keep the order given."""
    blended = [o for o in objects if o.material.alpha_mode == "blend"]
    if not blended:
        return objects

    def depth(obj: SceneObject) -> float:
        low, high = obj.mesh.positions.min(axis=0), obj.mesh.positions.max(axis=0)
        centre = mat_v @ obj.matM @ np.append(0.5 * (low + high), 1.0)
        return float(centre[2])  # camera space looks down -z: the farthest is the least

    return [o for o in objects if o.material.alpha_mode != "blend"] + \
        sorted(blended, key=depth)


def blending(ctx: moderngl.Context, obj: SceneObject | None) -> None:
    """Blend state for one object: a blended one over what is drawn (SRC_ALPHA,
    ONE_MINUS_SRC_ALPHA, depth tested, not written); else (and for None, after the frame)
    none. Depth writes are the bound framebuffer's (moderngl's ctx.fbo, which a caller's
    own GL set-up may leave unset: then they stay as they are)."""
    blend = obj is not None and obj.material.alpha_mode == "blend"
    if blend:
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA,
                          moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)
    else:
        ctx.disable(moderngl.BLEND)
    if ctx.fbo is not None:
        ctx.fbo.depth_mask = not blend
