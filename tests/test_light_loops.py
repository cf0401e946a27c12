"""``light_loops``: one ``for`` loop over the lights of a kind instead of one block per
light. The same uniforms, the same image, smaller code; off unless asked for."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest

import shadergen as s
from shadergen.compose import compose
from shadergen.runtime.primitives import uv_sphere
from shadergen.runtime.render import render_linear, to_8bit
from shadergen.runtime.scene import Scene
from shadergen.scene_file import Camera

MANY = {"ambient": 2, "directional": 3, "positional": 2, "spot": 4}
LOOP = re.compile(r"for \(int i = 0; i < (\d+); \+\+i\)")


def test_one_loop_per_incident_kind_with_two_or_more_lights():
    mat = s.material("lambert", "blinn_phong")
    loops = compose(mat, MANY, light_loops=True)
    unrolled = compose(mat, MANY, light_form="unrolled")
    assert LOOP.findall(loops.fragment) == ["3", "2", "4"]  # ambient lights add, no loop
    assert "[i]" in loops.fragment and "uSpotConeScale[3]" not in loops.fragment
    assert not LOOP.search(unrolled.fragment) and "uSpotConeScale[3]" in unrolled.fragment
    # the interface does not change: the same uniforms and attributes bind both
    assert loops.uniforms == unrolled.uniforms and loops.attributes == unrolled.attributes
    # the vertex shader differs only in the key on its comment line
    assert loops.vertex.replace(loops.key, unrolled.key) == unrolled.vertex
    assert loops.key != unrolled.key and loops.name == unrolled.name + "-loops"
    assert json.loads(loops.manifest_json())["light_loops"] is True


def test_nothing_to_loop_is_the_unrolled_pair():
    """One light per kind (or only ambient lights): the flag changes nothing, so it
    changes neither the source nor the key."""
    mat = s.material("oren_nayar", "cook_torrance")
    for lights in ({"positional": 1, "spot": 1}, {"ambient": 3, "directional": 1}):
        a, b = compose(mat, lights, light_loops=True), compose(mat, lights)
        assert a is b and not a.spec.light_loops


TARGET_PRECISIONS = [(t, "highp") for t in sorted(s.TARGETS)] + [
    (t, "mediump") for t in sorted(s.TARGETS) if s.TARGETS[t].es]


@pytest.mark.parametrize("target,precision", TARGET_PRECISIONS)
@pytest.mark.parametrize("diffuse,specular", [("oren_nayar", "phong"),
                                              ("lambert", "cook_torrance"),
                                              ("minnaert", "blinn_phong")])
def test_loops_validate_with_glslang(target, precision, diffuse, specular):
    """GLSL ES 1.00 allows a loop only with constant bounds, and indexes uniform arrays
    only with its counter (its Appendix A): the loop keeps to both, in every dialect and,
    on the ES targets, with the mediump snippets too."""
    from shadergen.glslang import validate_sources

    pair = compose(s.material(diffuse, specular, toon=True), MANY, target, precision,
                   light_loops=True, allow_over_limits=True)
    assert LOOP.search(pair.fragment)
    for result in validate_sources([("p.vert", pair.vertex), ("p.frag", pair.fragment)]):
        assert result.ok, result.messages


MATERIALS = [s.material("lambert", "blinn_phong", ks=(0.5, 0.5, 0.5)),
             s.material("oren_nayar", "cook_torrance", ks=(1.0, 1.0, 1.0)),
             s.material("lambert", "phong", toon=True, ks=(0.6, 0.6, 0.6))]


@pytest.mark.parametrize("mat", MATERIALS, ids=["blinn_phong", "cook_torrance", "toon"])
def test_loop_and_unrolled_draw_the_same_image(gl, mat):
    """Each light runs the same operations in the same order either way, and the sum
    adds the lights in the same order; a compiler may still contract a multiply-add
    differently in the two (fp32's last bit), which moves an 8-bit level by at most 1."""
    lights = s.LightSet((
        s.light("ambient", color=(0.05, 0.05, 0.05)),
        s.light("directional", direction=(1.0, 1.0, 1.0), color=(0.5, 0.4, 0.3)),
        s.light("directional", direction=(-1.0, 0.5, 1.0), color=(0.2, 0.3, 0.5)),
        s.light("positional", position=(1.5, 1.0, 2.0), color=(3.0, 3.0, 3.0)),
        s.light("positional", position=(-1.5, -1.0, 2.0), color=(1.0, 2.0, 3.0)),
        s.light("spot", position=(0.0, 2.5, 2.0), direction=(0.0, -2.5, -2.0),
                angle_min=15.0, angle_max=25.0, color=(4.0, 3.0, 2.0)),
        s.light("spot", position=(2.5, 0.0, 2.0), direction=(-2.5, 0.0, -2.0),
                angle_min=20.0, angle_max=20.0, color=(2.0, 3.0, 4.0)),
    ))
    camera = Camera(position=(0.0, 0.0, 3.0), fov=45.0)
    images = []
    for loops in (False, True):
        scene = Scene(gl, lights, camera, light_loops=loops)
        scene.add(uv_sphere(segments=48, rings=24), mat)
        try:
            pair = scene.objects[0].binding.pair
            assert bool(LOOP.search(pair.fragment)) is loops
            images.append(to_8bit(render_linear(scene, (64, 64), 0)).astype(np.int16))
        finally:
            scene.release()
    unrolled, looped = images
    assert (unrolled.max(axis=2) > 8).mean() > 0.3  # most of the frame is lit
    assert int(np.abs(unrolled - looped).max()) <= 1


def test_generate_writes_the_loop_form(tmp_path):
    done = subprocess.run([sys.executable, "-m", "shadergen", "generate", "--specular",
                           "blinn_phong", "--light", "positional=3", "--light-loops", "-o",
                           str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    frag = next(tmp_path.glob("*-loops.frag")).read_text()
    assert LOOP.findall(frag) == ["3"]
    manifest = json.loads(next(tmp_path.glob("*-loops.json")).read_text())
    assert manifest["light_loops"] is True and manifest["lights"] == {"positional": 3}


def test_view_terms_are_computed_once_before_the_loop():
    """Mesa moves nothing out of a loop: the BRDFs' light-independent terms are computed
    in main() before it. Unrolled, shade() calls the view functions itself."""
    mat = s.material("oren_nayar", "cook_torrance")
    looped = compose(mat, {"positional": 8}, light_loops=True).fragment
    main = looped[looped.index("void main()"):]
    for line in ("OrenNayarView viewOrenNayar = orenNayarView(N, V, uOrenNayarSigma2);",
                 "CookTorranceView viewCookTorrance = cookTorranceView(N, V, "
                 "uCookTorranceRoughness);"):
        assert 0 <= main.index(line) < main.index("for (")
    assert "(uKd * orenNayar(N, L, viewOrenNayar) + uKs * cookTorrance(N, L, V, H, viewCookTorrance, uCookTorranceF0))" in " ".join(main.split())  # long lines are wrapped
    unrolled = compose(mat, {"positional": 8}, light_form="unrolled").fragment
    assert "viewOrenNayar" not in unrolled
    assert "orenNayar(N, L, orenNayarView(N, V, uOrenNayarSigma2))" in unrolled
