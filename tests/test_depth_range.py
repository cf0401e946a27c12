"""A camera's near plane is refused where the depth buffer would lose the scene.

Window depth at a distance d is about 1 - near / d; the vertex shader's float32 z and the
24-bit depth buffer both keep 24 bits, so where 1 - depth falls to about 2^-24 a surface
rounds onto the far plane's depth and fails the depth test against the cleared 1.0 (a black
image, found by the hostile-input hunt). Scene files accept far / near up to 2^20
(MAX_DEPTH_RANGE): out to 0.8 far, 1 - depth is at least 2^-22.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import shadergen as s
from shadergen.errors import UserError
from shadergen.runtime.primitives import plane
from shadergen.runtime.render import render_linear
from shadergen.runtime.scene import Scene
from shadergen.scene_checks import MAX_DEPTH_RANGE, check_depth_range
from shadergen.runtime.view import Orbit
from shadergen.scene_file import Camera, parse

FAR = 100.0
#: the square's distance from the camera: 0.8 far, where the depth buffer has fewest steps
DISTANCE = 0.8 * FAR
FOV = 2.0
SIZE = 32  # pixels across the frame

LIGHTS = s.LightSet((s.light("directional", direction=(0.0, 0.0, 1.0), color=(1.0, 1.0, 1.0)),))
#: the xz plane stood up to face the camera (+y to +z)
FACING = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0],
                   [0.0, 0.0, 0.0, 1.0]])


def _lit_pixels(gl, near: float) -> int:
    """Pixels a lit 2 x 2 square covers at DISTANCE with the given near plane (set past
    Camera's check, to show what it prevents). One flat surface: no other
    surface to fight over depth with, so a pixel is lost only where its depth reaches the
    cleared 1.0."""
    camera = Camera(position=(0.0, 0.0, DISTANCE), fov=FOV, far=FAR)
    object.__setattr__(camera, "near", near)  # past Camera's own check, for the sabotage
    scene = Scene(gl, LIGHTS, camera)
    scene.add(plane(size=2.0), s.material("lambert"), FACING)
    try:
        image = render_linear(scene, (SIZE, SIZE), 0)
    finally:
        scene.release()
    return int((image[..., :3].max(axis=-1) > 0.0).sum())


def _square_side() -> float:
    """The square's side in pixels, from the camera's geometry."""
    return SIZE * 2.0 / (2.0 * math.tan(math.radians(FOV / 2.0)) * DISTANCE)


def test_the_smallest_near_accepted_draws_the_square(gl):
    near = FAR / MAX_DEPTH_RANGE
    check_depth_range(near, FAR, "camera")  # accepted
    side = _square_side()
    # pixel centres inside the square: a side of floor or ceil of its width each way
    assert math.floor(side) ** 2 <= _lit_pixels(gl, near) <= math.ceil(side) ** 2


def test_a_near_past_the_depth_buffer_loses_the_square(gl):
    """The reason for the limit: at an eighth of it (1 - depth = 2^-25 at 0.8 far, past the
    24 bits) the same square draws nothing, a black image. Were the limit 8x too loose, this
    is what a scene file would draw."""
    assert _lit_pixels(gl, FAR / MAX_DEPTH_RANGE / 8.0) == 0


def test_the_scene_file_refuses_and_says_the_least_near():
    data = {"camera": {"near": 1e-7, "far": FAR}, "lights": [{"kind": "directional"}],
            "objects": [{"mesh": "sphere"}]}
    with pytest.raises(UserError, match=r"near = 1e-07 is too small for far = 100") as info:
        parse(data)
    least = float(str(info.value).split("raise near to ")[1].split()[0])
    data["camera"]["near"] = least  # the value the message gives is accepted
    parse(data)
    assert least >= FAR / MAX_DEPTH_RANGE


def test_the_viewer_zoom_keeps_far_within_the_range():
    orbit = Orbit(Camera())
    for _ in range(1000):
        orbit.zoom(-1e9)  # a wheel spun out; one event holds at most 100 steps
    camera = orbit.camera()
    assert np.isfinite(camera.position).all()
    check_depth_range(camera.near, camera.far, "view")
    for steps in (math.inf, -math.inf, math.nan):
        before = orbit.distance
        orbit.zoom(steps)
        assert orbit.distance == before


def test_the_runtime_api_camera_refuses_too():
    with pytest.raises(UserError, match="near = 1e-07 is too small for far = 100"):
        Camera(near=1e-7)
    with pytest.raises(UserError, match="is at look_at"):
        Camera(position=(0.0, 0.0, 0.0))
    assert Camera(near=np.float32(0.5), fov=np.int64(30)).near == 0.5
