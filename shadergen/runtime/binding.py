"""The course's Material role: a composed program, its uniforms, its texture.

``select(mesh, matP, matVM)`` makes the material current: it fetches the
program from the shared cache, writes the matrices, material values and texture
(:func:`bind_object`, which the deferred pipeline's geometry pass uses too) and the
lights' camera-space values, and asks the mesh for the vertex array that links the
buffers this program reads. ``deselect()`` undoes
it. With moderngl a draw names its program and vertex array, so "current" is
the binding's state: selecting twice without deselecting is refused.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import moderngl
import numpy as np

from ..material import check_material_argument
from ..compose import ShaderPair, compose
from ..compose.forms import parse_form
from ..errors import UserError
from ..lightset import LightSet
from ..maps import MAPS, Sampling
from ..material import Material
from ..output import Output, check_output
from ..targets import DEFAULT_TARGET
from .mesh import Mesh
from .output import write_exposure
from .resources import Resources
from .transforms import gl_bytes, normal_matrix

TEXTURE_UNIT = 0  # uKdMap reads unit 0 (the manifest says so)
#: the sampler uniforms a pair may declare, in the order of its textures: each reads the
#: unit of its place among those it declares (compose/interface.py's rule)
SAMPLERS = ("uKdMap", *(m.uniform for m in MAPS.values()))


class MaterialBinding:
    """One material under one light set, drawn through ``resources``' programs."""

    def __init__(self, resources: Resources, material: Material, lights: LightSet, *,
                 target: str = DEFAULT_TARGET, folder: Path | None = None,
                 light_loops: bool = False, light_form: str = "auto",
                 output: Output | None = None) -> None:
        self.resources = resources
        #: the output stage (docs/output.md); None: linear unclamped radiance
        self._output = check_output(output)
        self.target = target
        #: compose(..., light_form=): how several lights of a kind are written
        #: (``light_loops``, the older spelling, is the form ``loops``)
        self.light_form = "loops" if light_loops else parse_form(light_form)
        #: where a relative texture path is looked for (a scene file's folder)
        self.folder = folder
        self._material = material
        self._lights = lights
        # until a scene calls set_lights: the scene-space values, as if matV were identity
        self._light_values: Mapping[str, list[Any]] = lights.uniform_values(None)
        self._pair: ShaderPair | None = None
        self._selected: Mesh | None = None

    # -- what is drawn ----------------------------------------------------------------

    @property
    def material(self) -> Material:
        return self._material

    @material.setter
    def material(self, material: Material) -> None:
        """A new material; the program changes only if its structure does."""
        check_material_argument(material, "material")  # a str was an AttributeError
        if material.structure != self._material.structure:
            self._pair = None
        self._material = material

    @property
    def lights(self) -> LightSet:
        return self._lights

    def set_lights(self, lights: LightSet, values: Mapping[str, list[Any]]) -> None:
        """This frame's lights and their uniform values already in camera space
        (``lights.uniform_values(matV)``, computed once per frame by the scene)."""
        if lights.counts != self._lights.counts:
            self._pair = None
        self._lights = lights
        self._light_values = values

    @property
    def output(self) -> Output | None:
        return self._output

    @output.setter
    def output(self, output: Output | None) -> None:
        """Another stage: a new tone map or encoding is a new program, a new exposure
        only a uniform."""
        output = check_output(output)
        if (output and output.form) != (self._output and self._output.form):
            self._pair = None
        self._output = output

    @property
    def pair(self) -> ShaderPair:
        if self._pair is None:
            self._pair = compose(self._material, self._lights, self.target,
                                 light_form=self.light_form, output=self._output)
        return self._pair

    @property
    def program(self) -> moderngl.Program:
        return self.resources.program(self.pair)

    # -- the course's select / deselect -----------------------------------------------

    def select(self, mesh: Mesh, matP: np.ndarray, matVM: np.ndarray) -> moderngl.VertexArray:
        """Make this material current for ``mesh``; returns the vertex array to draw."""
        if self._selected is not None:
            raise RuntimeError(f"material already selected for mesh {self._selected.name}: "
                               "call deselect() first")
        prog = self.program
        bind_object(prog, self._material, matP, matVM, self.resources, self.folder)
        write_uniforms(prog, self._light_values)
        write_exposure(prog, self._output)
        vao = mesh.vertex_array(prog)
        self._selected = mesh
        return vao

    def draw(self, mesh: Mesh, matP: np.ndarray, matVM: np.ndarray) -> None:
        """The course's ``onDraw``: select this material for ``mesh``, draw its
        triangles, deselect. The mesh knows nothing of materials."""
        vao = self.select(mesh, matP, matVM)
        try:
            vao.render(moderngl.TRIANGLES)
        finally:
            self.deselect()

    def deselect(self) -> None:
        """Undo :meth:`select` (moderngl leaves no program or buffer bound between draws)."""
        self._selected = None


