"""What a spec needs: its modules, and the quantities they read at the fragment.

Requirements propagate backwards from the terms used (docs/design.md's leave-out
table): a light no BRDF consumes is left out whole, H brings L and V, V brings
the position varying.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import UserError
from ..maps import METALLIC_ROUGHNESS
from ..material import KD_COLOURED, KD_TEXTURED
from ..modules import BrdfModule, LightModule, Need, QuantizerModule
from ..registry import Registry
from .spec import PairSpec


@dataclass(frozen=True)
class Plan:
    spec: PairSpec
    diffuse: type[BrdfModule] | None
    specular: type[BrdfModule] | None
    diffuse_options: tuple[tuple[str, str], ...]
    specular_options: tuple[tuple[str, str], ...]
    quantizer: type[QuantizerModule] | None
    #: every light kind of the spec that reaches the pair, with its count, in order
    lights: tuple[tuple[type[LightModule], int], ...]
    #: some incident light reaches a BRDF: only then are L and the BRDF code needed
    lit: bool
    needs: frozenset[Need]
    #: the material's maps that reach the pair (shadergen/maps.py), in the table's order
    maps: tuple[str, ...] = ()

    @property
    def terms(self) -> tuple[type[BrdfModule], ...]:
        return tuple(t for t in (self.diffuse, self.specular) if t is not None)

    @property
    def incident(self) -> tuple[tuple[type[LightModule], int], ...]:
        return tuple((m, n) for m, n in self.lights if not m.ambient)

    @property
    def ambient(self) -> tuple[tuple[type[LightModule], int], ...]:
        return tuple((m, n) for m, n in self.lights if m.ambient)

    @property
    def extended(self) -> bool:
        """Some light is written apart per term or as a sum of samples: the BRDF is
        then written in place for each light, never as shade()."""
        return self.lit and any(m.samples or (m.specular_to_light is not None
                                              and takes_specular(self.specular))
                                for m, _ in self.incident)

    @property
    def reflects_ambient(self) -> type[BrdfModule] | None:
        """The coloured term that reflects the ambient lights by its own function
        (BrdfModule.ambient_function: metallic_roughness), where there are some; None
        where the ambient term is the course's Ka x the ambient colour."""
        s = self.specular
        return s if self.ambient and s is not None and s.ambient_function else None

    @property
    def uses_kd(self) -> bool:
        """A lit diffuse term, or a coloured term (its base colour is Kd) that is lit or
        reflects an ambient light."""
        coloured = self.specular is not None and self.specular.coloured()
        return (self.lit and (self.diffuse is not None or coloured)) \
            or self.reflects_ambient is not None

    @property
    def tangent_frame(self) -> bool:
        """A normal map reaches the pair in the mesh's frame (tangents and bitangents)."""
        return "normal" in self.maps and self.spec.material.tangent_frame

    @property
    def second_texcoords(self) -> bool:
        """A map that reaches the pair reads the mesh's second texcoord stream."""
        return any(name in self.spec.material.second_texcoords for name in self.maps)

    def texcoord(self, name: str) -> str:
        """The varying a map (or Kd's texture, ``texture``) reads its texcoords from."""
        return "vTexcoord1" if name in self.spec.material.second_texcoords else "vTexcoord"

    @property
    def vertex_colours(self) -> bool:
        return self.kd_source in KD_COLOURED

    @property
    def alpha_mode(self) -> str:
        """The material's alpha mode (material.ALPHA_MODES): not opaque, main reads alpha
        whether or not anything is lit (a masked or blended fragment covers by it)."""
        return self.spec.material.alpha_mode

    @property
    def alpha_texture(self) -> bool:
        """Alpha is read from Kd's texture (times uAlpha)."""
        return self.alpha_mode != "opaque" and self.spec.material.kd_source in KD_TEXTURED

    @property
    def samples_kd_map(self) -> bool:
        """The pair declares uKdMap: for Kd, or for alpha alone."""
        return self.kd_source in KD_TEXTURED or self.alpha_texture

    @property
    def kd_source(self) -> str | None:
        """Where Kd comes from, or None when no diffuse term is lit."""
        return self.spec.material.kd_source if self.uses_kd else None

    def loop(self, count: int) -> bool:
        """Whether ``count`` incident lights of a kind are written as one loop (with
        ``light_step`` lights per pass: only a kind with that many or more)."""
        return count >= max(2, self.spec.light_step) and self.spec.light_loops


