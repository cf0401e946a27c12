"""Bounded lights (positional_windowed, spot_windowed): the API that makes them, the
keys of scenes without them, their range uniform left out elsewhere (GL introspection),
the window on the GPU against the float64 reference, and a sabotaged window that the
comparison must catch."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from shadergen.accuracy.check import Catalogue
from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.lightset import light
from shadergen.material import material
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.scene_file import load

BOUNDED = {"positional": "positional_windowed", "spot": "spot_windowed"}


@pytest.fixture(scope="module")
def probes(gl):
    from shadergen.accuracy.probe import ProbeCache

    return ProbeCache(gl)


@pytest.mark.parametrize("kind", sorted(BOUNDED))
def test_a_range_makes_the_bounded_kind(kind):
    assert light(kind).kind == kind
    bounded = light(kind, range=4.0)
    assert bounded.kind == BOUNDED[kind]
    assert bounded.params["range"] == 4.0
    assert light(BOUNDED[kind], range=4.0) == bounded
    assert DEFAULT_REGISTRY.light(BOUNDED[kind]).range_param == "range"
    assert DEFAULT_REGISTRY.light(kind).range_param == ""


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), "far"])
def test_a_range_must_be_positive(bad):
    with pytest.raises(UserError, match="range"):
        light("positional", range=bad)


def test_a_light_without_a_bounded_form_refuses_a_range():
    with pytest.raises(UserError, match="range"):
        light("directional", range=4.0)


def test_unbounded_scenes_keep_their_keys():
    lambert = material("lambert")
    assert compose(lambert, {"directional": 1}, "glsl330").key == "2747b3517da552b0"
    # a positional pair names nothing of the window
    pair = compose(material("lambert", "blinn_phong"), {"positional": 3, "spot": 2},
                   "glsl330")
    assert "Range" not in pair.fragment and "rangeWindow" not in pair.fragment
    assert not any("Range" in u.name for u in pair.uniforms)


def test_both_forms_in_one_pair_share_their_snippet_once():
    pair = compose(material("lambert", "blinn_phong"),
                   [light("positional"), light("positional", range=3.0),
                    light("spot", range=2.0)], "glsl330")
    for definition in ("vec3 positionalL(", "vec3 spotRadiance(", "float rangeWindow("):
        assert pair.fragment.count(definition) == 1, definition
    assert pair.name == ("lambert+blinn_phong__positional1+positional_windowed1+"
                         "spot_windowed1__glsl330")


@pytest.mark.parametrize("target", ["glsl330", "es300", "es100"])
@pytest.mark.parametrize("kind", sorted(BOUNDED))
def test_the_range_uniform_exists_only_in_the_bounded_form(gl, target, kind):
    mat = material("lambert", "blinn_phong")
    names = {}
    for k in (kind, BOUNDED[kind]):
        pair = compose(mat, {k: 2}, target)
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        try:
            names[k] = set(program)
        finally:
            program.release()
    prefix = DEFAULT_REGISTRY.light(BOUNDED[kind]).uniform_name("range")
    assert prefix in names[BOUNDED[kind]]
    assert not any("Range" in n for n in names[kind])
    # the bounded pair has exactly one uniform array more than the unbounded one
    assert len(names[BOUNDED[kind]]) == len(names[kind]) + 1


def test_scene_file_light_with_a_range(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text("""
[camera]
position = [0, 0, 5]
[[lights]]
kind = "positional"
position = [0, 2, 2]
range = 6
[[lights]]
kind = "spot"
position = [0, 3, 0]
[[objects]]
mesh = "sphere"
[objects.material]
diffuse = "lambert"
""")
    scene = load(path)
    assert [lt.kind for lt in scene.lights.lights] == ["positional_windowed", "spot"]


def _case(name: str, registry=DEFAULT_REGISTRY):
    from shadergen.accuracy.cases import catalogue

    return next(c for c in catalogue(registry) if c.name == name)


@pytest.mark.parametrize("kind", sorted(BOUNDED.values()))
def test_the_gpu_window_meets_the_reference(probes, kind):
    runner = Catalogue(probes)
    for case in (f"{kind}-at-range", f"{kind}-past-range", f"{kind}-range-0"):
        result = runner.run(_case(case), "glsl330", "highp")
        assert result.limit_gap == 0.0
        for model, c in result.by_material.items():
            assert c.nonfinite == 0 and c.ok, f"{case} {model}: {c.worst()}"


def test_reference_values():
    from shadergen.lights.bounded import window

    d = np.array([0.0, 1.0, 2.0, 3.0])
    # (1 - (d/2)^4)^2: 1, (15/16)^2, 0, 0
    assert np.allclose(window(d, 2.0), [1.0, (15 / 16) ** 2, 0.0, 0.0], rtol=0, atol=1e-15)
    # a range under 1 cm counts as 1 cm: finite, 0 past it
    w = window(np.array([0.0, 0.005, 0.02]), 1e-30)
    assert np.all(np.isfinite(w)) and w[0] == 1.0 and w[2] == 0.0


def test_a_sabotaged_window_is_caught(probes, tmp_path):
    """A positional_windowed whose GLSL forgets the window: the past-range case (the
    reference is 0 there) must fail the comparison."""
    from shadergen.lights.bounded import PositionalWindowed

    folder = DEFAULT_REGISTRY.light("positional").folder()
    for path in folder.glob("positional*.glsl"):
        shutil.copy(path, tmp_path / path.name)
    (tmp_path / "positional_windowed.glsl").write_text(
        "vec3 positionalWindowedRadiance(vec3 P, vec3 position, vec3 color, float range)\n"
        "{\n    return positionalRadiance(P, position, color);\n}\n")

    class Sabotaged(PositionalWindowed):
        snippet_dir = tmp_path

    registry = DEFAULT_REGISTRY.copy()
    # unchecked: its copy of positional.glsl defines what the built-in positional does,
    # which registration refuses (a pair with both would not compile); this case's pair
    # holds the sabotaged light alone
    registry.register(Sabotaged, check_glsl=False)
    result = Catalogue(probes).run(_case("positional_windowed-past-range", registry),
                                   "glsl330", "highp")
    assert not all(c.ok for c in result.by_material.values())
