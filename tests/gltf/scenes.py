"""glTF scenes to draw, for comparing renderers (tests/web/test_gltf_three.py): a
metallic x roughness grid of spheres and a single sphere, each with its camera and its
KHR_lights_punctual lights. Built on make.py's Builder; the numbers are the module's
constants, so a test can say what it expects without reading the file back.

Each builder writes one file into ``folder`` and returns its path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pygltflib as g

from .make import USHORT, Builder

#: the spheres' tessellation: segments around, rings from pole to pole
SEGMENTS, RINGS = 32, 16
#: the base colour of every sphere (linear, as glTF's baseColorFactor)
BASE_COLOR = (0.9, 0.5, 0.2)
#: the grid: metallic along x (columns), roughness along y (rows, bottom to top)
METALLIC = (0.0, 1 / 3, 2 / 3, 1.0)
ROUGHNESS = (0.05, 0.35, 0.65, 1.0)
GRID_SPACING = 1.0
GRID_RADIUS = 0.4
#: the grid's camera: at GRID_CAMERA on +z, looking down -z (the node's identity rotation)
GRID_CAMERA = {"translation": [0.0, 0.0, 6.0],
               "perspective": {"yfov": 0.72, "znear": 0.1, "zfar": 100.0,
                               "aspectRatio": 4 / 3}}
#: the grid's lights by name: (KHR light, where it stands, the point it looks at or None)
GRID_LIGHTS: dict[str, tuple[dict[str, Any], list[float], list[float] | None]] = {
    "directional": ({"type": "directional", "intensity": 2.0, "name": "sun"},
                    [3.0, 3.0, 3.0], [0.0, 0.0, 0.0]),
    "point": ({"type": "point", "color": [1.0, 0.9, 0.8], "intensity": 20.0,
               "name": "bulb"}, [1.0, 1.5, 3.0], None),
    "point_range": ({"type": "point", "intensity": 20.0, "range": 6.0,
                     "name": "bounded bulb"}, [-1.0, 1.5, 3.0], None),
    "spot": ({"type": "spot", "intensity": 30.0, "name": "spot",
              "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.45}},
             [0.0, 0.0, 4.0], [0.3, 0.2, 0.0]),
}
#: the single sphere: its radius, its camera and its one directional light
SPHERE_RADIUS = 1.0
SPHERE_CAMERA = {"translation": [0.0, 0.0, 4.0],
                 "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100.0,
                                 "aspectRatio": 4 / 3}}
SPHERE_LIGHT = ({"type": "directional", "intensity": 2.5, "name": "sun"},
                [2.0, 2.0, 3.0], [0.0, 0.0, 0.0])
#: the single sphere's materials: (metallic, roughness)
SPHERES = {"dielectric": (0.0, 0.5), "metal": (1.0, 0.4)}


def uv_sphere(radius: float, segments: int = SEGMENTS,
              rings: int = RINGS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A UV sphere about the origin, y up: positions, unit normals, uint16 triangles
    (counter-clockwise seen from outside)."""
    theta = np.linspace(0, math.pi, rings + 1)  # from +y
    phi = np.linspace(0, 2 * math.pi, segments + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    normals = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)],
                       axis=-1).reshape(-1, 3).astype(np.float32)
    row = segments + 1
    tris = []
    for i in range(rings):
        for j in range(segments):
            a, b = i * row + j, (i + 1) * row + j
            if i > 0:
                tris.append((a, b, a + 1))
            if i < rings - 1:
                tris.append((a + 1, b, b + 1))
    return normals * radius, normals, np.array(tris, np.uint16).reshape(-1)