def write_uniform(prog: moderngl.Program, name: str, data: bytes) -> None:
    """Write ``data`` into the uniform ``name`` of ``prog`` (a TypeError when the program's
    member of that name is an attribute or a block)."""
    member = prog[name]
    if not isinstance(member, moderngl.Uniform):  # an attribute or block of that name
        raise TypeError(f"{name} is a {type(member).__name__} of the program, not a uniform")
    member.write(data)


def write_uniforms(prog: moderngl.Program, values: Mapping[str, Any]) -> None:
    """Write each value the program has, as float32; a program declares only what it uses."""
    for name, value in values.items():
        if name in prog:
            write_uniform(prog, name, np.asarray(value, dtype=np.float32).tobytes())


def write_sampler(prog: moderngl.Program, name: str, unit: int) -> None:
    """Point the sampler uniform ``name`` at texture unit ``unit``."""
    write_uniform(prog, name, np.int32(unit).tobytes())


def bind_object(prog: moderngl.Program, material: Material, mat_p: np.ndarray,
                mat_vm: np.ndarray, resources: Resources, folder: Path | None) -> None:
    """What drawing one object writes, in either pipeline (a forward pair, or a deferred
    geometry program): matP, matVM, matN where the program reads it, the material's
    values, and its Kd image and maps' images where the program samples them (Kd's on
    TEXTURE_UNIT, the maps' on the next units, in SAMPLERS' order)."""
    write_uniform(prog, "uMatP", gl_bytes(mat_p))
    write_uniform(prog, "uMatVM", gl_bytes(mat_vm))
    if "uMatN" in prog:
        write_uniform(prog, "uMatN", gl_bytes(normal_matrix(mat_vm)))
    write_uniforms(prog, material.uniform_values())
    for unit, name in enumerate(n for n in SAMPLERS if n in prog):
        write_sampler(prog, name, unit)
        material_texture(material, resources, folder, name).use(unit)


def material_texture(material: Material, resources: Resources, folder: Path | None,
                     sampler: str = "uKdMap") -> moderngl.Texture:
    """The image ``material`` gives the sampler (Kd's texture, or a map's), a relative path
    looked for in ``folder`` (a scene file's), loaded once through ``resources``: sRGB
    decoded by the sampler for colours, as stored for the data maps."""
    kind = next((m for m in MAPS.values() if m.uniform == sampler), None)
    path = material.texture if kind is None else material.maps.get(kind.name)
    sampling = material.sampling.get("texture" if kind is None else f"{kind.name}_map",
                                     Sampling())
    if path is None:  # a sampler with no image: a bug of the caller
        if kind is not None:
            raise UserError(f"the material's structure has a {kind.name} map but it names no "
                            f"image: give material(..., maps={{{kind.name!r}: PATH}})")
        raise UserError(f"the material reads Kd from a texture (kd_source = "
                        f"'{material.kd_source}') but names "
                        "no image: give material(..., texture=PATH)")
    p = Path(path)
    if not p.is_absolute() and folder is not None:
        p = folder / p
    return resources.texture(p, srgb=kind is None or kind.colour_space == "srgb",
                             sampling=sampling)
