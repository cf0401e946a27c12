"""The output stops at the largest float on every precision: a colour near GLSL's largest
float (3.4e38 is accepted) times a BRDF peak, or summed over an area light's samples,
overflows fp32 too, and an inf output turns into NaN in whatever tone-maps it. Before the
clamp on highp, a sphere, a rectangle and a tube of colour 3e38 drew inf (4 to 6 of these
fragments under Cook-Torrance or the tube's samples); a point light brings the same
product at a highlight's peak."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import compose, light, material
from shadergen.accuracy.cases import all_pairs
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.glsl import CONSTANTS_BY_NAME

#: GLSL's largest highp float (the scene files accept colours up to it)
HUGE = 3.0e38
CENTRE = (0.0, 0.0, -4.0)
LIGHTS = {
    "sphere": {"position": CENTRE, "radius": 0.5},
    "rect": {"position": CENTRE, "axis_u": (1.0, 0.0, 0.0), "axis_v": (0.0, 1.0, 0.0)},
    "tube_quad4": {"a": CENTRE, "b": (1.0, 0.0, -4.0), "radius": 0.5},
    "positional": {"position": CENTRE},
}


def test_every_precision_clamps_the_output():
    for target, prec in (("glsl330", "highp"), ("es300", "mediump"), ("es100", "highp")):
        one = compose(material("lambert"), {"directional": 1}, target, prec).fragment
        many = compose(material("lambert", "phong"), {"spot": 2}, target, prec).fragment
        assert ", MAX_VALUE), 1.0);" in one and "vec4(min(color, MAX_VALUE), 1.0)" in many
        assert f"MAX_VALUE = {CONSTANTS_BY_NAME['MAX_VALUE'].value(prec)}" in one


@pytest.mark.parametrize("kind", LIGHTS)
def test_a_colour_near_the_largest_float_stays_finite(gl, kind):
    rng = np.random.default_rng(3)
    P = f32(np.array(CENTRE) + rng.normal(size=(32, 3)))
    N = rng.normal(size=(32, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    groups = [Group(P, N, m, (light(kind, color=(HUGE,) * 3, **LIGHTS[kind]),))
              for m in all_pairs()]
    for out in ProbeCache(gl).evaluate(groups, "glsl330", "highp"):
        assert np.all(np.isfinite(out)) and np.all(out >= 0.0)


@pytest.mark.parametrize("pipeline, gbuffer", [("forward", "precise"), ("deferred", "precise"),
                                               ("deferred", "compact")])
def test_a_frame_of_huge_lights_is_finite(gl, pipeline, gbuffer):
    """A frame, forward and deferred (whose passes add up in a float target, 16F for the
    compact G-buffer: llvmpipe's blending keeps the sum of two passes at the largest
    float finite, so the copy into the framebuffer needs no clamp of its own here)."""
    import shadergen as s
    from shadergen.runtime.primitives import plane, uv_sphere
    from shadergen.runtime.render import render_linear
    from shadergen.runtime.scene import Scene
    from shadergen.scene_file import Camera

    # each at the largest float on its own: their sum overflows wherever two reach
    lights = s.LightSet((light("ambient", color=(HUGE,) * 3),
                         light("sphere", position=(0.0, 1.5, 1.0), radius=0.5, color=(HUGE,) * 3),
                         light("positional", position=(1.0, 1.0, 1.0), color=(HUGE,) * 3)))
    scene = Scene(gl, lights, Camera(position=(0.0, 2.0, 4.0)), pipeline=pipeline,
                  gbuffer=gbuffer)
    scene.add(uv_sphere(), material("lambert", "cook_torrance", ks=(1.0, 1.0, 1.0)))
    scene.add(plane(), material("oren_nayar", "blinn_phong"), np.diag([10.0, 1.0, 10.0, 1.0]))
    try:
        image = render_linear(scene, (64, 48), samples=0)
    finally:
        scene.release()
    # the compact G-buffer's lighting target is 16F: its sum stops at fp16's largest
    largest = 65504.0 if gbuffer == "compact" and pipeline == "deferred" else 1e38
    assert np.isfinite(image).all() and image.max() >= largest


@pytest.mark.parametrize("gbuffer, dtype, largest", [("precise", "f4", 3.4e38),
                                                      ("compact", "f2", 65504.0)])
def test_the_deferred_copy_stops_an_overflowed_sum_at_its_formats_largest(gl, gbuffer, dtype,
                                                                          largest):
    """The lighting passes add into an RGBA32F (precise) or RGBA16F (compact) image; a
    float16 blend past 65504 is +inf on a GPU that does not saturate (llvmpipe does). The
    copy pass stops it at the format's largest value: a lit image holding +inf comes out
    finite, and a normal value unchanged."""
    import moderngl

    from shadergen.runtime.deferred import copy_sources

    vertex, fragment = copy_sources(gbuffer)
    prog = gl.program(vertex_shader=vertex, fragment_shader=fragment)
    values = np.array([[np.inf, 1.0, 0.5, 1.0], [2.0, np.inf, 0.25, 1.0]] * 2)
    lit = gl.texture((2, 2), 4, values.astype("f4" if dtype == "f4" else "f2").tobytes(),
                     dtype=dtype)
    depth = gl.depth_texture((2, 2), np.zeros(4, dtype="f4").tobytes())
    depth.compare_func = ""
    out = gl.texture((2, 2), 4, dtype="f4")
    fbo = gl.framebuffer([out])
    try:
        fbo.use()
        gl.viewport = (0, 0, 2, 2)
        lit.use(0)
        depth.use(1)
        prog["uImage"] = 0
        prog["uDepth"] = 1
        gl.vertex_array(prog, []).render(moderngl.TRIANGLES, vertices=3)
        got = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype="f4").reshape(4, 4)
    finally:
        for obj in (fbo, out, depth, lit, prog):
            obj.release()
    assert np.isfinite(got).all(), got
    assert got[0, 0] == np.float32(largest) and got[1, 1] == np.float32(largest)
    assert got[0, 1] == 1.0 and got[1, 2] == 0.25  # below the clamp: as it was
