"""Light forms: ``unrolled``, ``loops``, ``loopsK`` (a loop of K lights per pass, the
remainder unrolled) and ``auto`` (by the cost model of shadergen/compose/forms.py).
The same image in every form; auto keeps the unrolled pairs (and keys) wherever the
model predicts their first draw within budget."""

from __future__ import annotations

import json
import re
from dataclasses import replace

import numpy as np
import pytest

import shadergen as s
from shadergen.compose import compose, forms
from shadergen.errors import UserError
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.runtime.primitives import uv_sphere
from shadergen.runtime.render import render_linear, to_8bit
from shadergen.runtime.scene import Scene
from shadergen.scene_file import Camera

LOOP = re.compile(r"for \(int i = 0; i < (\d+); (\+\+i|i \+= (\d+))\)")
MAT = s.material("oren_nayar", "cook_torrance", ks=(1.0, 1.0, 1.0))


def _threshold(structure) -> int:
    """The largest count of one incident kind auto still unrolls, from the model."""
    n = 1
    while forms.choose(structure, (("positional", n + 1),), "glsl330") == (False, 1):
        n += 1
    return n


@pytest.mark.parametrize("text", ["loops", "unrolled", "auto", "loops2", "loops64"])
def test_forms_that_parse(text):
    assert forms.parse_form(text) == text


@pytest.mark.parametrize("text", ["fast", "loops1", "loops65", "loops04x", "Loops", 3, None,
                                  "loops 4"])
def test_forms_that_do_not(text):
    with pytest.raises(UserError, match="is not a light form"):
        compose(MAT, {"positional": 2}, light_form=text)


def test_light_loops_is_the_older_spelling():
    lights = {"positional": 5}
    assert compose(MAT, lights, light_loops=True) is compose(MAT, lights, light_form="loops")
    assert compose(MAT, lights, light_loops=False) is compose(MAT, lights,
                                                              light_form="unrolled")


def test_auto_unrolls_what_the_model_allows_and_keeps_its_key():
    n = _threshold(MAT.structure)
    size = forms.code_size(MAT.structure, (("positional", n),), DEFAULT_REGISTRY)
    budget = forms.FIRST_DRAW_BUDGET / forms.PREDICTION_MARGIN
    assert forms.unrolled_first_draw(n, size) <= budget
    assert forms.unrolled_first_draw(n + 1, size) > budget
    within = compose(MAT, {"positional": n})
    assert within is compose(MAT, {"positional": n}, light_form="unrolled")
    assert not within.spec.light_loops and "-loops" not in within.name
    past = compose(MAT, {"positional": n + 1})
    assert past.spec.light_loops and past.spec.light_step == forms.LOOP_STEP
    assert past.name.endswith(f"-loops{forms.LOOP_STEP}")
    assert past is compose(MAT, {"positional": n + 1}, light_form=f"loops{forms.LOOP_STEP}")


def test_auto_keeps_the_reference_key_and_small_scenes_unrolled():
    assert compose(s.material("lambert"), {"directional": 1}, "glsl330").key == \
        "2747b3517da552b0"
    # fewer lights of each kind than a pass of auto's loop: nothing to loop over, so the
    # unrolled pair and key whatever the total
    few = {k: forms.LOOP_STEP - 1 for k in ("directional", "positional", "spot")}
    assert not compose(MAT, few).spec.light_loops


def test_a_loop_of_k_lights_then_the_remainder():
    pair = compose(MAT, {"positional": 11, "spot": 3}, light_form="loops4")
    assert LOOP.findall(pair.fragment) == [("8", "i += 4", "4")]  # spot (3 < 4) unrolled
    main = pair.fragment[pair.fragment.index("void main()"):]
    for k in (1, 2, 3):
        assert f"uPositionalPosition[i + {k}]" in main
    for index in (8, 9, 10):  # the remainder, after the loop
        assert f"uPositionalPosition[{index}]" in main
    assert "uPositionalPosition[11]" not in main and "uSpotPosition[2]" in main
    # the same interface as the unrolled pair
    unrolled = compose(MAT, {"positional": 11, "spot": 3}, light_form="unrolled")
    assert pair.uniforms == unrolled.uniforms
    manifest = json.loads(pair.manifest_json())
    assert manifest["light_loops"] is True


@pytest.mark.parametrize("target,precision", [("es100", "highp"), ("es100", "mediump"),
                                              ("es300", "mediump"), ("glsl330", "highp")])