def look_rotation(eye: Sequence[float], target: Sequence[float]) -> list[float]:
    """The quaternion (xyzw) that turns -z towards ``target`` seen from ``eye``, y up
    where it can (a glTF light or camera looks down its node's -z)."""
    forward = np.subtract(target, eye).astype(float)
    forward /= np.linalg.norm(forward)
    up = np.array([0.0, 1.0, 0.0]) if abs(forward[1]) < 0.999 else np.array([1.0, 0.0, 0.0])
    x = np.cross(forward, up)
    x /= np.linalg.norm(x)
    y = np.cross(x, forward)
    m = np.stack([x, y, -forward], axis=1)  # columns: the node's x, y, z
    w = math.sqrt(max(0.0, 1 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    if w > 1e-6:
        return [(m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w),
                (m[1, 0] - m[0, 1]) / (4 * w), w]
    i = int(np.argmax(np.diag(m)))  # a half turn: w = 0
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(max(0.0, 1 + m[i, i] - m[j, j] - m[k, k])) * 2
    q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
    q[i], q[j], q[k] = s / 4, (m[j, i] + m[i, j]) / s, (m[k, i] + m[i, k]) / s
    return q


def _sphere_primitive(b: Builder, radius: float) -> dict[str, int]:
    positions, normals, indices = uv_sphere(radius)
    return {"POSITION": b.accessor(positions), "NORMAL": b.accessor(normals),
            "indices": b.accessor(indices, USHORT)}


def _material(b: Builder, name: str, metallic: float, roughness: float) -> int:
    b.gltf.materials.append(g.Material(name=name, pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[*BASE_COLOR, 1.0], metallicFactor=metallic,
        roughnessFactor=roughness)))
    return len(b.gltf.materials) - 1


def _camera(b: Builder, camera: dict[str, Any]) -> None:
    b.gltf.cameras = [g.Camera(type="perspective", name="eye",
                               perspective=g.Perspective(**camera["perspective"]))]
    b.node(camera=0, translation=camera["translation"], name="eye")


def _lights(b: Builder, lights: Sequence[tuple[dict[str, Any], list[float],
                                               list[float] | None]]) -> None:
    b.gltf.extensions = {"KHR_lights_punctual": {"lights": [light for light, _, _ in lights]}}
    b.gltf.extensionsUsed.append("KHR_lights_punctual")
    for i, (light, where, target) in enumerate(lights):
        rotation = look_rotation(where, target) if target is not None else None
        b.node(translation=where, rotation=rotation, name=light.get("name"),
               extensions={"KHR_lights_punctual": {"light": i}})


def grid_position(column: int, row: int) -> list[float]:
    """Where the sphere of METALLIC[column] and ROUGHNESS[row] stands."""
    return [(column - 1.5) * GRID_SPACING, (row - 1.5) * GRID_SPACING, 0.0]


def sphere_grid(folder: Path, lights: Sequence[str] = tuple(GRID_LIGHTS),
                name: str | None = None) -> Path:
    """The 4 x 4 grid: METALLIC along x, ROUGHNESS along y, every sphere BASE_COLOR;
    GRID_CAMERA and the GRID_LIGHTS named in ``lights``. A sphere's mesh is named
    ``sphere m{column} r{row}``; the nodes go row by row from the bottom left."""
    b = Builder()
    attributes = _sphere_primitive(b, GRID_RADIUS)
    indices = attributes.pop("indices")
    for row, roughness in enumerate(ROUGHNESS):
        for column, metallic in enumerate(METALLIC):
            label = f"m{column} r{row}"
            prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                               material=_material(b, label, metallic, roughness))
            b.node(mesh=b.mesh([prim], f"sphere {label}"), name=label,
                   translation=grid_position(column, row))
    _camera(b, GRID_CAMERA)
    _lights(b, [GRID_LIGHTS[n] for n in lights])
    return b.save(folder / (name or f"grid-{'-'.join(lights)}.glb"))


def single_sphere(folder: Path, kind: str, name: str | None = None) -> Path:
    """One sphere of SPHERE_RADIUS at the origin, SPHERES[kind]'s metallic and roughness,
    BASE_COLOR, under SPHERE_LIGHT, seen by SPHERE_CAMERA."""
    metallic, roughness = SPHERES[kind]
    b = Builder()
    attributes = _sphere_primitive(b, SPHERE_RADIUS)
    indices = attributes.pop("indices")
    prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                       material=_material(b, kind, metallic, roughness))
    b.node(mesh=b.mesh([prim], f"sphere {kind}"), name=kind)
    _camera(b, SPHERE_CAMERA)
    _lights(b, [SPHERE_LIGHT])
    return b.save(folder / (name or f"sphere-{kind}.glb"))


