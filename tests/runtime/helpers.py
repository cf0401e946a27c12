"""Set-ups and numpy references shared by the pixel tests.

Pixels are read back as 8 bits, as a PNG holds them. Rounding to the nearest of
256 levels moves a value by at most 0.5/255; fp32 shading on flat geometry
adds about 1e-6. So a pixel equals its formula within TOL = 1/255 whenever the
set-up has no tessellation error: flat planes (positions and normals
interpolate exactly) or a sphere's vertex facing the camera.
"""

from __future__ import annotations

from collections.abc import Sequence

import moderngl
import numpy as np

import shadergen as s
from shadergen.runtime.mesh import Mesh
from shadergen.runtime.render import render_linear, to_8bit
from shadergen.runtime.scene import Scene, projection_matrix, view_matrix
from shadergen.scene_file import Camera

TOL = 1.0 / 255.0


def make_scene(ctx: moderngl.Context, lights: Sequence[s.Light], camera: Camera,
               objects: Sequence[tuple[Mesh, s.Material, np.ndarray | None]]) -> Scene:
    scene = Scene(ctx, s.LightSet(tuple(lights)), camera)
    for mesh, mat, mat_m in objects:
        scene.add(mesh, mat, mat_m)
    return scene


def draw8(scene: Scene, size: tuple[int, int], samples: int = 0) -> np.ndarray:
    """One frame as 8-bit values scaled back to [0, 1], (height, width, 3)."""
    return to_8bit(render_linear(scene, size, samples)).astype(np.float64) / 255.0


def pixel_ray(camera: Camera, size: tuple[int, int], px: int, py: int
              ) -> tuple[np.ndarray, np.ndarray]:
    """Scene-space origin and unit direction of the ray through pixel (px, py)'s centre
    (px from the left, py from the top), inverting the scene's own matrices."""
    w, h = size
    ndc = np.array([(px + 0.5) / w * 2.0 - 1.0, 1.0 - (py + 0.5) / h * 2.0, 1.0, 1.0])
    inv = np.linalg.inv(projection_matrix(camera, w / h) @ view_matrix(camera))
    far = inv @ ndc
    origin = np.asarray(camera.position, dtype=np.float64)
    d = far[:3] / far[3] - origin
    return origin, d / np.linalg.norm(d)


def hit_plane(camera: Camera, size: tuple[int, int], px: int, py: int,
              point: Sequence[float], normal: Sequence[float]) -> np.ndarray:
    """Where pixel (px, py)'s ray meets the plane through ``point`` with ``normal``."""
    origin, d = pixel_ray(camera, size, px, py)
    n = np.asarray(normal, dtype=np.float64)
    t = np.dot(np.asarray(point) - origin, n) / np.dot(d, n)
    return origin + t * d


def unit(v: Sequence[float]) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    return a / np.linalg.norm(a)


def project(camera: Camera, size: tuple[int, int], point: Sequence[float]) -> tuple[int, int]:
    """The pixel (px from the left, py from the top) that ``point`` falls in."""
    w, h = size
    clip = projection_matrix(camera, w / h) @ view_matrix(camera) @ np.append(point, 1.0)
    x, y = clip[:2] / clip[3]
    return int((x + 1.0) * 0.5 * w), int((1.0 - y) * 0.5 * h)
