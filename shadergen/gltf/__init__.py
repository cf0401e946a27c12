"""glTF 2.0 files (.gltf and .glb) read into plain, checked numpy data.

``load(path)`` returns a :class:`GltfScene`: the default scene's primitives placed by
their nodes' world matrices, the metallic-roughness materials with their textures
decoded (Pillow), the KHR_lights_punctual lights and the first perspective camera.
Whatever the file holds that we cannot read is refused with a one-line UserError
beginning with the file's name; what is only left out (points and lines, an
orthographic camera, skins drawn in their bind pose, morph targets) is said in
``GltfScene.notes``.

The JSON is parsed by pygltflib: pure Python, it reads .gltf and .glb alike, and
it keeps every material and extension field as the file wrote it (extensions as
dicts), which is what KHR_texture_transform, KHR_materials_emissive_strength and
KHR_lights_punctual need. trimesh's loader was the other choice; it flattens
materials into its own PBR class and loses KHR_texture_transform and
KHR_lights_punctual. pygltflib checks no value, though, so the GLB container,
accessors (numpy), buffers and images are read and checked here, every value
through :mod:`shadergen.gltf.checks`.
"""

from __future__ import annotations

from .model import GltfCamera, GltfLight, GltfMaterial, GltfScene, Primitive, Sampler, TextureRef
from .scene import load

__all__ = ["GltfCamera", "GltfLight", "GltfMaterial", "GltfScene", "Primitive", "Sampler",
           "TextureRef", "load"]
