"""A scene (course 4.2's Scene.onDrawFrame): objects with matM, a camera, lights.

Each frame the camera gives matV and a perspective matP; each object's
matVM = matV · matM; the lights are moved into camera space once, on the CPU
(``LightSet.uniform_values(matV)``), and handed to every object's material.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import moderngl
import numpy as np

from ..compose.forms import parse_form
from ..lightset import LightSet
from ..material import Material, check_material_argument
from ..errors import UserError, show
from ..scene_file import BACKGROUND, Camera
from ..output import Output, check_output
from ..targets import DEFAULT_TARGET, get_target
from ..deferred import check_format, check_pipeline
from .binding import MaterialBinding
from .deferred import DeferredRenderer
from .frame import (SceneObject, blending, cull_faces, draw_order, projection_matrix,
                    view_matrix)
from .mesh import Mesh
from .output import display_background
from .resources import Resources
from .transforms import finite32, normal_matrix

__all__ = ["MIN_ASPECT", "Scene", "SceneObject", "projection_matrix", "view_matrix"]


#: the narrowest frame Scene.draw takes (a 16384 x 1 frame is 1.6e4): 1e-300 overflowed
#: the projection matrix
MIN_ASPECT = 1e-6


class Scene:
    """Draws into whatever framebuffer is bound on ``ctx`` (a window's, or offscreen)."""

    def __init__(self, ctx: moderngl.Context, lights: LightSet, camera: Camera | None = None, *,
                 target: str = DEFAULT_TARGET, background: tuple[float, float, float] =
                 (0.0, 0.0, 0.0), resources: Resources | None = None,
                 folder: Path | None = None, light_loops: bool = False,
                 light_form: str = "auto", pipeline: str = "forward", gbuffer: str = "precise",
                 output: Output | None = None) -> None:
        self.ctx = ctx
        #: the output stage of every pair for the screen, and of the deferred copy
        #: (docs/output.md); None: linear unclamped radiance, as before stages existed
        self._output = check_output(output, "Scene(output)")
        self.lights = _light_set(lights)
        if camera is not None and not isinstance(camera, Camera):
            raise UserError(f"Scene(camera) = {show(camera)} must be a Camera, not a "
                            f"{type(camera).__name__}")
        self.camera = camera or Camera()
        self.target = get_target(target).name  # a UserError for an unknown one
        #: how every object's pair writes several lights of a kind (compose's light_form;
        #: ``light_loops``, the older spelling, is the form ``loops``)
        self.light_form = "loops" if light_loops else parse_form(light_form)
        self.light_loops = self.light_form == "loops"
        self.background = BACKGROUND.check("Scene", background)
        self.resources = resources or Resources(ctx)
        self.folder = folder
        self.objects: list[SceneObject] = []
        #: "forward" (one pair per object) or "deferred" (a G-buffer, then the lights);
        #: ``gbuffer``: the deferred G-buffer's format, "precise" or "compact"
        self.pipeline = check_pipeline(pipeline)
        self.deferred = DeferredRenderer(self, check_format(gbuffer))

    @property
    def camera(self) -> Camera:
        return self._camera

    @camera.setter
    def camera(self, camera: Camera) -> None:
        if not isinstance(camera, Camera):  # a dict was an AttributeError at the draw
            raise UserError(f"Scene.camera = {show(camera)} must be a Camera, not a "
                            f"{type(camera).__name__}")
        self._camera = camera

    @property
    def background(self) -> tuple[float, float, float]:
        return self._background

    @background.setter
    def background(self, colour: object) -> None:
        """Checked like the constructor's: (nan, nan, nan) cleared the frame to NaN."""
        self._background = BACKGROUND.check("Scene.background", colour)

    @property
    def lights(self) -> LightSet:
        return self._lights

    @lights.setter
    def lights(self, lights: LightSet) -> None:
        """Another light set: a new structure compiles new programs at the next draw."""
        self._lights = _light_set(lights)  # a str was an AttributeError at the draw

    @property
    def output(self) -> Output | None:
        return self._output

    @output.setter
    def output(self, output: Output | None) -> None:
        """Another stage for every object: a new exposure writes a uniform at the next
        draw, a new tone map or encoding compiles its programs then."""
        self._output = check_output(output, "Scene.output")
        for obj in self.objects:
            obj.binding.output = self._output

    @property
    def exposure(self) -> float:
        return self._output.exposure if self._output is not None else 1.0

    @exposure.setter
    def exposure(self, value: float) -> None:
        """The stage's exposure alone (a uniform); a scene with no stage gets one
        (tone map none, linear), which compiles its programs once."""
        base = self._output or Output()
        self.output = Output(base.tone_map, base.encoding, value)

    @property
    def compilations(self) -> int:
        """Programs compiled so far: one per material structure × light set."""
        return self.resources.compilations

    def add(self, mesh: Mesh, material: Material, matM: np.ndarray | None = None,
            name: str = "", cull_back: bool = False) -> SceneObject:
        """``cull_back``: draw front faces only (counter-clockwise ones, clockwise where
        matM mirrors: glTF's rule for a negative determinant)."""
        if not isinstance(mesh, Mesh):
            raise UserError(f"Scene.add(mesh) = {show(mesh)} must be a Mesh, not a "
                            f"{type(mesh).__name__}")
        model = np.eye(4) if matM is None else _model_matrix(matM)
        check_material_argument(material, "material")
        if material.tangent_frame and "normal" in material.second_texcoords \
                and not mesh.given_tangents:
            # the tangents a mesh computes follow its first texcoord set
            raise UserError(f"mesh {mesh.name}: its normal map reads texcoords1 in the mesh's "
                            "tangent frame, and the mesh has no tangents: give "
                            "Mesh(..., tangents=...), or tangent_frame=False")
        binding = MaterialBinding(self.resources, material, self.lights, target=self.target,
                                  folder=self.folder, light_form=self.light_form,
                                  output=self._output)
        if not isinstance(cull_back, bool):
            raise UserError(f"Scene.add(cull_back) = {show(cull_back)} must be True or False")
        obj = SceneObject(name or f"object{len(self.objects)}", mesh, binding, model, cull_back)
        self.objects.append(obj)
        return obj

    def draw(self, aspect: float, clear: bool = True) -> None:
        """One frame: clear, then every object with this frame's matrices and lights."""
        if isinstance(aspect, bool) or not isinstance(aspect, (int, float, np.number)) \
                or not MIN_ASPECT <= float(aspect) <= 1.0 / MIN_ASPECT:
            raise UserError(f"Scene.draw(aspect) = {show(aspect)} must be a width / height "
                            f"ratio from {MIN_ASPECT:g} to {1 / MIN_ASPECT:g}")
        if self.pipeline == "deferred":
            self.deferred.draw(aspect, clear)
            return
        if clear:
            self.ctx.clear(*display_background(self), 1.0, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST)
        mat_v = view_matrix(self.camera)
        mat_p = projection_matrix(self.camera, aspect)
        light_values = self.lights.uniform_values(mat_v)  # once per frame, on the CPU
        # blend state is touched only in a frame that blends (a caller's GL state stays)
        blends = any(obj.material.alpha_mode == "blend" for obj in self.objects)
        for obj in draw_order(self.objects, mat_v):
            cull_faces(self.ctx, obj)
            if blends:
                blending(self.ctx, obj)
            obj.binding.set_lights(self.lights, light_values)
            obj.binding.draw(obj.mesh, mat_p, mat_v @ obj.matM)
        self.ctx.disable(moderngl.CULL_FACE)
        if blends:
            blending(self.ctx, None)

    def release(self) -> None:
        """Free every GPU object this scene made: its meshes' buffers and vertex arrays,
        and its programs and textures (the numpy data stays)."""
        for mesh in {id(obj.mesh): obj.mesh for obj in self.objects}.values():
            mesh.release()
        self.deferred.release()
        self.resources.release()


def _light_set(lights: object) -> LightSet:
    """A Scene's lights: a LightSet, or a list of light(...) values (they need positions
    and colours: counts such as {'spot': 2} are compose()'s)."""
    if isinstance(lights, LightSet):
        return lights
    if isinstance(lights, (str, bytes, Mapping)) or not isinstance(lights, Iterable):
        raise UserError(f"Scene(lights) = {show(lights)} must be a LightSet or a list of "
                        f"light(...) values, not a {type(lights).__name__}")
    return LightSet(tuple(lights))  # type: ignore[arg-type]


def _model_matrix(matM: object) -> np.ndarray:
    """matM as a 4x4 float64 matrix whose float32 values and normal matrix are finite: NaN
    or 1e39 drew a black image, and a 3x3 or a singular matrix failed in numpy."""
    if np.iscomplexobj(matM):  # numpy dropped the imaginary part with a warning
        raise UserError(f"Scene.add(matM) = {show(matM)} must be real numbers, not complex")
    try:
        m = np.asarray(matM, dtype=np.float64)
    except (TypeError, ValueError):
        raise UserError(f"Scene.add(matM) = {show(matM)} must be a 4x4 matrix of "
                        "numbers") from None
    if m.shape != (4, 4):
        raise UserError(f"Scene.add(matM) must be a 4x4 matrix, not of shape {m.shape}")
    if not finite32(m):
        raise UserError(f"Scene.add(matM) = {show(m.tolist())} must be finite in float32")
    if not np.array_equal(m[3], (0.0, 0.0, 0.0, 1.0)):  # w = 0 put every vertex at infinity
        raise UserError(f"Scene.add(matM): its last row {show(m[3].tolist())} must be "
                        "(0, 0, 0, 1): a model matrix moves, turns and scales (it is affine)")
    with np.errstate(all="ignore"):
        try:
            normal = normal_matrix(m)
        except np.linalg.LinAlgError:
            normal = np.full((3, 3), np.inf)
    if not finite32(normal):
        raise UserError(f"Scene.add(matM) = {show(m.tolist())}: its 3x3 part has no "
                        "inverse (a zero scale), so normals have no direction")
    return m
