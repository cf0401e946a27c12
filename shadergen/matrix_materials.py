"""The material structures the variant matrix checks beside its terms: Kd from a
texture, from vertex colours and from their product, double-sided, the maps and their
texcoord streams, and the alpha modes (kd_source_specs; validate --all runs them with the
rest of matrix.py's pairs)."""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence

from .compose import PairSpec
from .maps import MAPS, METALLIC_ROUGHNESS
from .material import ALPHA_MODES, MaterialStructure
from .registry import DEFAULT_REGISTRY, Registry
from .targets import TARGETS


def kd_source_specs(registry: Registry = DEFAULT_REGISTRY,
                    targets: Sequence[str] | None = None) -> Iterator[PairSpec]:
    """Kd from a texture, from vertex colours and from their product, and a double-sided
    material (the normal turned towards a back face), on every target: each model that
    reads Kd (each diffuse
    term, and each coloured specular term, whose base colour Kd is: glTF's
    metallic-roughness) in its default variants, alone, under one directional light (these
    change main()'s Kd and N lines and the streams, not the lights' code). Then the maps
    (shadergen/maps.py): every non-empty subset of them on the metallic-roughness term,
    with Kd from its uniform and from a texture, one double-sided with every map, and a
    Lambert diffuse with a normal map, each of the two with a normal map in the mesh's
    tangent frame (Lambert's double-sided) and with maps on the second texcoord stream
    (metallic-roughness's normal and metallic-roughness maps; Lambert's normal map, alone
    there), and the mask and blend alpha modes on each of those two terms (alpha from Kd's
    texture, and from its uniform), under an ambient and a directional light (the emissive
    map needs the ambient's Ka)."""
    readers = [("diffuse", n) for n in registry.diffuse] + \
        [("specular", n) for n, m in registry.specular.items() if m.coloured()]
    for role, name in readers:
        term = (name, registry.brdf(role, name).resolve_options(None))
        for source, double_sided in (("texture", False), ("vertex", False),
                                     ("texture_vertex", False), ("uniform", True)):
            structure = MaterialStructure(term if role == "diffuse" else None,
                                          term if role == "specular" else None, None, source,
                                          double_sided)
            for target in targets or list(TARGETS):
                yield PairSpec(structure, (("directional", 1),), target, "highp")
    for structure in map_structures(registry):
        for target in targets or list(TARGETS):
            yield PairSpec(structure, (("ambient", 1), ("directional", 1)), target, "highp")


def map_structures(registry: Registry = DEFAULT_REGISTRY) -> list[MaterialStructure]:
    """The material structures kd_source_specs checks the maps and alpha modes on."""
    mr, out = registry.specular.get(METALLIC_ROUGHNESS), []
    if mr is not None:
        term = (mr.name, mr.resolve_options(None))
        for k in range(1, len(MAPS) + 1):
            for subset in itertools.combinations(MAPS, k):
                for source in ("uniform", "texture"):
                    out.append(MaterialStructure(None, term, None, source, False, subset))
        out.append(MaterialStructure(None, term, None, "texture", True, tuple(MAPS)))
        out += [MaterialStructure(None, term, None, "texture", False, (), mode)
                for mode in ALPHA_MODES[1:]]
        out.append(MaterialStructure(None, term, None, "texture", False, tuple(MAPS),
                                     tangent_frame=True))
        # the normal and metallic-roughness maps on the second texcoord stream
        out.append(MaterialStructure(None, term, None, "texture", False, tuple(MAPS),
                                     second_texcoords=("normal", METALLIC_ROUGHNESS)))
    if (lambert := registry.diffuse.get("lambert")) is not None:
        term = ("lambert", lambert.resolve_options(None))
        out.append(MaterialStructure(term, None, None, "uniform", False, ("normal",)))
        out.append(MaterialStructure(term, None, None, "uniform", True, ("normal",),
                                     tangent_frame=True))
        # a normal map on the second stream alone: no first stream at all
        out.append(MaterialStructure(term, None, None, "uniform", False, ("normal",),
                                     second_texcoords=("normal",)))
        out += [MaterialStructure(term, None, None, "uniform", False, (), mode)
                for mode in ALPHA_MODES[1:]]
    return out
