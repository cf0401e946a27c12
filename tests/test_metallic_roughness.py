"""glTF 2.0's metallic-roughness BRDF (materials/metallic_roughness.py): its float64
reference against a transcription of the specification's Appendix B written here apart from
the module (plain GGX D, the height-correlated Smith Vis, Schlick's F), its three forms'
relations, and the pair's leave-out (a coloured term: Kd is its base colour, no Ks)."""

from __future__ import annotations

import re

import numpy as np
import pytest

import shadergen as s
from shadergen.materials import MetallicRoughness

RNG = np.random.default_rng(25)
COUNT = 2000


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _samples() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Unit N, and L, V in N's upper hemisphere away from grazing (no clamp is reached);
    random base colours."""
    N = _unit(RNG.normal(size=(COUNT, 3)))

    def above() -> np.ndarray:
        v = _unit(RNG.normal(size=(COUNT, 3)))
        v = np.where((np.einsum("ij,ij->i", v, N) < 0)[:, None], -v, v)
        return _unit(v + 0.2 * N)

    return N, above(), above(), RNG.uniform(0.0, 1.0, (COUNT, 3))


def _appendix_b(N, L, V, base, roughness, metallic):
    """The specification's implementation notes, term by term: c_diff, F0, F, D, Vis."""
    H = _unit(L + V)
    nl, nv = np.einsum("ij,ij->i", N, L), np.einsum("ij,ij->i", N, V)
    nh, vh = np.einsum("ij,ij->i", N, H), np.einsum("ij,ij->i", V, H)
    a = roughness ** 2
    a2 = a * a
    c_diff = base * (1.0 - metallic)
    f0 = 0.04 * (1.0 - metallic) + base * metallic
    F = f0 + (1.0 - f0) * ((1.0 - np.abs(vh)) ** 5)[:, None]
    D = a2 / (np.pi * (nh * nh * (a2 - 1.0) + 1.0) ** 2)
    vis = 0.5 / (nl * np.sqrt(nv * nv * (1.0 - a2) + a2) + nv * np.sqrt(nl * nl * (1.0 - a2) + a2))
    f = (1.0 - F) * c_diff / np.pi + F * (D * vis)[:, None]
    return f * nl[:, None]


@pytest.mark.parametrize("roughness", [0.1, 0.5, 1.0])
@pytest.mark.parametrize("metallic", [0.0, 1.0])
def test_definition_and_implementation_notes_agree_at_metallic_0_and_1(roughness, metallic):
    N, L, V, base = _samples()
    ours = MetallicRoughness.reference(N, L, V, roughness=roughness, metallic=metallic,
                                       base=base, options={"combine": "mix"})
    theirs = _appendix_b(N, L, V, base, roughness, metallic)
    # two float64 evaluations of one formula (D in Filament's form against the plain one):
    # a few ulps, scaled by the largest value
    np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-12 * np.abs(theirs).max())
    notes = MetallicRoughness.reference(N, L, V, roughness=roughness, metallic=metallic,
                                        base=base, options={"combine": "lerp_f0"})
    np.testing.assert_allclose(notes, theirs, rtol=1e-9, atol=1e-12 * np.abs(theirs).max())


def test_the_transcription_catches_a_channel_mix_up():
    """The comparison above fails on a sabotaged input: the base colour's channels turned."""
    N, L, V, base = _samples()
    ours = MetallicRoughness.reference(N, L, V, roughness=0.5, metallic=1.0, base=base[:, ::-1])
    theirs = _appendix_b(N, L, V, base, 0.5, 1.0)
    assert not np.allclose(ours, theirs, rtol=1e-9)


def test_the_definition_is_linear_in_metallic():
    """mix(dielectric, metal, metallic): every metallic between is the weighted mean of the
    two ends (the implementation notes' form is not: its F0 and c_diff both move)."""
    N, L, V, base = _samples()
    m = RNG.uniform(0.0, 1.0, COUNT)

    def f(combine, metallic):
        return MetallicRoughness.reference(N, L, V, roughness=0.4, metallic=metallic,
                                           base=base, options={"combine": combine})

    mixed = (1.0 - m)[:, None] * f("mix", 0.0) + m[:, None] * f("mix", 1.0)
    np.testing.assert_allclose(f("mix", m), mixed, rtol=1e-12, atol=1e-15)
    assert not np.allclose(f("lerp_f0", m), mixed, rtol=1e-3)


def test_filament_leaves_out_only_the_diffuse_fresnel():
    """Filament's form is the implementation notes' plus F c_diff / pi N.L: at normal
    incidence on a dielectric (V = H = N), F = 0.04 and its diffuse is 1 / 0.96 brighter."""
    N, L, V, base = _samples()
    three = MetallicRoughness.reference(N, L, V, roughness=0.6, metallic=0.0, base=base,
                                        options={"combine": "filament"})
    notes = MetallicRoughness.reference(N, L, V, roughness=0.6, metallic=0.0, base=base,
                                        options={"combine": "lerp_f0"})
    H = _unit(L + V)
    F = 0.04 + 0.96 * (1.0 - np.einsum("ij,ij->i", V, H)) ** 5
    nl = np.einsum("ij,ij->i", N, L)
    np.testing.assert_allclose(three - notes, (F * nl / np.pi)[:, None] * base, rtol=1e-9,
                               atol=1e-15)


def test_a_pair_reads_kd_as_its_base_colour_and_declares_no_ks():
    m = s.material(None, "metallic_roughness", kd=(0.9, 0.5, 0.2), metallic=0.3, roughness=0.5)
    pair = s.compose(m, s.LightSet([s.light("directional")]))
    names = {u.name for u in pair.uniforms}
    assert "uKd" in names and "uKs" not in names, names
    # the base colour is the argument after the view struct (L: the light's direction)
    code = " ".join(pair.fragment.split())
    assert re.search(r"metallicRoughness\(N, \w+, V, H, cookTorranceView\([^()]*\), uKd, ",
                     code), code
    textured = s.compose(s.material(None, "metallic_roughness", kd_source="texture"),
                         s.LightSet([s.light("directional")]))
    assert {"uKdMap"} <= {u.name for u in textured.uniforms}
    assert "vTexcoord" in {v.name for v in textured.varyings}


def test_two_factor_sets_share_one_program():
    lights = s.LightSet([s.light("positional")])
    a = s.compose(s.material(None, "metallic_roughness", metallic=0.0, roughness=0.2), lights)
    b = s.compose(s.material(None, "metallic_roughness", metallic=1.0, roughness=0.9,
                             kd=(0.1, 0.2, 0.3)), lights)
    assert a.key == b.key and a.fragment == b.fragment


def test_toon_is_refused_with_a_coloured_term():
    """toon steps a float S; glTF's BRDF returns its own colour: one line, from material()
    and from a structure composed directly."""
    with pytest.raises(s.UserError, match="returns its own colour"):
        s.material(None, "metallic_roughness", toon="toon")
    from shadergen.material import MaterialStructure

    term = ("metallic_roughness", MetallicRoughness.resolve_options(None))
    with pytest.raises(s.UserError, match="returns its own colour"):
        s.compose(MaterialStructure(None, term, "toon", "uniform"),
                  s.LightSet([s.light("directional")]))
