"""A material's maps: textures beside Kd's that change a value per fragment (glTF's
normalTexture, metallicRoughnessTexture, emissiveTexture and occlusionTexture).

Each map is one row: the sampler it declares, its texture unit and colour space, and
what it changes (its texture unit is its place among the pair's textures, Kd's first). A map is part of a material's structure (it changes main's lines and the
interface); its image is a value, as Kd's texture is. It reaches a pair only where what it
changes does: a normal map where a lit term reads N, a metallic-roughness map where the
``metallic_roughness`` term is lit (or reflects an ambient light), an emissive map and
an occlusion map where an ambient light is in the set: the occlusion map scales the ambient
light's term alone (what the material reflects of it, never its emission).
"""

from __future__ import annotations

from dataclasses import dataclass

from .errors import UserError, show, type_name, unknown_name
from .params import Param


@dataclass(frozen=True)
class MapKind:
    name: str
    #: the sampler uniform
    uniform: str
    #: "srgb": decoded to linear by the sampler (a colour); "linear": as stored (data)
    colour_space: str
    meaning: str


MAPS: dict[str, MapKind] = {m.name: m for m in (
    MapKind("normal", "uNormalMap", "linear",
            "normal map: tangent-space normal in RGB as 0.5 + 0.5 n (+X along u, +Y along v)"),
    MapKind("metallic_roughness", "uMetallicRoughnessMap", "linear",
            "metallic-roughness map: roughness in G, metalness in B, times the factors"),
    MapKind("emissive", "uEmissiveMap", "srgb",
            "emissive map: Ka per fragment, times the emissive factor Ka"),
    MapKind("occlusion", "uOcclusionMap", "linear",
            "occlusion map: R scales the ambient light's term, 1 + strength (R - 1)"),
)}

#: the term a metallic-roughness map feeds
METALLIC_ROUGHNESS = "metallic_roughness"
#: the normal map's scale uniform (glTF's normalTexture.scale: x and y of the texel)
NORMAL_SCALE = "uNormalScale"
#: the maps' own values, declared as a module's are (a material's, as Ka, Kd, Ks)
MAP_PARAMS = {"normal_scale": Param("normal_scale", "float", 1.0, -1e6, 1e6,
                                    "normal map scale on the texel's x and y (glTF's "
                                    "normalTexture.scale; negative flips them)"),
              "occlusion_strength": Param("occlusion_strength", "float", 1.0, 0.0, 1.0,
                                          "how much of the occlusion map's darkening the "
                                          "ambient term takes (glTF's "
                                          "occlusionTexture.strength)")}
#: the occlusion map's strength uniform
OCCLUSION_STRENGTH = "uOcclusionStrength"


def check_maps(maps: object, argument: str) -> dict[str, str]:
    """``{map name: image}`` checked: known names, each image a non-empty path string."""
    if maps is None:
        return {}
    if not isinstance(maps, dict):
        raise UserError(f"{argument} = {show(maps)} must be a mapping of map name to image "
                        f"path ({', '.join(MAPS)}), not {type_name(maps)}")
    out = {}
    for name, image in maps.items():
        if not isinstance(name, str) or name not in MAPS:
            raise unknown_name("map", show(name) if not isinstance(name, str) else name, MAPS)
        if not isinstance(image, str) or not image or "\x00" in image:
            raise UserError(f"{argument}[{name!r}] = {show(image)} must be an image path "
                            "(a non-empty string)")
        out[name] = image
    return out


#: the texcoord streams a map may read: 0, the mesh's ``texcoords`` (Kd's texture's too), and
#: 1, its ``texcoords1`` (glTF's second set, or another KHR_texture_transform)
TEXCOORD_STREAMS = (0, 1)


def check_map_texcoords(texcoords: object, maps: dict[str, str],
                        argument: str) -> tuple[str, ...]:
    """``{map name: stream}`` checked (a map of the material's, a stream of
    TEXCOORD_STREAMS); returns the maps that read stream 1, in MAPS's order."""
    if texcoords is None:
        return ()
    if not isinstance(texcoords, dict):
        raise UserError(f"{argument} = {show(texcoords)} must be a mapping of map name to "
                        f"texcoord stream (0 or 1), not {type_name(texcoords)}")
    for name, stream in texcoords.items():
        if not isinstance(name, str) or name not in maps:
            raise UserError(f"{argument}: {show(name)} is not one of the material's maps "
                            f"({', '.join(maps) or 'it has none'})")
        if isinstance(stream, bool) or stream not in TEXCOORD_STREAMS:
            raise UserError(f"{argument}[{name!r}] = {stream!r} must be a texcoord "
                            "stream: 0 (texcoords) or 1 (texcoords1)")
    return tuple(name for name in MAPS if texcoords.get(name) == 1)


def structure_maps(maps: dict[str, str]) -> tuple[str, ...]:
    """The maps' names in the table's order: the structure's (and the key's) part."""
    return tuple(name for name in MAPS if name in maps)


#: the texture filters and wraps a sampler takes, by their manifest names (GL's, lower case)
MIN_FILTERS = ("nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
               "nearest_mipmap_linear", "linear_mipmap_linear")
MAG_FILTERS = ("nearest", "linear")
WRAPS = ("repeat", "clamp_to_edge", "mirrored_repeat")


@dataclass(frozen=True)
class Sampling:
    """How one texture of a material is sampled (glTF's sampler): a value, as its image
    is, so not in the structure. The defaults are the manifest's textures' own."""

    min_filter: str = "linear_mipmap_linear"
    mag_filter: str = "linear"
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"

    def __post_init__(self) -> None:
        for name, value, allowed in (("min_filter", self.min_filter, MIN_FILTERS),
                                     ("mag_filter", self.mag_filter, MAG_FILTERS),
                                     ("wrap_s", self.wrap_s, WRAPS),
                                     ("wrap_t", self.wrap_t, WRAPS)):
            if value not in allowed:
                raise unknown_name(f"texture {name}", str(value), allowed)

    @property
    def mipmaps(self) -> bool:
        return "mipmap" in self.min_filter


def check_sampling(sampling: object, argument: str) -> dict[str, Sampling]:
    """``{field: Sampling}``, field ``texture`` (Kd's) or a map's ``NAME_map``."""
    if sampling is None:
        return {}
    fields = ("texture", *(f"{name}_map" for name in MAPS))
    if not isinstance(sampling, dict) or not all(
            isinstance(k, str) and k in fields and isinstance(v, Sampling)
            for k, v in sampling.items()):
        raise UserError(f"{argument} = {show(sampling)} must map {', '.join(fields)} to "
                        "Sampling(...) values")
    return dict(sampling)
