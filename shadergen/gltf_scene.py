"""A glTF 2.0 file as a scene description (issue 25): one object per primitive, placed by
its node's world matrix, shaded with glTF's metallic-roughness BRDF (materials/
metallic_roughness.py) and lit by the file's KHR_lights_punctual lights, seen from its
first perspective camera (else from one framed on the scene's bounds).

What the file asks for and the description cannot give yet is drawn without it and said
in ``notes``, one line each; what cannot be read at all is :func:`shadergen.gltf.load`'s
one-line refusal.

Units: KHR_lights_punctual's candela (point, spot) and lux (directional) are the radiance
the lights bring, since glTF's BRDF carries the Lambert diffuse's 1/pi (the course's
models do not). A light's colour is its ``color`` times its ``intensity``.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .gltf import GltfCamera, GltfLight, GltfMaterial, GltfScene, Primitive, TextureRef
from .errors import UserError
from .gltf import load as load_gltf
from .lightset import Light, LightSet, light
from .maps import Sampling
from .material import KD_COLOURED, Material, material
from .output.stages import srgb_exact
from .scene_checks import check_camera_space
from .description import Camera, MeshArrays, SceneDescription, SceneObject
from .targets import DEFAULT_TARGET

#: file name endings read as glTF
GLTF_SUFFIXES = (".gltf", ".glb")
#: glTF's default material (the specification's, for a primitive that names none)
DEFAULT_MATERIAL = GltfMaterial("default", (1.0, 1.0, 1.0, 1.0), 1.0, 1.0, None, None, None,
                                1.0, None, 1.0, (0.0, 0.0, 0.0), None, "OPAQUE", 0.5, False)
#: the light of a file that has none: at the camera, pi lux, so that a white dielectric
#: facing it shows its base colour (f N.L = 1 / pi there)
HEADLIGHT_LUX = math.pi
#: the framed camera's vertical field of view, degrees
FRAMED_FOV = 45.0


def is_gltf(path: str | os.PathLike[str]) -> bool:
    return Path(path).suffix.lower() in GLTF_SUFFIXES


@dataclass(frozen=True)
class Objects:
    """A glTF file's objects (one per primitive, by its world matrix) with the meshes and
    images they name, and the notes of what they leave out; ``emissive``: a material
    emits (its Ka, added once where an ambient light is in the set)."""

    objects: tuple[SceneObject, ...]
    meshes: dict[str, MeshArrays]
    images: dict[str, np.ndarray]
    notes: tuple[str, ...]
    emissive: bool


def objects_of(path: str | os.PathLike[str], scene: GltfScene | None = None, *,
               combine: str = "mix", ambient: bool = True) -> Objects:
    """The objects of the glTF file at ``path`` (``scene``: the file, read already), without
    its lights and camera: what a TOML scene places (scene_gltf.py) and :func:`describe`
    lights and frames. ``ambient``: the scene may bring indirect light (an ambient light),
    which an occlusionTexture darkens; without it the texture is left out, said."""
    p = Path(path)
    scene = scene if scene is not None else load_gltf(p)
    notes = list(scene.notes)
    images: dict[str, np.ndarray] = {}
    meshes: dict[str, MeshArrays] = {}
    emissive = any(any(m.emissive) for m in scene.materials)
    objects = []
    for k, prim in enumerate(scene.primitives):
        gm = scene.materials[prim.material] if prim.material is not None else DEFAULT_MATERIAL
        mat, streams, notes_k = _material(gm, prim, p.name, combine, ambient, images)
        notes += notes_k
        key = f"{p.name}#{prim.name}"
        if key in meshes and meshes[key].positions is not prim.positions:
            key = f"{key}.{k}"  # two meshes of one name
        meshes.setdefault(key, _arrays(prim, streams, gm, mat.kd_source))
        objects.append(SceneObject(prim.name, key, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                                   (1.0, 1.0, 1.0), mat, matrix=prim.world,
                                   double_sided=gm.double_sided))
    return Objects(tuple(objects), meshes, images, tuple(notes), emissive)


def describe(path: str | os.PathLike[str], *, combine: str = "mix",
             ambient: tuple[float, float, float] | None = None) -> SceneDescription:
    """The scene of the glTF file at ``path``. ``combine``: the metallic-roughness form
    (``mix``, glTF's definition and three.js's; ``lerp_f0``; ``filament``). ``ambient``:
    the irradiance of an ambient light added to the file's (as a three.js page adds an
    AmbientLight; glTF has none): the indirect light its occlusionTexture darkens. Without
    it there is no indirect light and the occlusionTexture is left out, said."""
    p = Path(path)
    scene = load_gltf(p)
    folder = p.parent.resolve()
    parts = objects_of(p, scene, combine=combine, ambient=ambient is not None)
    objects, meshes, images, emissive = (list(parts.objects), parts.meshes, parts.images,
                                         parts.emissive)
    notes = list(parts.notes)
    camera = _camera(scene.camera, scene)
    lights = [_light(lt) for lt in scene.lights]
    if not lights:
        toward_eye = np.subtract(camera.position, camera.look_at)
        lights.append(light("directional", direction=tuple(toward_eye / np.linalg.norm(
            toward_eye)), color=(HEADLIGHT_LUX,) * 3))
        notes.append("no KHR_lights_punctual light: lit by a directional light from the "
                     f"camera ({HEADLIGHT_LUX:.4g} lux)")
    if ambient is not None:
        lights.insert(0, light("ambient", color=tuple(ambient)))
    elif emissive:
        # emission is Ka, added once where an ambient light is in the set: a black one,
        # as KHR_lights_punctual brings no indirect light
        lights.insert(0, light("ambient", color=(0.0, 0.0, 0.0)))
    light_set = LightSet(tuple(lights))
    where = str(path)
    check_camera_space(camera, light_set, objects, where)
    return SceneDescription(p.stem, DEFAULT_TARGET, camera, light_set, tuple(objects), folder,
                            (0.0, 0.0, 0.0), "auto", None, meshes, images,
                            tuple(dict.fromkeys(notes)))


#: the maps glTF's material has, by its field and JSON name (shadergen/maps.py)
MAP_FIELDS = (("metallic_roughness", "metallic_roughness_texture", "metallicRoughnessTexture"),
              ("normal", "normal_texture", "normalTexture"),
              ("emissive", "emissive_texture", "emissiveTexture"),
              ("occlusion", "occlusion_texture", "occlusionTexture"))


def _material(gm: GltfMaterial, prim: Primitive, file: str, combine: str, ambient: bool,
              images: dict[str, np.ndarray]
              ) -> tuple[Material, list[TextureRef], list[str]]:
    """The material of one primitive: base colour from the factor, times the texture
    (baked into it) and the vertex colours; its maps; the texture references its two
    texcoord streams are made from; and the notes of what it leaves out. A stream is a
    texcoord set moved by a KHR_texture_transform: the first is the base colour
    texture's (else the first map's), the second that of the first map on another set or
    transform; a map on a third is left out, said."""
    notes = []
    base = np.asarray(gm.base_color[:3], np.float64)

    def usable(texture: TextureRef | None, label: str) -> TextureRef | None:
        if texture is not None and texture.texcoord >= len(prim.texcoords):
            notes.append(f"{prim.name}: its {label} reads TEXCOORD_{texture.texcoord}, which "
                         "the primitive does not have: drawn without it")
            return None
        return texture

    texture = usable(gm.base_color_texture, "base colour texture")
    streams = [texture] if texture is not None else []
    maps: dict[str, str] = {}
    second: dict[str, int] = {}
    sampling: dict[str, Sampling] = {}
    if texture is not None:
        sampling["texture"] = _sampling(texture, notes)
    for name, field, label in MAP_FIELDS:
        found = usable(getattr(gm, field), label)
        if found is None or (name == "emissive" and not any(gm.emissive)):
            continue  # emission = factor x texture: a zero factor emits nothing
        if name == "occlusion" and not ambient:
            notes.append(f"material {gm.name!r}: its occlusionTexture darkens indirect light "
                         "only, which punctual lights do not bring: not drawn")
            continue
        index = _stream(found, streams)
        if index is None:
            notes.append(f"material {gm.name!r}: its {label} reads a third texcoord set or "
                         "texture transform (two texcoord streams are drawn): drawn without "
                         "it")
            continue
        if index == 1:
            second[name] = 1
        key = f"{file}#image{id(found.image):x}"
        images.setdefault(key, found.image)
        maps[name] = key
        sampling[f"{name}_map"] = _sampling(found, notes)
    kd_source, name = "uniform", None
    if texture is not None:
        kd_source = "texture"
        name = f"{file}#image{id(texture.image):x}-{_colour_key(base)}"
        if name not in images:
            images[name] = _baked(texture.image, base)
        if prim.colors is not None:
            kd_source = "texture_vertex"  # glTF multiplies the two (and the factor)
    elif prim.colors is not None:
        kd_source = "vertex"
    if gm.alpha_mode != "OPAQUE" and kd_source in KD_COLOURED and prim.colors is not None \
            and prim.colors.shape[1] == 4 and np.any(prim.colors[:, 3] != 1):
        notes.append(f"{prim.name}: COLOR_0's alpha is not drawn (the base colour factor's "
                     "is)")
    mat = material(None, "metallic_roughness", kd=tuple(base), kd_source=kd_source,
                   texture=name, ka=tuple(gm.emissive),
                   double_sided=gm.double_sided, maps=maps, normal_scale=gm.normal_scale,
                   alpha_mode=gm.alpha_mode.lower(), alpha=gm.base_color[3],
                   alpha_cutoff=gm.alpha_cutoff, sampling=sampling,
                   # TANGENT where the primitive has it, else screen-space derivatives
                   # (glTF ignores TANGENT where NORMAL is not given)
                   tangent_frame="normal" in maps and prim.tangents is not None
                   and prim.normals is not None, map_texcoords=second,
                   specular_options={"combine": combine}, metallic=gm.metallic,
                   roughness=gm.roughness, occlusion_strength=gm.occlusion_strength)
    return mat, streams, notes


def _stream(texture: TextureRef, streams: list[TextureRef]) -> int | None:
    """The texcoord stream ``texture`` reads (its set and transform), added to ``streams``
    if new and there is room for a second; None where both are taken by others."""
    for i, s in enumerate(streams):
        if s.texcoord == texture.texcoord and np.array_equal(s.transform, texture.transform):
            return i
    if len(streams) == 2:
        return None
    streams.append(texture)
    return len(streams) - 1


#: glTF's sampler enums (GL's) by maps.Sampling's names
GL_NAMES = {9728: "nearest", 9729: "linear", 9984: "nearest_mipmap_nearest",
            9985: "linear_mipmap_nearest", 9986: "nearest_mipmap_linear",
            9987: "linear_mipmap_linear", 10497: "repeat", 33071: "clamp_to_edge",
            33648: "mirrored_repeat"}


def _sampling(texture: TextureRef, notes: list[str]) -> Sampling:
    """A texture's glTF sampler as a material's Sampling (a mirrored repeat is drawn as a
    repeat, said)."""
    smp = texture.sampler
    out = Sampling(GL_NAMES[smp.min_filter], GL_NAMES[smp.mag_filter], GL_NAMES[smp.wrap_s],
                   GL_NAMES[smp.wrap_t])
    if "mirrored_repeat" in (out.wrap_s, out.wrap_t):
        notes.append("a sampler's MIRRORED_REPEAT is drawn as REPEAT (the runtime's textures "
                     "have no mirrored wrap)")
    return out


def _colour_key(base: np.ndarray) -> str:
    return "-".join(f"{c:.9g}" for c in base)


def _baked(image: np.ndarray, factor: np.ndarray) -> np.ndarray:
    """The texture times the base colour factor, in linear RGB, encoded to sRGB bytes
    again (the runtime samples Kd from one sRGB texture): within half an 8-bit level of
    the product glTF takes per fragment. A white factor leaves it as it is."""
    if np.all(factor == 1.0):
        return image
    out = image.copy()
    srgb = image[..., :3].astype(np.float64) / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    out[..., :3] = np.rint(srgb_exact(np.clip(linear * factor, 0.0, 1.0)) * 255.0)
    return out


def _arrays(prim: Primitive, streams: Sequence[TextureRef], gm: GltfMaterial,
            kd_source: str) -> MeshArrays:
    """The primitive's streams: its one or two texcoord streams, each a set moved by a
    KHR_texture_transform (affine in uv, so exact per vertex) and turned to GL's origin at
    the bottom (the runtime's textures have row 0 at the bottom); vertex colours where Kd
    reads them, times the base colour factor unless a texture carries it (glTF multiplies
    all three)."""
    n = len(prim.positions)
    indices = prim.indices if prim.indices is not None else np.arange(n, dtype=np.uint32)
    texcoords, texcoords1 = (_texcoords(prim, s) if s is not None else None
                             for s in (*streams, None, None)[:2])
    colors = None
    if prim.colors is not None and kd_source == "vertex":
        colors = prim.colors[:, :3] * np.asarray(gm.base_color[:3], np.float32)
    elif prim.colors is not None and kd_source == "texture_vertex":
        colors = prim.colors[:, :3]  # the factor is baked into the texture (_baked)
    tangents = bitangents = None
    if prim.tangents is not None and prim.normals is not None:
        # glTF's bitangent: cross(normal, tangent.xyz) * tangent.w, at each vertex
        t = prim.tangents.astype(np.float64)
        tangents = t[:, :3].astype(np.float32)
        bitangents = (np.cross(prim.normals.astype(np.float64), t[:, :3])
                      * np.where(t[:, 3:] < 0, -1.0, 1.0)).astype(np.float32)
    return MeshArrays(prim.positions, np.asarray(indices, np.uint32).reshape(-1, 3),
                      prim.normals, texcoords, colors, tangents, bitangents, texcoords1)


def _texcoords(prim: Primitive, texture: TextureRef) -> np.ndarray:
    uv = prim.texcoords[texture.texcoord].astype(np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        moved = uv @ texture.transform[:2, :2].T + texture.transform[:2, 2]
        out = np.column_stack([moved[:, 0], 1.0 - moved[:, 1]]).astype(np.float32)
    if not np.isfinite(out).all():  # each finite alone, their product need not be
        raise UserError(f"{prim.name}: TEXCOORD_{texture.texcoord} moved by its "
                        "KHR_texture_transform leaves the float32 range (the vertex "
                        "streams' numbers)")
    return out


def _light(lt: GltfLight) -> Light:
    """A KHR_lights_punctual light as the project's kind: directional (towards the light),
    positional (a point light) or spot, with a range as their windowed (bounded) forms."""
    color = tuple(float(c) * lt.intensity for c in lt.color)
    bounded = {} if lt.range is None else {"range": lt.range}
    if lt.kind == "directional":
        return light("directional", direction=tuple(-float(d) for d in lt.direction),
                     color=color)
    if lt.kind == "point":
        return light("positional", position=lt.position, color=color, **bounded)
    return light("spot", position=lt.position, direction=lt.direction, color=color,
                 angle_min=math.degrees(lt.inner_cone), angle_max=math.degrees(lt.outer_cone),
                 **bounded)


def _camera(found: GltfCamera | None, scene: GltfScene) -> Camera:
    low, high = scene.bounds()
    centre = 0.5 * (low + high)
    radius = max(0.5 * float(np.linalg.norm(high - low)), 1e-3)
    if found is not None:
        w = found.world
        position = w[:3, 3]
        forward = -w[:3, 2] / np.linalg.norm(w[:3, 2])
        up = w[:3, 1] / np.linalg.norm(w[:3, 1])
        reach = float(np.linalg.norm(position - centre)) + radius
        far = found.zfar if found.zfar is not None else max(2.0 * reach, 2.0 * found.znear)
        return Camera(_vec(position), _vec(position + forward), _vec(up),
                      math.degrees(found.yfov), found.znear, far)
    distance = radius / math.sin(math.radians(FRAMED_FOV) / 2.0) * 1.1
    position = centre + np.array([0.0, 0.0, distance])  # glTF's front faces +Z
    return Camera(_vec(position), _vec(centre), (0.0, 1.0, 0.0), FRAMED_FOV,
                  max(distance - radius, distance * 1e-3) * 0.5, (distance + radius) * 2.0)


def _vec(v: Sequence[float] | np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))
