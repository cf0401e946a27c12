"""A scene from a file the commands are given: a TOML scene file (scene_file) or a glTF
2.0 file (.gltf, .glb: gltf_scene), told apart by the file's ending."""

from __future__ import annotations

import os
from pathlib import Path

from . import gltf_scene, scene_file
from .errors import UserError, show
from .registry import DEFAULT_REGISTRY, Registry
from .scene_file import SceneDescription

def load(path: str | os.PathLike[str], *, gltf_brdf: str = "mix",
         gltf_ambient: tuple[float, float, float] | None = None,
         registry: Registry = DEFAULT_REGISTRY) -> SceneDescription:
    """The scene of ``path``. ``gltf_brdf``: the metallic-roughness form of a glTF file's
    materials (glTF's definition ``mix``, which three.js 0.187 computes too, its
    implementation notes' ``lerp_f0``, or Filament's ``filament``). ``gltf_ambient``: the
    irradiance of an ambient light added to a glTF file's lights (gltf_scene.describe); a
    TOML scene places its own."""
    if gltf_scene.is_gltf(Path(path)):
        return gltf_scene.describe(path, combine=gltf_brdf, ambient=gltf_ambient)
    if gltf_ambient is not None:
        raise UserError(f"--gltf-ambient goes with a glTF file, and {show(str(path))} is a "
                        "scene file: give its [[lights]] an ambient light")
    return scene_file.load(path, registry)