#: the maps plane (maps_plane): a square of MAPS_HALF about the origin facing +z, its
#: images MAPS_SIZE texels wide, seen by MAPS_CAMERA under MAPS_LIGHT
MAPS_HALF = 1.0
MAPS_SIZE = 64
MAPS_CAMERA = {"translation": [0.0, 0.0, 3.2],
               "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 100.0,
                               "aspectRatio": 4 / 3}}
MAPS_LIGHT = ({"type": "point", "color": [1.0, 0.95, 0.9], "intensity": 8.0, "name": "bulb"},
              [0.8, 0.6, 1.6], None)
MAPS_BASE_COLOR = (0.8, 0.8, 0.8)
MAPS_METALLIC, MAPS_ROUGHNESS = 1.0, 1.0
MAPS_EMISSIVE = (0.6, 0.5, 0.3)
#: the metallic-roughness map's least roughness (its left edge): a smooth metal under a
#: normal map of waves, whose highlights turn a small change of the filtered normal into
#: many levels (test_gltf_three_maps.py's sabotage: 8-bit filter weights)
MAPS_ROUGHEST = 0.1
#: the occlusion map's R at its left edge (1 at its right), and its strength
MAPS_DARKEST, MAPS_OCCLUSION_STRENGTH = 0.2, 0.8
#: the maps plane's normal map: the tangent-space normal's x and y at image (s right,
#: t up), amplitude and waves across the image
NORMAL_WAVES = ((0.45, 3.0), (0.35, 2.0))


#: the KHR_texture_transform of maps_plane's maps on TEXCOORD_1 (``second``)
SECOND_TRANSFORM = {"offset": [0.1, 0.25], "scale": [1.5, 2.0]}


def _texel_grid(size: int = MAPS_SIZE) -> tuple[np.ndarray, np.ndarray]:
    """Texel centres: s to the right, t up the image (row 0 at the top), in [0, 1]."""
    c = (np.arange(size) + 0.5) / size
    s, t = np.meshgrid(c, c[::-1])
    return s, t


def maps_images(size: int = MAPS_SIZE) -> dict[str, np.ndarray]:
    """The plane's images (RGBA8, row 0 at the top) by map: a normal map of waves
    (NORMAL_WAVES; glTF's +Y up the image), a metallic-roughness map (roughness in G
    from MAPS_ROUGHEST at the left to 1 at the right, metalness in B from 0 at the bottom to 1 at
    the top), an emissive ring, a base colour of two tints, and an occlusion map packed as
    glTF's ORM textures are: occlusion in R, from MAPS_DARKEST at the left to 1 at the
    right, and other ramps in G and B (which it must not read)."""
    s, t = _texel_grid(size)
    (ax, kx), (ay, ky) = NORMAL_WAVES
    nx, ny = ax * np.sin(2 * np.pi * kx * s), ay * np.sin(2 * np.pi * ky * t)
    n = np.stack([nx, ny, np.sqrt(1.0 - nx ** 2 - ny ** 2)], axis=-1)
    r = np.hypot(s - 0.5, t - 0.5)
    ring = np.clip(1.0 - np.abs(r - 0.3) / 0.06, 0.0, 1.0)

    def rgba(rgb: np.ndarray) -> np.ndarray:
        out = np.full((size, size, 4), 255, np.uint8)
        out[..., :3] = np.rint(np.clip(rgb, 0.0, 1.0) * 255.0)
        return out

    zero = np.zeros_like(s)
    return {"normal": rgba(n * 0.5 + 0.5),
            "metallic_roughness": rgba(np.stack([zero, MAPS_ROUGHEST + (1 - MAPS_ROUGHEST) * s, t],
                                                 axis=-1)),
            "emissive": rgba(np.stack([ring] * 3, axis=-1)),
            "base_color": rgba(np.stack([0.6 + 0.4 * (s > 0.5), 0.7 + 0.0 * s,
                                         0.6 + 0.4 * (t > 0.5)], axis=-1)),
            "occlusion": rgba(np.stack([MAPS_DARKEST + (1 - MAPS_DARKEST) * s, 1.0 - s, t],
                                       axis=-1))}


