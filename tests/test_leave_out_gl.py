"""Leave-out, checked by the driver: link every pair of the variant matrix in a real GL
context (Mesa llvmpipe through EGL) and require every uniform and attribute that the
source declares to be active in the linked program. GL drops unused declarations from
its lists, so a declared-but-inactive name is something the scene did not need."""

from __future__ import annotations

import pytest

from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.matrix import light_subsets, specs, term_choices
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.targets import TARGETS
from tiers import targets


def expected_lit(with_variants: bool = True, counts: tuple[int, ...] = (1, 3)) -> int:
    """The pairs of one target's matrix that light something, derived from the registry:
    every structure x light set, less the structures with no BRDF under light sets with
    no ambient light (the composer refuses those as unlit); a coloured specular term
    (metallic-roughness) has no toon form."""
    r = DEFAULT_REGISTRY
    diffuse, specular = term_choices(r.diffuse, with_variants), term_choices(r.specular,
                                                                             with_variants)
    toon = 1 + len(r.quantizers)
    coloured = sum(1 for t in specular if t is not None and r.specular[t[0]].coloured())
    structures = len(diffuse) * ((len(specular) - coloured) * toon + coloured)
    sets = light_subsets(r, counts)
    dark = [ls for ls in sets if not any(r.light(k).ambient for k, _ in ls)]
    return structures * len(sets) - toon * len(dark)


# the whole matrix, linked in GL: full tier (the fast tier links every module's set:
# tests/test_every_module.py)
@pytest.mark.full
@pytest.mark.parametrize("target", sorted(TARGETS))
def test_every_declaration_is_active(gl, composed_matrix, target):
    checked = 0
    problems = []
    for pair in composed_matrix.pairs(target):
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        try:
            active = set(program)
        finally:
            program.release()
        declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        if declared - active:
            problems.append(f"{pair.name}: inactive {sorted(declared - active)}")
        if active - declared:
            problems.append(f"{pair.name}: undeclared in the manifest {sorted(active - declared)}")
        checked += 1
    assert not problems, "\n".join(problems[:20])
    assert checked == expected_lit()


@pytest.mark.parametrize("target", targets())
@pytest.mark.parametrize("kd_source", ["texture", "vertex"])
def test_kd_sources_are_active_too(gl, target, kd_source):
    import shadergen as s

    for diffuse in s.DEFAULT_REGISTRY.diffuse:
        for lights in ({"directional": 1}, {"ambient": 1, "spot": 3}, {"ambient": 2}):
            mat = s.material(diffuse, "blinn_phong", kd_source=kd_source)
            pair = compose(mat, lights, target)
            program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
            active = set(program)
            program.release()
            declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
            assert declared == active, pair.name
            lit = lights != {"ambient": 2}
            wanted = {"texture": {"aTexcoord", "uKdMap"}, "vertex": {"aColor"}}[kd_source]
            assert (wanted <= declared) == lit, pair.name


@pytest.mark.full
def test_mediump_pairs_declare_only_what_is_active(gl, composed_matrix):
    """The ES targets' mediump pairs (fp16 guard values, *_mediump.glsl parts): same check."""
    checked, problems = 0, []
    es = [t for t, target in TARGETS.items() if target.es]
    for pair in (p for t in es for p in composed_matrix.pairs(t, "mediump")):
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        active = set(program)
        program.release()
        declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        if declared != active:
            problems.append(f"{pair.name}: {sorted(declared ^ active)}")
        checked += 1
    assert not problems, "\n".join(problems[:20])
    assert checked == len(es) * expected_lit(counts=(1,))


@pytest.mark.full
def test_light_loop_pairs_declare_only_what_is_active(gl, composed_matrix):
    """The loop form indexes the same uniform arrays with its counter: every element
    stays active (GL counts an array active when any index may be read)."""
    checked, problems = 0, []
    for pair in (p for t in ("glsl330", "glsl450") for p in composed_matrix.pairs(t, "loops")):
        assert ("for (int i = 0;" in pair.fragment) is pair.spec.light_loops, pair.name
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        active = {name: program[name] for name in program}
        program.release()
        declared = {v.name: v for v in pair.uniforms} | {v.name: v for v in pair.attributes}
        if set(declared) != set(active):
            problems.append(f"{pair.name}: {sorted(set(declared) ^ set(active))}")
        for name, v in declared.items():
            length = getattr(active.get(name), "array_length", 1)
            if name in active and v.array and length != v.array:
                problems.append(f"{pair.name}: {name} has {length} active elements")
        checked += 1
    assert not problems, "\n".join(problems[:20])
    # (diffuse x specular choices in their default variants, less none + none) x toon on
    # and off (a coloured specular term: off only) x the light subsets at 3 per kind x 2
    # targets, from the registry
    r = DEFAULT_REGISTRY
    diffuse, specular = term_choices(r.diffuse, False), term_choices(r.specular, False)
    coloured = sum(1 for t in specular if t is not None and r.specular[t[0]].coloured())
    structures = (len(diffuse) * (len(specular) - coloured) - 1) * (1 + len(r.quantizers)) \
        + len(diffuse) * coloured
    assert checked == structures * len(light_subsets(r, (3,))) * 2


@pytest.mark.parametrize("target", targets())
def test_map_structures_declare_only_what_is_active(gl, target):
    """Every structure validate --all checks the maps on (matrix_materials.map_structures), under
    light sets that light it with and without an ambient light, and under an ambient light
    alone: what the pair declares is active, and each map's sampler is there exactly where
    its value is read (plan.reaching_maps' rule: a lit term for the normal map, the
    metallic-roughness term lit or under an ambient light (which its metallic scales) for
    its map, an ambient light for the emissive and occlusion maps)."""
    from shadergen.maps import MAPS
    from shadergen.matrix_materials import map_structures

    checked = 0
    for structure in map_structures():
        for lights in ({"directional": 1}, {"ambient": 1, "spot": 3}, {"ambient": 1}):
            pair = compose(structure, lights, target)
            program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
            active = set(program)
            program.release()
            declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
            assert declared == active, pair.name
            lit = lights != {"ambient": 1}
            ambient = "ambient" in lights
            mr = structure.specular is not None and structure.specular[0] == "metallic_roughness"
            reach = {"normal": lit, "metallic_roughness": lit or (ambient and mr),
                     "emissive": ambient, "occlusion": ambient}
            for name in structure.maps:
                assert (MAPS[name].uniform in declared) == reach[name], (pair.name, name)
            checked += 1
    assert checked == 3 * len(map_structures())
