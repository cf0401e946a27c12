"""What :func:`shadergen.gltf.load` returns: plain, checked numpy data in frozen
dataclasses. Arrays are read-only (a mesh drawn by two nodes shares them).

Conventions: metres and radians as glTF has them; matrices are numpy row-major and
act on column vectors (``world @ [x, y, z, 1]``, so ``world[:3, 3]`` is the
translation); a uv ``transform`` acts the same way on ``[u, v, 1]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: glTF's sampler constants (the GL enums) and the defaults used when a value is absent
REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT = 10497, 33071, 33648
NEAREST, LINEAR = 9728, 9729
#: a sampler's minFilter when the file leaves it undefined ("auto filtering", the spec
#: says): trilinear, as three.js and the runtime's textures' default
LINEAR_MIPMAP_LINEAR = 9987


@dataclass(frozen=True)
class Sampler:
    wrap_s: int = REPEAT
    wrap_t: int = REPEAT
    mag_filter: int = LINEAR
    min_filter: int = LINEAR_MIPMAP_LINEAR


@dataclass(frozen=True)
class TextureRef:
    image: np.ndarray  # (h, w, 4) uint8 RGBA, row 0 the image's top (glTF's uv (0, 0))
    texcoord: int  # 0 or 1: TEXCOORD_0 or TEXCOORD_1 (KHR_texture_transform may set it)
    transform: np.ndarray  # (3, 3) float64: uv' = transform @ [u, v, 1] (KHR_texture_transform)
    sampler: Sampler


@dataclass(frozen=True)
class GltfMaterial:
    name: str
    base_color: tuple[float, float, float, float]
    metallic: float
    roughness: float
    base_color_texture: TextureRef | None
    metallic_roughness_texture: TextureRef | None
    normal_texture: TextureRef | None
    normal_scale: float
    occlusion_texture: TextureRef | None
    occlusion_strength: float
    emissive: tuple[float, float, float]  # emissiveFactor x KHR_materials_emissive_strength
    emissive_texture: TextureRef | None
    alpha_mode: str  # "OPAQUE", "MASK" or "BLEND"
    alpha_cutoff: float
    double_sided: bool


@dataclass(frozen=True)
class Primitive:
    name: str  # "<mesh name>/<primitive index>" ("mesh3/0" for an unnamed mesh 3)
    positions: np.ndarray  # (n, 3) float32
    normals: np.ndarray | None  # (n, 3) float32
    tangents: np.ndarray | None  # (n, 4) float32, w the bitangent's sign
    texcoords: tuple[np.ndarray, ...]  # TEXCOORD_0 and TEXCOORD_1 as present, (n, 2) float32
    colors: np.ndarray | None  # (n, 4) float32, COLOR_0 (a vec3 gets alpha 1)
    indices: np.ndarray | None  # (m,) uint32 triangles, m a multiple of 3; None: 0, 1, 2, ...
    material: int | None  # into GltfScene.materials; None: glTF's default material
    world: np.ndarray  # (4, 4) float64 node-to-world matrix


@dataclass(frozen=True)
class GltfLight:
    """A KHR_lights_punctual light placed by its node."""

    name: str
    kind: str  # "directional", "point" or "spot"
    color: tuple[float, float, float]  # linear RGB
    intensity: float  # candela (point, spot) or lux (directional)
    range: float | None  # None: infinite
    inner_cone: float  # radians (spot; the spec's defaults elsewhere)
    outer_cone: float
    position: tuple[float, float, float]  # world
    direction: tuple[float, float, float]  # world unit vector the light points along


@dataclass(frozen=True)
class GltfCamera:
    name: str
    yfov: float  # radians
    znear: float
    zfar: float | None  # None: infinite
    aspect: float | None  # None: the viewport's
    world: np.ndarray  # (4, 4) float64; the camera looks along its local -Z, +Y up


@dataclass(frozen=True)
class GltfScene:
    primitives: tuple[Primitive, ...]
    materials: tuple[GltfMaterial, ...]
    lights: tuple[GltfLight, ...]
    camera: GltfCamera | None
    notes: tuple[str, ...]  # one-line warnings: what was read in part or left out

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(min xyz, max xyz) in world space over every primitive's vertices (the
        positions an index names, for indexed ones); zeros when there is none."""
        lows, highs = [], []
        for p in self.primitives:
            points = p.positions if p.indices is None else p.positions[np.unique(p.indices)]
            world = points.astype(np.float64) @ p.world[:3, :3].T + p.world[:3, 3]
            lows.append(world.min(axis=0))
            highs.append(world.max(axis=0))
        if not lows:
            return np.zeros(3), np.zeros(3)
        return np.min(lows, axis=0), np.max(highs, axis=0)
