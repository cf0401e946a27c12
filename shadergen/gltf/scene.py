"""``load``: a glTF file's drawn scene, every primitive placed by its node."""

from __future__ import annotations

import os

import numpy as np

from ..errors import UserError, one_line
from .checks import GltfError, index
from .extensions import check_extensions
from .graph import camera, lights, world_matrices
from .materials import read_materials
from .meshes import Shape, read_mesh
from .model import GltfScene, Primitive
from .read import read_file, shown_name


def load(path: str | os.PathLike[str]) -> GltfScene:
    """The default scene of the .gltf or .glb at ``path`` (its ``scene``, else scene 0,
    else every root node). Any file we cannot read is a UserError of one line that
    begins with the file's name; parts left out are said in ``notes``."""
    doc = read_file(path)
    try:
        check_extensions(doc)
        placed = world_matrices(doc)
        materials = read_materials(doc)
        meshes: dict[int, list[Shape]] = {}
        primitives = []
        for n, world in placed:
            node = doc.gltf.nodes[n]
            if node.mesh is None:
                continue
            m = index(node.mesh, len(doc.gltf.meshes or []), f"node {n}.mesh", "meshes")
            if m not in meshes:
                meshes[m] = read_mesh(doc, m)
            frozen = world.copy()
            frozen.setflags(write=False)
            for shape in meshes[m]:
                primitives.append(Primitive(shape.name, shape.positions, shape.normals,
                                            shape.tangents, shape.texcoords, shape.colors,
                                            shape.indices, shape.material, frozen))
        found_camera = camera(doc, placed)
        found_lights = lights(doc, placed)
    except GltfError as exc:
        raise UserError(one_line(f"{shown_name(path)}: {exc}")) from None
    if not primitives:
        doc.notes.append("the scene draws no triangles")
    notes = tuple(dict.fromkeys(one_line(note) for note in doc.notes))
    scene = GltfScene(tuple(primitives), tuple(materials), tuple(found_lights), found_camera,
                      notes)
    with np.errstate(over="ignore", invalid="ignore"):  # checked on the next line
        extent = scene.bounds()
    if not (np.isfinite(extent[0]).all() and np.isfinite(extent[1]).all()):
        raise UserError(f"{shown_name(path)}: the scene's extent overflows (positions "
                        "placed by their world matrices are past float64's range)")
    return scene
