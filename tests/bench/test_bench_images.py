"""The three contenders of each scene draw the same image: the hand-written pair and
the über-shader are only fair comparisons if they compute what the generated pair does."""

from __future__ import annotations

import numpy as np
import pytest

import shadergen as sg
from bench import uber
from bench.draw import Bench, Contender, scene_uniforms
from bench.run import contenders
from bench.scenes import SCENES

SIZE = (48, 48)


@pytest.fixture(scope="module")
def bench(gl):
    b = Bench(gl, SIZE)
    yield b
    b.release()


@pytest.mark.parametrize("framing", ["whole", "fill"])
@pytest.mark.parametrize("scene", SCENES, ids=lambda s: s.slug)
def test_contenders_agree_within_one_level(bench, scene, framing):
    values = scene_uniforms(scene, framing)
    default_target = sg.compose(scene.material, scene.lights)  # glsl330, as users get it
    images = {c.name: bench.image(c, values) for c in contenders(scene)}
    images["generated glsl330"] = bench.image(
        Contender("generated glsl330", default_target.vertex, default_target.fragment), values)
    reference = images["generated"].astype(np.int16)
    lit = (reference.max(axis=2) > 8).mean()
    assert lit > 0.3, f"only {lit:.0%} of the pixels are lit: the comparison would be empty"
    for name, img in images.items():
        worst = int(np.abs(img.astype(np.int16) - reference).max())
        assert worst <= 1, f"{name} differs from the generated pair by {worst}/255"


def test_scenes_draw_different_images(bench):
    """The comparison is not vacuous: each scene's picture is its own."""
    images = [bench.image(contenders(s)[1], scene_uniforms(s, "whole")) for s in SCENES]
    for i in range(len(images)):
        for j in range(i + 1, len(images)):
            assert np.abs(images[i].astype(int) - images[j]).max() > 16


def test_uber_switches_follow_the_structure():
    scene = SCENES[2]  # Oren-Nayar + Cook-Torrance, one light of each kind
    assert uber.switches(scene.material, scene.lights) == {
        "uDiffuseModel": 3, "uSpecularModel": 3, "uToon": 0, "uAmbientCount": 1,
        "uDirectionalCount": 1, "uPositionalCount": 1, "uSpotCount": 1}
    assert uber.switches(SCENES[4].material, SCENES[4].lights)["uToon"] == 1


def test_uber_refuses_what_it_cannot_draw():
    many = sg.LightSet(tuple(sg.light("positional") for _ in range(uber.MAX_LIGHTS + 1)))
    with pytest.raises(ValueError, match="at most"):
        uber.switches(sg.material("lambert"), many)
    exact = sg.material("lambert", "cook_torrance", specular_options={"fresnel": "exact"})
    with pytest.raises(ValueError, match="default variants"):
        uber.switches(exact, SCENES[0].lights)
