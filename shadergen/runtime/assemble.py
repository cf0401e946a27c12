"""A runtime :class:`Scene` from a scene description (a TOML file, or the showcase)."""

from __future__ import annotations

import moderngl

from ..scene_checks import check_object_meshes
from ..output import Output
from ..scene_file import SceneDescription
from ..targets import DEFAULT_TARGET, get_target
from .loading import mesh_from_name
from .mesh import Mesh
from .scene import Scene
from .transforms import model_matrix


def runtime_target(target: str) -> str:
    """The dialect to draw with: the scene's own if it is desktop GLSL, else glsl330
    (a desktop context does not run ``#version 100`` sources; ES files still come
    out of ``shadergen generate``)."""
    return DEFAULT_TARGET if get_target(target).es else target


def build_scene(ctx: moderngl.Context, description: SceneDescription, *,
                pipeline: str = "forward", gbuffer: str = "precise",
                light_form: str | None = None, output: Output | None = None) -> Scene:
    """Meshes are made once per name: objects naming the same mesh share it (and its
    buffers), each with its own material and vertex arrays. ``output``: the stage the
    command line asks for, else the scene's own ``[output]``."""
    scene = Scene(ctx, description.lights, description.camera,
                  target=runtime_target(description.target),
                  background=description.background, folder=description.folder,
                  light_form=light_form or description.light_form, pipeline=pipeline,
                  gbuffer=gbuffer,
                  output=output if output is not None else getattr(description, "output", None))
    meshes: dict[str, Mesh] = {}
    for obj in description.objects:
        if obj.mesh not in meshes:
            meshes[obj.mesh] = mesh_from_name(obj.mesh, description.folder)
    check_object_meshes(description, meshes)
    for obj in description.objects:
        scene.add(meshes[obj.mesh], obj.material,
                  model_matrix(obj.translate, obj.rotate, obj.scale), obj.name)
    return scene