def maps_plane(folder: Path, maps: Sequence[str] = ("normal", "metallic_roughness",
                                                    "emissive", "base_color"),
               name: str | None = None, scale: float = 1.0,
               tangent_w: float | None = None, second: Sequence[str] = (),
               factors: tuple[float, float] = (MAPS_METALLIC, MAPS_ROUGHNESS)) -> Path:
    """The plane with the images of ``maps`` (maps_images), every one read through
    TEXCOORD_0 (u right, v down the image, as glTF's uv), MAPS_BASE_COLOR, MAPS_METALLIC
    and MAPS_ROUGHNESS as factors, MAPS_EMISSIVE where it emits, normalTexture.scale
    ``scale``; no TANGENT (both renderers build the frame from derivatives), or with
    ``tangent_w`` a TANGENT of (1, 0, 0, tangent_w) at every vertex (-1: a mirrored
    frame, its bitangent down the image). The maps in ``second`` read TEXCOORD_1 instead
    (TEXCOORD_0 with u and v swapped: a mirrored mapping) under SECOND_TRANSFORM (their
    images repeat, a sampler-less texture's wrap). ``factors``: metallicFactor and
    roughnessFactor; an occlusion map's strength is MAPS_OCCLUSION_STRENGTH."""
    from .make import png_bytes

    b = Builder()
    h = MAPS_HALF
    positions = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)
    prim = g.Primitive(attributes=g.Attributes(
        POSITION=b.accessor(positions), NORMAL=b.accessor(np.tile([0.0, 0.0, 1.0], (4, 1))),
        TEXCOORD_0=b.accessor(uv)), indices=b.accessor(np.array([0, 1, 2, 0, 2, 3]), USHORT),
        material=0)
    if second:
        prim.attributes.TEXCOORD_1 = b.accessor(uv[:, ::-1].copy())
        b.gltf.extensionsUsed.append("KHR_texture_transform")
    if tangent_w is not None:
        prim.attributes.TANGENT = b.accessor(np.tile([1.0, 0.0, 0.0, tangent_w], (4, 1)))
    images = maps_images()
    infos = {}
    for i, which in enumerate(maps):
        b.gltf.images.append(g.Image(bufferView=b.view(png_bytes(images[which])),
                                     mimeType="image/png"))
        b.gltf.textures.append(g.Texture(source=i))
        infos[which] = i
    pbr = g.PbrMetallicRoughness(baseColorFactor=[*MAPS_BASE_COLOR, 1.0],
                                 metallicFactor=factors[0], roughnessFactor=factors[1])

    def read(which: str) -> dict[str, Any]:
        if which not in second:
            return {"index": infos[which]}
        return {"index": infos[which], "texCoord": 1,
                "extensions": {"KHR_texture_transform": dict(SECOND_TRANSFORM)}}

    if "base_color" in infos:
        pbr.baseColorTexture = g.TextureInfo(**read("base_color"))
    if "metallic_roughness" in infos:
        pbr.metallicRoughnessTexture = g.TextureInfo(**read("metallic_roughness"))
    mat = g.Material(name="mapped", pbrMetallicRoughness=pbr)
    if "normal" in infos:
        mat.normalTexture = g.NormalMaterialTexture(**read("normal"), scale=scale)
    if "emissive" in infos:
        mat.emissiveTexture = g.TextureInfo(**read("emissive"))
        mat.emissiveFactor = list(MAPS_EMISSIVE)
    if "occlusion" in infos:
        mat.occlusionTexture = g.OcclusionTextureInfo(**read("occlusion"),
                                                      strength=MAPS_OCCLUSION_STRENGTH)
    b.gltf.materials.append(mat)
    b.node(mesh=b.mesh([prim], "plane"), name="plane")
    _camera(b, MAPS_CAMERA)
    _lights(b, [MAPS_LIGHT])
    return b.save(folder / (name or f"maps-{'-'.join(maps)}.glb"))


