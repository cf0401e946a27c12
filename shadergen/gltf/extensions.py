"""Which glTF extensions are read, and the refusals and notes the others earn.

Read: KHR_lights_punctual, KHR_materials_emissive_strength, KHR_texture_transform
(required or not). Refused: any other extension in ``extensionsRequired``, and mesh
compression (KHR_draco_mesh_compression, EXT_meshopt_compression) wherever it is
named, since its data is unreadable without a decoder. Noted: any other extension
used (the file still draws without it), skins, morph targets and animations.
"""

from __future__ import annotations

from typing import Any

from ..errors import show
from .checks import GltfError, table
from .read import Document

IMPLEMENTED = ("KHR_lights_punctual", "KHR_materials_emissive_strength",
               "KHR_texture_transform")
COMPRESSION = ("KHR_draco_mesh_compression", "EXT_meshopt_compression",
               "KHR_meshopt_compression")


def check_extensions(doc: Document) -> None:
    gltf = doc.gltf
    required = _names(gltf.extensionsRequired, "extensionsRequired")
    used = _names(gltf.extensionsUsed, "extensionsUsed")
    for name in required + used:
        if name in COMPRESSION:
            raise GltfError(f"the file uses {name} (compressed meshes), which is not read")
    for name in required:
        if name not in IMPLEMENTED:
            raise GltfError(f"extensionsRequired names {name}, which is not read (read: "
                            f"{', '.join(IMPLEMENTED)})")
    for name in used:
        if name not in IMPLEMENTED:
            doc.notes.append(f"extension {name} (used, not required) is not read")
    for m, mesh in enumerate(gltf.meshes or []):
        for j, primitive in enumerate(mesh.primitives or []):
            ext = table(getattr(primitive, "extensions", None),
                        f"mesh {m} primitive {j}.extensions")
            for name in COMPRESSION:
                if name in ext:
                    raise GltfError(f"mesh {m} primitive {j} is compressed with {name}, "
                                    "which is not read")
    for v, view in enumerate(gltf.bufferViews or []):
        ext = table(getattr(view, "extensions", None), f"bufferView {v}.extensions")
        for name in COMPRESSION:
            if name in ext:
                raise GltfError(f"bufferView {v} is compressed with {name}, which is not "
                                "read")
    if gltf.skins:
        doc.notes.append("skins are drawn in their bind pose (joints are not applied)")
    if gltf.animations:
        doc.notes.append("animations are not played: the scene is drawn as it rests")


def _names(value: Any, where: str) -> list[str]:
    if value is None:
        return []
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise GltfError(f"{where} = {show(value)} must be a list of extension names")
    return value
