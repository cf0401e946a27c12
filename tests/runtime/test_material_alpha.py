"""A material's alpha mode drawn (material.ALPHA_MODES, glTF's alphaMode): a mask's
cutoff against the base colour's alpha times its texture's, and blended objects drawn
after the others, back to front, over what is drawn. Planes facing the camera under a
light along the view, so each plane's colour is its formula exactly (helpers.TOL)."""

from __future__ import annotations

import numpy as np
import pytest

import shadergen as s
from shadergen.compose import compose
from shadergen.runtime import primitives
from shadergen.runtime.transforms import model_matrix
from shadergen.scene_file import Camera

from .helpers import TOL, draw8, make_scene

CAMERA = Camera(position=(0.0, 0.0, 4.0), fov=40.0)
SIZE = (32, 32)
LIGHT = s.light("directional", direction=(0.0, 0.0, 1.0), color=(1.0, 1.0, 1.0))


def _facing(z: float = 0.0) -> np.ndarray:
    return model_matrix((0.0, 0.0, z), (90.0, 0.0, 0.0))


def test_a_mask_discards_below_its_cutoff(ctx, tmp_path):
    from PIL import Image

    # the left half's alpha 0.25, the right half's 0.75 (the plane's u runs along +x)
    image = np.zeros((4, 4, 4), np.uint8)
    image[..., :3] = 255
    image[:, :2, 3], image[:, 2:, 3] = 64, 191
    Image.fromarray(image, "RGBA").save(tmp_path / "a.png")

    for alpha, cutoff, left, right in ((1.0, 0.5, False, True), (0.5, 0.3, False, True),
                                       (1.0, 0.2, True, True), (0.3, 0.5, False, False)):
        mat = s.material("lambert", texture=str(tmp_path / "a.png"), alpha_mode="mask",
                         alpha=alpha, alpha_cutoff=cutoff)
        img = draw8(make_scene(ctx, [LIGHT], CAMERA,
                               [(primitives.plane(size=1.5), mat, _facing())]), SIZE)
        # 0.25 alpha x the factor against the cutoff: discarded shows the black background
        for (x, kept) in ((11, left), (20, right)):
            assert img[16, x] == pytest.approx([1.0] * 3 if kept else [0.0] * 3, abs=TOL), \
                (alpha, cutoff, x)


def test_blended_objects_are_drawn_back_to_front_over_the_rest(ctx):
    red = s.material("lambert", kd=(1.0, 0.0, 0.0))
    green = s.material("lambert", kd=(0.0, 1.0, 0.0), alpha_mode="blend", alpha=0.25)
    blue = s.material("lambert", kd=(0.0, 0.0, 1.0), alpha_mode="blend", alpha=0.5)
    plane = primitives.plane(size=1.5)
    # added nearest first: the frame must sort them (blue nearest, then green, then red)
    scene = make_scene(ctx, [LIGHT], CAMERA, [(plane, blue, _facing(1.0)),
                                              (plane, green, _facing(0.5)),
                                              (plane, red, _facing(0.0))])
    img = draw8(scene, SIZE)
    under = 0.25 * np.array([0.0, 1.0, 0.0]) + 0.75 * np.array([1.0, 0.0, 0.0])
    expected = 0.5 * np.array([0.0, 0.0, 1.0]) + 0.5 * under
    assert img[16, 16] == pytest.approx(expected, abs=2 * TOL)  # two blends: two roundings
    # drawn in the order given (blue first), the green would be blended over the blue
    wrong = 0.25 * np.array([0.0, 1.0, 0.0]) + 0.75 * (0.5 * np.array([0.0, 0.0, 1.0])
                                                      + 0.5 * np.array([1.0, 0.0, 0.0]))
    assert np.max(np.abs(img[16, 16] - wrong)) > 10 * TOL


def test_a_blended_object_does_not_hide_what_is_behind_it(ctx):
    """A blended plane in front, drawn before an opaque one behind it would be if it wrote
    depth: the opaque plane still shows through it (blended objects write no depth and come
    after the opaque ones)."""
    front = s.material("lambert", kd=(0.0, 0.0, 1.0), alpha_mode="blend", alpha=0.5)
    back = s.material("lambert", kd=(1.0, 0.0, 0.0))
    plane = primitives.plane(size=1.5)
    img = draw8(make_scene(ctx, [LIGHT], CAMERA, [(plane, front, _facing(0.5)),
                                                  (plane, back, _facing(0.0))]), SIZE)
    assert img[16, 16] == pytest.approx([0.5, 0.0, 0.5], abs=TOL)


def test_alpha_uniforms_reach_only_the_modes_that_read_them(ctx):
    def declared(mat) -> set[str]:
        pair = compose(mat, [LIGHT])
        prog = ctx.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        try:
            active = set(prog)
        finally:
            prog.release()
        assert active == {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        return active

    assert not {"uAlpha", "uAlphaCutoff"} & declared(s.material("lambert"))
    assert {"uAlpha", "uAlphaCutoff"} <= declared(s.material("lambert", alpha_mode="mask"))
    blend = declared(s.material("lambert", alpha_mode="blend"))
    assert "uAlpha" in blend and "uAlphaCutoff" not in blend
    # Kd's texture is sampled for alpha even where nothing reads Kd (an ambient light alone)
    unlit = compose(s.material("lambert", texture="kd.png", alpha_mode="mask"),
                    [s.light("ambient")])
    assert {"uKdMap", "aTexcoord"} <= {v.name for v in unlit.uniforms + unlit.attributes}