#: the alpha planes (alpha_planes): (name, z, alphaMode, baseColorFactor, alphaCutoff,
#: offset), the blended ones nearest first (a renderer must sort them), each a square of ALPHA_HALF offset in x and y so that they overlap in
#: part; the masked one's base colour texture is ALPHA_STRIPES
ALPHA_HALF = 0.7
ALPHA_PLANES = (("back", -0.6, "OPAQUE", (0.8, 0.7, 0.6, 1.0), None, (0.0, 0.0)),
                ("mask", -0.3, "MASK", (0.3, 0.6, 0.9, 1.0), 0.5, (-0.35, 0.25)),
                ("blend near", 0.3, "BLEND", (0.2, 0.9, 0.3, 0.35), None, (0.0, 0.35)),
                ("blend far", 0.0, "BLEND", (0.9, 0.2, 0.2, 0.5), None, (0.35, -0.2)))
ALPHA_CAMERA = {"translation": [0.0, 0.0, 3.0],
                "perspective": {"yfov": 0.9, "znear": 0.1, "zfar": 100.0,
                                "aspectRatio": 4 / 3}}
ALPHA_LIGHT = ({"type": "directional", "intensity": 3.0, "name": "sun"},
               [1.0, 1.0, 3.0], [0.0, 0.0, 0.0])


def alpha_stripes(size: int = 16) -> np.ndarray:
    """White RGBA8 whose alpha runs in vertical stripes 0.2, 0.8 (four of each)."""
    out = np.full((size, size, 4), 255, np.uint8)
    stripe = (np.arange(size) // (size // 8)) % 2
    out[..., 3] = np.where(stripe, 204, 51)[None, :]
    return out


def alpha_planes(folder: Path, name: str = "alpha-planes.glb") -> Path:
    """ALPHA_PLANES under ALPHA_LIGHT seen by ALPHA_CAMERA: an opaque dielectric at the
    back, a masked one with ALPHA_STRIPES (the stripes of alpha 0.2 cut), two blended in
    front; nodes in the order given (the blended ones are sorted by the renderers)."""
    from .make import png_bytes

    b = Builder()
    h = ALPHA_HALF
    positions = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)
    attributes = {"POSITION": b.accessor(positions),
                  "NORMAL": b.accessor(np.tile([0.0, 0.0, 1.0], (4, 1))),
                  "TEXCOORD_0": b.accessor(uv)}
    indices = b.accessor(np.array([0, 1, 2, 0, 2, 3]), USHORT)
    b.gltf.images.append(g.Image(bufferView=b.view(png_bytes(alpha_stripes())),
                                 mimeType="image/png"))
    b.gltf.textures.append(g.Texture(source=0))
    for label, z, mode, factor, cutoff, (x, y) in ALPHA_PLANES:
        pbr = g.PbrMetallicRoughness(baseColorFactor=list(factor), metallicFactor=0.0,
                                     roughnessFactor=0.6)
        if mode == "MASK":
            pbr.baseColorTexture = g.TextureInfo(index=0)
        b.gltf.materials.append(g.Material(name=label, pbrMetallicRoughness=pbr,
                                           alphaMode=mode, alphaCutoff=cutoff))
        prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                           material=len(b.gltf.materials) - 1)
        b.node(mesh=b.mesh([prim], label), name=label, translation=[x, y, z])
    _camera(b, ALPHA_CAMERA)
    _lights(b, [ALPHA_LIGHT])
    return b.save(folder / name)


#: the cases row (cases_row): a plane a case, side by side along x, each CASES_HALF wide
CASES_HALF = 0.45
CASES = ("double_sided", "texture_transform", "vertex_colours", "textured_vertex_colours",
         "emissive_strength")
