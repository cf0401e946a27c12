"""Materials (metallic-roughness), their textures and samplers, with the two material
extensions read: KHR_texture_transform (per texture) and
KHR_materials_emissive_strength."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..errors import show
from .checks import GltfError, boolean, integer, item, number, numbers, table, text
from .images import read_image
from .model import (CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR, MIRRORED_REPEAT, NEAREST,
                    REPEAT, GltfMaterial, Sampler, TextureRef)
from .read import Document

WRAPS = (REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT)
MAG_FILTERS = (NEAREST, LINEAR)
MIN_FILTERS = (NEAREST, LINEAR, 9984, 9985, 9986, 9987)  # and the four mipmap ones
ALPHA_MODES = ("OPAQUE", "MASK", "BLEND")
TRANSFORM = "KHR_texture_transform"
EMISSIVE_STRENGTH = "KHR_materials_emissive_strength"


def read_materials(doc: Document) -> list[GltfMaterial]:
    return [read_material(doc, k) for k in range(len(doc.gltf.materials or []))]


def read_material(doc: Document, k: int) -> GltfMaterial:
    mat = doc.gltf.materials[k]
    where = f"material {k}"
    pbr = mat.pbrMetallicRoughness
    base = unit(numbers(getattr(pbr, "baseColorFactor", None), 4,
                        f"{where}.pbrMetallicRoughness.baseColorFactor", (1, 1, 1, 1)),
                f"{where}.pbrMetallicRoughness.baseColorFactor")
    metallic = number(getattr(pbr, "metallicFactor", None),
                      f"{where}.pbrMetallicRoughness.metallicFactor", 1.0, 0, 1)
    roughness = number(getattr(pbr, "roughnessFactor", None),
                       f"{where}.pbrMetallicRoughness.roughnessFactor", 1.0, 0, 1)
    emissive = unit(numbers(mat.emissiveFactor, 3, f"{where}.emissiveFactor", (0, 0, 0)),
                    f"{where}.emissiveFactor")
    strength_ext = table(table(mat.extensions, f"{where}.extensions").get(EMISSIVE_STRENGTH),
                         f"{where}.extensions.{EMISSIVE_STRENGTH}")
    strength = number(strength_ext.get("emissiveStrength"),
                      f"{where}.extensions.{EMISSIVE_STRENGTH}.emissiveStrength", 1.0, 0)
    alpha_mode = text(mat.alphaMode, f"{where}.alphaMode", "OPAQUE")
    if alpha_mode not in ALPHA_MODES:
        raise GltfError(f"{where}.alphaMode = {show(alpha_mode)} must be OPAQUE, MASK or BLEND")
    normal, occlusion = mat.normalTexture, mat.occlusionTexture
    return GltfMaterial(
        name=text(mat.name, f"{where}.name", "") or where,
        base_color=base,  # type: ignore[arg-type]
        metallic=metallic,
        roughness=roughness,
        base_color_texture=texture(doc, getattr(pbr, "baseColorTexture", None),
                                   f"{where}.pbrMetallicRoughness.baseColorTexture"),
        metallic_roughness_texture=texture(
            doc, getattr(pbr, "metallicRoughnessTexture", None),
            f"{where}.pbrMetallicRoughness.metallicRoughnessTexture"),
        normal_texture=texture(doc, normal, f"{where}.normalTexture"),
        # shadergen's bound on a normal map's scale (shadergen/maps.py MAP_PARAMS)
        normal_scale=number(getattr(normal, "scale", None), f"{where}.normalTexture.scale",
                            1.0, -1e6, 1e6),
        occlusion_texture=texture(doc, occlusion, f"{where}.occlusionTexture"),
        occlusion_strength=number(getattr(occlusion, "strength", None),
                                  f"{where}.occlusionTexture.strength", 1.0, 0, 1),
        emissive=tuple(e * strength for e in emissive),  # type: ignore[arg-type]
        emissive_texture=texture(doc, mat.emissiveTexture, f"{where}.emissiveTexture"),
        alpha_mode=alpha_mode,
        alpha_cutoff=number(mat.alphaCutoff, f"{where}.alphaCutoff", 0.5, 0, 1e6),
        double_sided=boolean(mat.doubleSided, f"{where}.doubleSided", False),
    )


def unit(values: tuple[float, ...], where: str) -> tuple[float, ...]:
    """``values``, each in [0, 1] as the spec requires of colour factors."""
    if not all(0 <= v <= 1 for v in values):
        raise GltfError(f"{where} = {list(values)} must hold numbers in [0, 1]")
    return values


def texture(doc: Document, info: Any, where: str) -> TextureRef | None:
    """A textureInfo read: its image, uv set, KHR_texture_transform and sampler."""
    if info is None or getattr(info, "index", None) is None:
        return None
    t, tex = item(doc.gltf.textures, info.index, f"{where}.index", "textures")
    if tex.source is None:
        doc.notes.append(f"texture {t} ({where}) has no source image (only an extension's,"
                         " which is not read): drawn without it")
        return None
    image = read_image(doc, integer(tex.source, f"texture {t}.source"), f"texture {t}.source")
    texcoord = integer(getattr(info, "texCoord", None), f"{where}.texCoord", default=0)
    ext = table(table(info.extensions, f"{where}.extensions").get(TRANSFORM),
                f"{where}.extensions.{TRANSFORM}")
    transform = uv_transform(ext, f"{where}.extensions.{TRANSFORM}")
    if "texCoord" in ext:
        texcoord = integer(ext["texCoord"], f"{where}.extensions.{TRANSFORM}.texCoord")
    if texcoord > 1:
        raise GltfError(f"{where} reads TEXCOORD_{texcoord}: only TEXCOORD_0 and "
                        "TEXCOORD_1 are read")
    return TextureRef(image, texcoord, transform, sampler(doc, tex.sampler, f"texture {t}"))


def uv_transform(ext: dict, where: str) -> np.ndarray:
    """KHR_texture_transform's matrix, translation @ rotation @ scale as the extension
    orders them. The rotation is the one the extension's example JSON needs and the
    Khronos sample viewer builds: ``[[c, s], [-s, c]]``, counter-clockwise in glTF's uv
    space, where v points down. The GLSL listing in the extension's README reads, as
    GLSL's column-major mat3, as the opposite rotation (KhronosGroup/glTF issue #1563)."""
    ox, oy = numbers(ext.get("offset"), 2, f"{where}.offset", (0, 0))
    r = number(ext.get("rotation"), f"{where}.rotation", 0.0)
    sx, sy = numbers(ext.get("scale"), 2, f"{where}.scale", (1, 1))
    translation = np.array([[1, 0, ox], [0, 1, oy], [0, 0, 1]], dtype=np.float64)
    c, s = math.cos(r), math.sin(r)
    rotation = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]], dtype=np.float64)
    scale = np.diag([sx, sy, 1.0])
    out = translation @ rotation @ scale
    out.setflags(write=False)
    return out


def sampler(doc: Document, s: Any, where: str) -> Sampler:
    if s is None:
        return Sampler()
    s, smp = item(doc.gltf.samplers, s, f"{where}.sampler", "samplers")
    at = f"sampler {s}"

    def enum(value: Any, name: str, allowed: tuple[int, ...], default: int) -> int:
        out = integer(value, f"{at}.{name}", default=default)
        if out not in allowed:
            raise GltfError(f"{at}.{name} = {out} must be one of "
                            f"{', '.join(map(str, allowed))}")
        return out

    return Sampler(enum(smp.wrapS, "wrapS", WRAPS, REPEAT),
                   enum(smp.wrapT, "wrapT", WRAPS, REPEAT),
                   enum(smp.magFilter, "magFilter", MAG_FILTERS, LINEAR),
                   enum(smp.minFilter, "minFilter", MIN_FILTERS, LINEAR_MIPMAP_LINEAR))
