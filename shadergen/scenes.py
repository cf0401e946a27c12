"""A scene from a file the commands are given: a TOML scene file (scene_file) or a glTF
2.0 file (.gltf, .glb: gltf_scene), told apart by the file's ending."""

from __future__ import annotations

import os
from pathlib import Path

from . import gltf_scene, scene_file
from .registry import DEFAULT_REGISTRY, Registry
from .scene_file import SceneDescription

def load(path: str | os.PathLike[str], *, gltf_brdf: str = "mix",
         registry: Registry = DEFAULT_REGISTRY) -> SceneDescription:
    """The scene of ``path``. ``gltf_brdf``: the metallic-roughness form of a glTF file's
    materials (glTF's definition ``mix``, which three.js 0.187 computes too, its
    implementation notes' ``lerp_f0``, or Filament's ``filament``)."""
    if gltf_scene.is_gltf(Path(path)):
        return gltf_scene.describe(path, combine=gltf_brdf)
    return scene_file.load(path, registry)