def check_quantizer(quantizer: type[QuantizerModule] | None,
                    specular: type[BrdfModule] | None) -> None:
    """A quantizer steps a float D and S: a coloured term (its own colour) has no S."""
    if quantizer is not None and specular is not None and specular.coloured():
        raise UserError(f"{quantizer.name} steps a float D and S, but {specular.name} returns "
                        "its own colour (vec3): use it without toon")


def takes_specular(term: type[BrdfModule] | None) -> bool:
    """Whether a term takes an extended light's specular incidence (it has a lobe width)."""
    return term is not None and term.lobe_width is not None


def plan(spec: PairSpec, registry: Registry) -> Plan:
    m = spec.material
    diffuse = registry.brdf("diffuse", m.diffuse[0]) if m.diffuse else None
    specular = registry.brdf("specular", m.specular[0]) if m.specular else None
    quantizer = registry.quantizer(m.quantizer) if m.quantizer else None
    if not spec.lights:
        raise UserError("the light set is empty: add at least one light")
    check_quantizer(quantizer, specular)
    every = [(registry.light(kind), count) for kind, count in spec.lights]
    lit = any(not mod.ambient for mod, _ in every) and (diffuse or specular) is not None
    if not lit and not any(mod.ambient for mod, _ in every):
        kinds = ", ".join(kind for kind, _ in spec.lights)
        raise UserError(f"nothing would be lit: the material has no diffuse or specular term "
                        f"for the lights ({kinds}) and there is no ambient light")
    lights = tuple((mod, n) for mod, n in every if mod.ambient or lit)
    needs: set[Need] = set()
    for mod, _ in lights:
        needs |= mod.requires(specular=lit and takes_specular(specular))
    if lit:
        needs |= {Need.N, Need.L}
        for term in (diffuse, specular):
            if term is not None:
                needs |= term.requires()
        if quantizer is not None:
            needs |= quantizer.requires()
        reads_kd = diffuse is not None or (specular is not None and specular.coloured())
        if reads_kd and m.kd_source in KD_TEXTURED:
            needs.add(Need.TEXCOORD)
    ambient = any(mod.ambient for mod, _ in lights)
    if ambient and specular is not None and specular.ambient_function \
            and m.kd_source in KD_TEXTURED:
        needs.add(Need.TEXCOORD)  # its reflection of the ambient light reads Kd
    maps = reaching_maps(m.maps, lit, specular, ambient)
    # the first texcoord stream where Kd's texture or a map on it is read (a map on the
    # second one brings that stream in: Plan.second_texcoords)
    if any(name not in m.second_texcoords for name in maps) or (
            m.alpha_mode != "opaque" and m.kd_source in KD_TEXTURED):
        needs.add(Need.TEXCOORD)
    if "normal" in maps and m.tangent_frame:
        needs.add(Need.TANGENT)  # the mesh's frame: its tangents (and bitangents)
    elif "normal" in maps:
        # the tangent frame from screen-space derivatives of the position and texcoords
        needs.add(Need.POSITION)
    if Need.H in needs:
        needs |= {Need.L, Need.V}
    if Need.V in needs:
        needs.add(Need.POSITION)
    return Plan(spec, diffuse, specular, m.diffuse[1] if m.diffuse else (),
                m.specular[1] if m.specular else (), quantizer, lights, lit, frozenset(needs),
                maps)


def reaching_maps(maps: tuple[str, ...], lit: bool, specular: type[BrdfModule] | None,
                  ambient: bool) -> tuple[str, ...]:
    """The maps whose value some code reads: a normal map where a term is lit (it reads
    N), a metallic-roughness map where its term is lit or reflects an ambient light (its
    metallic), an emissive map where an ambient light brings Ka, an occlusion map where
    an ambient light's term is (shadergen/maps.py)."""
    reflects = ambient and specular is not None and bool(specular.ambient_function)
    reaches = {"normal": lit,
               METALLIC_ROUGHNESS: (lit or reflects) and specular is not None
               and specular.name == METALLIC_ROUGHNESS,
               "emissive": ambient, "occlusion": ambient}
    return tuple(name for name in maps if reaches[name])
