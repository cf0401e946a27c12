"""A runtime :class:`Scene` from a scene description (a TOML file, a glTF file, or the
showcase)."""

from __future__ import annotations

import os

import moderngl

from ..scene_checks import check_object_meshes, object_matrix
from ..output import Output
from ..description import MeshArrays, SceneDescription
from ..scenes import load as load_description
from ..targets import DEFAULT_TARGET, get_target
from .loading import check_scene_files, mesh_from_name
from .mesh import Mesh
from .scene import Scene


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
            meshes[obj.mesh] = description_mesh(description, obj.mesh)
    check_object_meshes(description, meshes)
    for name, rgba in description.images.items():
        scene.resources.add_image(description.folder / name, rgba)
    for obj in description.objects:
        scene.add(meshes[obj.mesh], obj.material, object_matrix(obj), obj.name,
                  cull_back=not obj.double_sided)
    return scene


def description_mesh(description: SceneDescription, name: str) -> Mesh:
    """The mesh an object of ``description`` names: one it holds in memory (a glTF
    primitive's), a primitive's name or a mesh file."""
    held = description.meshes.get(name)
    if held is None:
        return mesh_from_name(name, description.folder)
    return _held(name, held)


def _held(name: str, arrays: MeshArrays) -> Mesh:
    return Mesh(arrays.positions, arrays.indices, normals=arrays.normals,
                texcoords=arrays.texcoords, colors=arrays.colors, tangents=arrays.tangents,
                bitangents=arrays.bitangents, texcoords1=arrays.texcoords1, name=name)



def scene_from_file(ctx: moderngl.Context, path: str | os.PathLike[str], *,
                    gltf_brdf: str = "mix", pipeline: str = "forward", gbuffer: str = "precise",
                    light_form: str | None = None, output: Output | None = None) -> Scene:
    """The runtime scene of a TOML scene file or a glTF 2.0 file (.gltf, .glb), as
    ``shadergen render`` draws it: ``scene_from_file(ctx, "model.glb")``. A function, not a
    constructor of :class:`Scene`, which sits below the files' layer. ``gltf_brdf``: a glTF
    file's metallic-roughness form (mix, lerp_f0, filament); the other options are
    :func:`build_scene`'s."""
    description = load_description(path, gltf_brdf=gltf_brdf)
    check_scene_files(description)
    return build_scene(ctx, description, pipeline=pipeline, gbuffer=gbuffer,
                       light_form=light_form, output=output)
