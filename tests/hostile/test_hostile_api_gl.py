"""Python API calls that reach a GL context with bad arguments: one UserError naming the
argument, not a TypeError from numpy or a moderngl error blamed on something else
(values are shown as errors.show writes them: lists, true)."""

from __future__ import annotations

import pytest

import shadergen as s
from shadergen.runtime.render import render_linear
from shadergen.runtime.scene import Scene

CALLS = {
    # size: a TypeError from unpacking or a moderngl error
    "size as text": ((("a", 5),), {}, "size = ['a', 5] must be (width, height)"),
    "size of floats": (((1.5, 5),), {}, "size = [1.5, 5] must be (width, height)"),
    "size as one number": ((32,), {}, "size = 32 must be (width, height)"),
    "size of a bool": (((True, 5),), {}, "size = [true, 5] must be (width, height)"),
    # samples: moderngl takes powers of two only ('the number of samples is invalid')
    "3 samples": (((8, 8),), {"samples": 3}, "--samples 3 must be 0, 1 or a power of two"),
    "samples = True": (((8, 8),), {"samples": True}, "samples = true must be a whole number"),
    "samples = 2.5": (((8, 8),), {"samples": 2.5}, "samples = 2.5 must be a whole number"),
}


@pytest.mark.parametrize("what", CALLS)
def test_render_linear_checks_its_arguments(gl, what):
    args, kwargs, expect = CALLS[what]
    scene = Scene(gl, [s.light("directional")])
    try:
        with pytest.raises(s.UserError) as info:
            render_linear(scene, *args, **kwargs)
    finally:
        scene.release()
    assert expect in str(info.value)


def test_powers_of_two_samples_still_draw(gl):
    scene = Scene(gl, [s.light("directional")])
    try:
        for samples in (0, 1, 2, 4):
            assert render_linear(scene, (8, 8), samples).shape == (8, 8, 3)
    finally:
        scene.release()


@pytest.mark.parametrize("pipeline", ["forward", "deferred"])
def test_a_kd_texture_without_an_image_is_a_user_error(gl, pipeline):
    """The CLI checks it in the scene file; through the API it was a ValueError."""
    from shadergen.runtime.primitives import uv_sphere

    scene = Scene(gl, [s.light("directional")], pipeline=pipeline)
    try:
        scene.add(uv_sphere(1.0, 8, 4), s.material("lambert", kd_source="texture"))
        with pytest.raises(s.UserError, match="kd_source = 'texture'.* but names no image"):
            render_linear(scene, (8, 8), 0)
    finally:
        scene.release()


def test_a_map_image_that_is_missing_is_one_line(gl, tmp_path):
    """A material whose normal map names no file: drawing it is the texture loader's one
    line naming the path (as a missing Kd texture is), not a GL error."""
    from shadergen.runtime.primitives import plane

    scene = Scene(gl, [s.light("directional")])
    try:
        scene.add(plane(), s.material(maps={"normal": str(tmp_path / "nowhere.png")}))
        with pytest.raises(s.UserError) as info:
            render_linear(scene, (8, 8))
    finally:
        scene.release()
    assert "texture not found" in str(info.value) and "nowhere.png" in str(info.value)