def test_partial_loops_validate_with_glslang(target, precision):
    """GLSL ES 1.00's Appendix A: the counter steps by a constant, and indexes uniform
    arrays with constant-index expressions (i + k)."""
    from shadergen.glslang import validate_sources

    pair = compose(s.material("lambert", "phong", toon=True), {"directional": 2, "spot": 5},
                   target, precision, light_form="loops2", allow_over_limits=True)
    assert LOOP.search(pair.fragment)
    for result in validate_sources([("p.vert", pair.vertex), ("p.frag", pair.fragment)]):
        assert result.ok, result.messages


def _lights(n: int) -> s.LightSet:
    rng = np.random.default_rng(n)
    out = []
    for i in range(n):
        d = rng.normal(size=3)
        d[2] = abs(d[2]) + 0.5
        out.append(s.light("positional", position=tuple(2.5 * d / np.linalg.norm(d)),
                           color=tuple(rng.uniform(0.2, 1.5, 3))))
    return s.LightSet(tuple(out))


def _image(gl, lights, form, fragment=None):
    scene = Scene(gl, lights, Camera(position=(0.0, 0.0, 3.0), fov=45.0), light_form=form)
    scene.add(uv_sphere(segments=48, rings=24), MAT)
    try:
        if fragment is not None:  # a sabotaged copy of the pair, for this scene only
            binding = scene.objects[0].binding
            binding._pair = replace(binding.pair, fragment=fragment(binding.pair.fragment))
        return to_8bit(render_linear(scene, (64, 64), 0)).astype(np.int16)
    finally:
        scene.release()


@pytest.mark.parametrize("form", ["loops", "loops4", "loops3", "auto"])
def test_every_form_draws_the_unrolled_image(gl, form):
    """The lights are added in the same order in every form: a compiler may still
    contract a multiply-add differently (fp32's last bit), one 8-bit level at most."""
    lights = _lights(7)
    unrolled = _image(gl, lights, "unrolled")
    assert (unrolled.max(axis=2) > 8).mean() > 0.3  # most of the frame is lit
    assert int(np.abs(_image(gl, lights, form) - unrolled).max()) <= 1


def test_a_wrong_remainder_index_is_caught(gl):
    """Sabotage: loops4 over 7 lights whose remainder reads light 5's position for light
    4 must not pass the comparison."""
    lights = _lights(7)
    unrolled = _image(gl, lights, "unrolled")

    def shift(frag: str) -> str:
        at = frag.index("after the loop")
        assert "uPositionalPosition[4]" in frag[at:]
        return frag[:at] + frag[at:].replace("uPositionalPosition[4]", "uPositionalPosition[5]")

    assert int(np.abs(_image(gl, lights, "loops4", shift) - unrolled).max()) > 1


def test_scene_file_and_cli_forms(tmp_path):
    from shadergen.cli import main
    from shadergen.scene_file import load

    path = tmp_path / "s.toml"
    lights = "".join(f"[[lights]]\nkind = 'positional'\nposition = [{i}, 1, 2]\n"
                     for i in range(6))
    path.write_text(f"light_form = 'loops2'\n{lights}[[objects]]\nmesh = 'sphere'\n")
    assert load(path).light_form == "loops2"
    out = tmp_path / "out"
    assert main(["generate", str(path), "-o", str(out)]) == 0
    assert [p.name.endswith("-loops2.frag") for p in out.glob("*.frag")] == [True]
    assert main(["generate", str(path), "-o", str(out / "b"), "--light-form", "unrolled"]) == 0
    assert [p.name.endswith("__glsl330.frag") for p in (out / "b").glob("*.frag")] == [True]


@pytest.mark.parametrize("target", sorted(s.TARGETS))
def test_partial_loops_leave_nothing_inactive(gl, target):
    """GL introspection, as tests/test_leave_out_gl.py does for the matrix: every uniform
    a loopsK pair declares is active (each array element is read by the loop or by the
    remainder), and the linked arrays are as long as the light counts."""
    lights = {"directional": 2, "positional": 5} if target == "es100" else \
        {"directional": 3, "positional": 11, "spot": 6}
    pair = compose(s.material("lambert", "blinn_phong" if target != "es100" else None),
                   lights, target, light_form="loops2" if target == "es100" else "loops4")
    assert pair.spec.light_step > 1
    program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
    try:
        declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        assert declared == set(program)
        for kind, n in lights.items():
            name = DEFAULT_REGISTRY.light(kind).uniform_name("color")
            assert program[name].array_length == n
    finally:
        program.release()
