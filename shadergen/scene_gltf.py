"""A glTF 2.0 file placed as an object of a TOML scene (``[[objects]] gltf = "lamp.glb"``):
its primitives, each by its node's world matrix under the object's own translate,
rotate and scale, shaded with their glTF materials (gltf_scene.objects_of). The file's
lights and camera are not used: the scene's light it. glTF's BRDF carries the Lambert
1/pi, so a course light of colour C brings C / pi to it, a third of what it brings to a
course Lambert surface of the same colour. An ambient light of colour E is the indirect
light: it brings E (1 - metallic) base / pi, darkened by the material's occlusionTexture;
its emission (Ka) is added once where the scene has an ambient light (a black one in a
glTF file's own scene, which has no indirect light)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .description import MeshArrays, SceneObject
from .errors import UserError, show, unknown_name
from .files import check_path_text
from .gltf_scene import is_gltf, objects_of
from .materials.metallic_roughness import MetallicRoughness
from .runtime.transforms import model_matrix
from .scene_checks import object_matrix

__all__ = ["Placed", "place", "place_table"]

#: ``gltf_brdf``: the metallic-roughness forms (the commands' --gltf-brdf)
GLTF_FORMS = MetallicRoughness.options["combine"]


@dataclasses.dataclass(frozen=True)
class Placed:
    objects: tuple[SceneObject, ...]
    meshes: dict[str, MeshArrays]
    images: dict[str, np.ndarray]
    notes: tuple[str, ...]


def place(path: Path, name: str, translate: tuple[float, float, float],
          rotate: tuple[float, float, float], scale: tuple[float, float, float],
          combine: str, where: str) -> Placed:
    """The objects of the file at ``path``, named ``NAME/PRIMITIVE``, placed by the
    object's T R S times each one's world matrix; the notes say what is left out."""
    parts = objects_of(path, combine=combine)
    placing = model_matrix(translate, rotate, scale)
    objects = tuple(dataclasses.replace(o, name=f"{name}/{o.name}",
                                        matrix=placing @ object_matrix(o))
                    for o in parts.objects)
    notes = list(parts.notes)
    if parts.emissive:
        notes.append(f"{where}: {path.name}'s emission is added where the scene has an "
                     "ambient light (a glTF file's own scene adds a black one)")
    return Placed(objects, parts.meshes, parts.images, tuple(notes))


def place_table(table: Mapping[str, Any], name: str, where: str, folder: Path,
                translate: tuple[float, float, float], rotate: tuple[float, float, float],
                scale: tuple[float, float, float]) -> Placed:
    """An object table's ``gltf`` (a path relative to the scene's folder) and
    ``gltf_brdf`` (its metallic-roughness form, default mix), placed."""
    file = table["gltf"]
    if not isinstance(file, str):
        raise UserError(f"{where}.gltf = {show(file)} must be a file name")
    path = check_path_text(file, f"{where}.gltf")
    if not is_gltf(path):
        raise UserError(f"{where}.gltf = {show(file)} must be a .gltf or .glb file")
    combine = table.get("gltf_brdf", "mix")
    if not isinstance(combine, str) or combine not in GLTF_FORMS:
        raise unknown_name("gltf_brdf", combine, GLTF_FORMS, where)
    return place(folder / path, name, translate, rotate, scale, combine, where)
