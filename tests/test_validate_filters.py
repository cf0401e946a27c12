"""``validate --all`` narrowed by --diffuse, --specular, --light and --uses, and its count
of the pairs made with a loaded module (issue 23: the whole matrix or nothing)."""

from __future__ import annotations

import textwrap

import pytest

from shadergen import matrix, matrix_filter
from shadergen.cli import main
from shadergen.errors import UserError
from shadergen.registry import DEFAULT_REGISTRY as R

WRAP_PY = '''
    from shadergen import BrdfModule, Need, Param, register

    @register
    class Wrap(BrdfModule):
        name = "wrap"; title = "Wrap"; role = "diffuse"; function = "wrapDiffuse"
        needs = frozenset({Need.N, Need.L})
        params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)
'''
WRAP_GLSL = '''
    // Wrap lighting: light reaches past the terminator by `wrap`.
    float wrapDiffuse(vec3 N, vec3 L, float wrap)
    {
        return clamp((dot(N, L) + wrap) / (1.0 + wrap), 0.0, 1.0);
    }
'''


def _kept(**names: list[str]) -> list:
    keep = matrix_filter.only(R, **names)
    return [s for s in matrix.specs(R, ["glsl330"]) if keep.keeps(s, R)]


def test_each_filter_keeps_its_pairs_and_they_combine():
    every = list(matrix.specs(R, ["glsl330"]))
    lambert = _kept(diffuse=["lambert"])
    assert lambert and all(s.material.diffuse[0] == "lambert" for s in lambert)
    assert len(lambert) == sum(s.material.diffuse is not None
                               and s.material.diffuse[0] == "lambert" for s in every)
    unlit = _kept(diffuse=["none"], specular=["none"])
    assert unlit and all(s.material.diffuse is None and s.material.specular is None
                         for s in unlit)
    spheres = _kept(light=["sphere"])  # a kind is each of its forms
    assert {k for s in spheres for k, _ in s.lights if k.startswith("sphere")} \
        == {k for k in R.light_forms() if k.startswith("sphere")}
    karis = _kept(light=["sphere_karis"])
    assert karis and all(any(k == "sphere_karis" for k, _ in s.lights) for s in karis)
    both = _kept(diffuse=["lambert", "minnaert"], light=["spot"])
    assert both and all(s.material.diffuse[0] in ("lambert", "minnaert")
                        and any(k == "spot" for k, _ in s.lights) for s in both)
    toon = _kept(uses=["toon"])
    assert toon and all(s.material.quantizer == "toon" for s in toon)


def test_aliases_filter_as_their_modules():
    assert _kept(light=["point"]) == _kept(light=["positional"])
    assert _kept(specular=["ggx"]) == _kept(specular=["cook_torrance"])
    assert _kept(uses=["ggx"]) == _kept(specular=["cook_torrance"])


@pytest.mark.parametrize("names, said", [
    ({"diffuse": ["lamber"]}, "--diffuse: unknown diffuse 'lamber' (did you mean 'lambert'?)"),
    ({"specular": ["nope"]}, "--specular: unknown specular 'nope'"),
    ({"light": ["spott"]}, "--light: unknown light 'spott' (did you mean 'spot'?)"),
    ({"uses": ["wrap"]}, "--uses: unknown module 'wrap'"),
])
def test_an_unknown_name_names_the_flag(names, said):
    with pytest.raises(UserError) as exc:
        matrix_filter.only(R, **names)
    assert said in str(exc.value)


def test_a_loaded_module_is_counted_and_narrowed_to(tmp_path, capsys):
    """--module wrap.py --uses wrap: only the wrap pairs, and the summary says how many
    pairs of every form use it (highp, loops and mediump)."""
    (tmp_path / "wrap.py").write_text(textwrap.dedent(WRAP_PY))
    (tmp_path / "wrap.glsl").write_text(textwrap.dedent(WRAP_GLSL))
    flags = ["--uses", "wrap", "--specular", "none", "--light", "directional"]
    assert main(["validate", "--all", "--module", str(tmp_path / "wrap.py"), *flags,
                 "--target", "es300", "--no-progress"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    keep = matrix_filter.only(R, uses=["wrap"], specular=["none"], light=["directional"])
    pairs = [s for s in [*matrix.specs(R, ["es300"]), *matrix.loop_specs(R, ["es300"]),
                         *matrix.mediump_specs(R, ["es300"]),
                         *matrix.kd_source_specs(R, ["es300"])] if keep.keeps(s, R)]
    assert pairs and all(s.material.diffuse[0] == "wrap" for s in pairs)
    assert line.startswith("validate --all --specular none --light directional --uses wrap: ")
    assert f"; {len(pairs)} pairs of every form use a loaded module (wrap) in " in line


def test_the_built_ins_alone_say_nothing_of_loaded_modules(capsys):
    assert main(["validate", "--all", "--diffuse", "none", "--specular", "none", "--light",
                 "directional", "--target", "es100", "--no-progress"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert "loaded module" not in line and " 0 failed" in line