CASES_CAMERA = {"translation": [0.0, 0.0, 5.0],
                "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 100.0,
                                "aspectRatio": 4 / 3}}
CASES_LIGHTS = (({"type": "directional", "intensity": 2.5, "name": "sun"},
                 [1.0, 2.0, 3.0], [0.0, 0.0, 0.0]),
                ({"type": "point", "intensity": 4.0, "range": 5.0, "name": "bulb"},
                 [0.0, 0.6, -1.0], None))
#: the texture transform case's KHR_texture_transform (texCoord 0)
CASES_TRANSFORM = {"offset": [0.2, -0.1], "rotation": 0.5, "scale": [1.5, 0.75]}


def _checker(size: int = 8) -> np.ndarray:
    """RGBA8 checks of two colours, 2 x 2 texels each."""
    cells = (np.add.outer(np.arange(size) // 2, np.arange(size) // 2) % 2).astype(bool)
    out = np.full((size, size, 4), 255, np.uint8)
    out[..., :3] = np.where(cells[..., None], [230, 180, 60], [40, 90, 200])
    return out


def cases_row(folder: Path, name: str = "cases.glb") -> Path:
    """CASES side by side under CASES_LIGHTS (a sun in front, a bounded bulb behind):
    a double-sided plane turned to face away (its back is seen, lit by the sun), a
    checker under CASES_TRANSFORM, vertex colours at the corners, the checker times those
    vertex colours (glTF multiplies baseColorTexture and COLOR_0), and an emissive plane
    with KHR_materials_emissive_strength 3."""
    from .make import png_bytes

    b = Builder()
    h = CASES_HALF
    positions = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)
    corners = np.array([[1.0, 0.1, 0.1, 1.0], [0.1, 1.0, 0.1, 1.0], [0.1, 0.1, 1.0, 1.0],
                        [1.0, 1.0, 0.2, 1.0]], np.float32)
    base = {"POSITION": b.accessor(positions),
            "NORMAL": b.accessor(np.tile([0.0, 0.0, 1.0], (4, 1))),
            "TEXCOORD_0": b.accessor(uv)}
    coloured = {**base, "COLOR_0": b.accessor(corners)}
    indices = b.accessor(np.array([0, 1, 2, 0, 2, 3]), USHORT)
    b.gltf.images.append(g.Image(bufferView=b.view(png_bytes(_checker())),
                                 mimeType="image/png"))
    b.gltf.textures.append(g.Texture(source=0))
    b.gltf.extensionsUsed += ["KHR_texture_transform", "KHR_materials_emissive_strength"]
    for i, case in enumerate(CASES):
        pbr = g.PbrMetallicRoughness(baseColorFactor=[0.8, 0.8, 0.8, 1.0], metallicFactor=0.0,
                                     roughnessFactor=0.5)
        mat = g.Material(name=case, pbrMetallicRoughness=pbr)
        rotation = None
        if case == "double_sided":
            mat.doubleSided = True
            rotation = [0.0, 1.0, 0.0, 0.0]  # half a turn about y: its back faces the camera
        elif case == "texture_transform":
            pbr.baseColorTexture = g.TextureInfo(
                index=0, extensions={"KHR_texture_transform": dict(CASES_TRANSFORM)})
        elif case == "textured_vertex_colours":
            pbr.baseColorTexture = g.TextureInfo(index=0)
        elif case == "emissive_strength":
            mat.emissiveFactor = [0.2, 0.1, 0.05]
            mat.extensions = {"KHR_materials_emissive_strength": {"emissiveStrength": 3.0}}
        b.gltf.materials.append(mat)
        attributes = coloured if case.endswith("vertex_colours") else base
        prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                           material=len(b.gltf.materials) - 1)
        x = (i - (len(CASES) - 1) / 2) * 2.2 * h
        b.node(mesh=b.mesh([prim], case), name=case, translation=[x, 0.0, 0.0],
               rotation=rotation)
    _camera(b, CASES_CAMERA)
    _lights(b, list(CASES_LIGHTS))
    return b.save(folder / name)
