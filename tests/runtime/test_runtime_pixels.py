"""Pixels against the course's formulas (4.2, 4.3) computed in numpy."""

from __future__ import annotations

import math

import numpy as np
import pytest

import shadergen as s
from shadergen.runtime import primitives
from shadergen.runtime.mesh import Mesh
from shadergen.runtime.transforms import model_matrix, rotate_xyz, scale
from shadergen.scene_file import Camera

from .helpers import TOL, draw8, hit_plane, make_scene, project, unit

# a plane facing +z (the camera): the xz plane turned 90 degrees about x
FACING = model_matrix(rotation=(90.0, 0.0, 0.0))


def test_lambert_sphere_centre_is_kd_kl_n_dot_l(ctx):
    # 65 px: an odd size puts the centre pixel's ray on the axis through the sphere's
    # centre, where the UV sphere has a vertex with the exact normal (0, 0, 1); MSAA
    # (4 samples, the render default) shades an interior pixel once, at its centre
    size = (65, 65)
    kd, kl, to_light = (0.8, 0.5, 0.2), (1.0, 0.9, 0.8), (1.0, 1.0, 1.0)
    scene = make_scene(ctx, [s.light("directional", direction=to_light, color=kl)],
                       Camera(position=(0.0, 0.0, 3.0), fov=40.0),
                       [(primitives.uv_sphere(), s.material("lambert", kd=kd), None)])
    img = draw8(scene, size, samples=4)
    n_dot_l = max(0.0, float(np.dot((0.0, 0.0, 1.0), unit(to_light))))
    expected = np.multiply(kd, kl) * n_dot_l
    assert img[32, 32] == pytest.approx(expected, abs=TOL)
    assert img[0, 0].tolist() == [0.0, 0.0, 0.0]  # the background stays black


def spot_value(point: np.ndarray, spot: dict, kd: float, kl: float) -> float:
    """Lambert on the floor (N = +y) under a spot, as the course writes it:
    Kd Kl N.L smoothstep(cos(angle_max), cos(angle_min), dot(-L, dir)) / d^2."""
    to_light = np.asarray(spot["position"]) - point
    d2 = float(np.dot(to_light, to_light))
    L = to_light / math.sqrt(d2)
    lo, hi = math.cos(math.radians(spot["angle_max"])), math.cos(math.radians(spot["angle_min"]))
    t = min(1.0, max(0.0, (float(np.dot(-L, unit(spot["direction"]))) - lo) / (hi - lo)))
    return kd * kl * max(0.0, L[1]) * t * t * (3.0 - 2.0 * t) / d2


def test_spot_inside_edge_and_outside(ctx):
    size = (129, 129)
    spot = {"position": (0.0, 2.0, 0.0), "direction": (0.0, -1.0, 0.0), "angle_min": 20.0,
            "angle_max": 30.0}
    kd, kl = 0.8, 2.0
    # looking straight down at the floor; x on screen is x in the scene
    camera = Camera(position=(0.0, 6.0, 0.0), up=(0.0, 0.0, -1.0), fov=60.0)
    scene = make_scene(ctx, [s.light("spot", color=(kl, kl, kl), **spot)], camera,
                       [(primitives.plane(size=8.0), s.material("lambert", kd=(kd,) * 3),
                         None)])
    img = draw8(scene, size)
    row = 64  # the pixel row through the spot's axis

    def angle_at(px: int) -> float:
        p = hit_plane(camera, size, px, row, (0, 0, 0), (0, 1, 0))
        return math.degrees(math.atan2(math.hypot(p[0], p[2]), 2.0))

    inside = 64
    edge = min(range(64, 129), key=lambda px: abs(angle_at(px) - 25.0))
    outside = min(range(64, 129), key=lambda px: abs(angle_at(px) - 35.0))
    assert angle_at(inside) < 20.0 < angle_at(edge) < 30.0 < angle_at(outside)
    values = {}
    for name, px in (("inside", inside), ("edge", edge), ("outside", outside)):
        p = hit_plane(camera, size, px, row, (0, 0, 0), (0, 1, 0))
        expected = spot_value(p, spot, kd, kl)
        assert img[row, px] == pytest.approx([expected] * 3, abs=TOL), name
        values[name] = img[row, px, 0]
    assert values["outside"] == 0.0
    # the edge is a smooth step between full light and none, not either of them
    assert 10 * TOL < values["edge"] < values["inside"] - 10 * TOL


def test_ambient_only_is_ka_times_ambient_colour_everywhere(ctx):
    size = (64, 64)
    ka, ca = (0.5, 0.6, 0.7), (0.4, 0.5, 0.6)
    sphere = primitives.uv_sphere()
    scene = make_scene(ctx, [s.light("ambient", color=ca)], Camera(position=(0.0, 0.0, 3.0)),
                       [(sphere, s.material("lambert", kd=(1.0, 0.0, 0.0), ka=ka), None)])
    img = draw8(scene, size)
    expected = np.multiply(ka, ca)
    for py, px in ((32, 32), (32, 20), (20, 40)):  # inside the sphere's disc
        assert img[py, px] == pytest.approx(expected, abs=TOL)
    assert img[1, 1].tolist() == [0.0, 0.0, 0.0]
    # an ambient-only program reads positions only: no normal buffer was made
    assert sphere.buffers_created == {"aPosition"}


@pytest.mark.parametrize("distance", [1.0, math.sqrt(2.0), 2.0])
def test_positional_light_falls_off_as_one_over_d_squared(ctx, distance):
    size = (65, 65)
    kl = 0.8
    camera = Camera(position=(0.0, 0.0, 5.0))
    scene = make_scene(ctx, [s.light("positional", position=(0.0, 0.0, distance),
                                     color=(kl, kl, kl))], camera,
                       [(primitives.plane(size=6.0), s.material("lambert", kd=(1.0,) * 3),
                         FACING)])
    img = draw8(scene, size)
    for px, py in ((32, 32), (12, 40)):
        p = hit_plane(camera, size, px, py, (0, 0, 0), (0, 0, 1))
        to_light = np.array([0.0, 0.0, distance]) - p
        d2 = float(np.dot(to_light, to_light))
        expected = kl * to_light[2] / math.sqrt(d2) / d2  # Kl N.L / d^2, N = +z
        assert img[py, px] == pytest.approx([expected] * 3, abs=TOL)
    # the centre faces the light: Kl / d^2 exactly, 0.8, 0.4 and 0.2 here
    assert img[32, 32, 0] == pytest.approx(kl / distance ** 2, abs=TOL)


def test_one_mesh_two_materials_in_one_frame(ctx):
    size = (96, 48)
    camera = Camera(position=(0.0, 0.0, 6.0), fov=40.0)
    to_light, kl = tuple(unit((0.3, 0.4, 1.0))), (0.9, 0.9, 0.9)
    quad = primitives.plane(size=2.0)
    red = s.material("lambert", kd=(0.8, 0.1, 0.1))
    green = s.material("minnaert", kd=(0.1, 0.8, 0.2), diffuse_params={"m": 0.7})
    left = model_matrix((-1.2, 0.0, 0.0), (90.0, 0.0, 0.0))
    right = model_matrix((1.2, 0.0, 0.0), (90.0, 0.0, 0.0))
    scene = make_scene(ctx, [s.light("directional", direction=to_light, color=kl)], camera,
                       [(quad, red, left), (quad, green, right)])
    img = draw8(scene, size)
    n_dot_l = float(to_light[2])
    for centre, mat in (((-1.2, 0.0, 0.0), red), ((1.2, 0.0, 0.0), green)):
        px, py = project(camera, size, centre)
        p = hit_plane(camera, size, px, py, (0, 0, 0), (0, 0, 1))
        n_dot_v = float(unit(np.asarray(camera.position) - p)[2])
        d = n_dot_l if mat is red else (n_dot_l * n_dot_v) ** 0.7  # Lambert | Minnaert
        expected = np.multiply(mat.colours["kd"], kl) * d
        assert img[py, px] == pytest.approx(expected, abs=TOL)
    # one mesh, one set of buffers, one vertex array per program
    assert quad.vertex_array_count == 2
    assert quad.buffers_created == {"aPosition", "aNormal"}


def test_non_uniform_scale_keeps_lighting_right(ctx):
    # a plane tilted 45 degrees (normal (0, 1, 1)/sqrt 2), then stretched 3x along y:
    # its true normal leans towards +z; matVM applied to the normal would lean it to +y
    tilt = rotate_xyz((-45.0, 0.0, 0.0))[:3, :3]
    base = primitives.plane(size=1.0)
    tilted = Mesh(base.positions @ tilt.T, base.indices, normals=base.normals @ tilt.T)
    mat_m = scale((1.0, 3.0, 1.0))
    size = (65, 65)
    kd, to_light = 0.9, (0.0, 1.0, 0.0)
    scene = make_scene(ctx, [s.light("directional", direction=to_light)],
                       Camera(position=(0.0, 0.0, 5.0), fov=30.0),
                       [(tilted, s.material("lambert", kd=(kd,) * 3), mat_m)])
    img = draw8(scene, size)
    # the true normal, from the transformed triangle's edges (not from any normal matrix)
    p = (mat_m[:3, :3] @ tilted.positions[tilted.indices[0]].T).T
    true_n = unit(np.cross(p[1] - p[0], p[2] - p[0]))
    naive_n = unit(mat_m[:3, :3] @ tilted.normals[0])
    expected, naive = kd * max(0.0, true_n[1]), kd * max(0.0, naive_n[1])
    assert abs(expected - naive) > 50 * TOL  # the test tells the two apart
    assert img[32, 32] == pytest.approx([expected] * 3, abs=TOL)


def test_texture_is_decoded_from_srgb_and_vertex_colours_feed_kd(ctx, tmp_path):
    from PIL import Image

    Image.new("RGB", (4, 4), (128, 64, 200)).save(tmp_path / "kd.png")
    colours = np.tile([0.2, 0.5, 0.7], (4, 1))
    base = primitives.plane(size=2.0)
    quad = Mesh(base.positions, base.indices, normals=base.normals, texcoords=base.texcoords,
                colors=colours)
    textured = s.material("lambert", texture=str(tmp_path / "kd.png"))
    painted = s.material("lambert", kd_source="vertex")
    camera = Camera(position=(0.0, 0.0, 6.0), fov=40.0)
    scene = make_scene(ctx, [s.light("directional", direction=(0.0, 0.0, 1.0))], camera,
                       [(quad, textured, model_matrix((-1.2, 0, 0), (90, 0, 0))),
                        (quad, painted, model_matrix((1.2, 0, 0), (90, 0, 0)))])
    size = (96, 48)
    img = draw8(scene, size)
    (lx, ly), (rx, ry) = project(camera, size, (-1.2, 0, 0)), project(camera, size, (1.2, 0, 0))
    srgb = np.array([128, 64, 200]) / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    # N.L = 1; GL's sRGB8 decode is exact to 8 bits on llvmpipe (a lookup table)
    assert img[ly, lx] == pytest.approx(linear, abs=TOL)
    assert img[ry, rx] == pytest.approx([0.2, 0.5, 0.7], abs=TOL)
    assert quad.buffers_created == {"aPosition", "aNormal", "aTexcoord", "aColor"}


def test_texture_times_vertex_colours_feeds_kd(ctx, tmp_path):
    """kd_source = "texture_vertex": Kd is the decoded texel times the vertex colour (glTF's
    baseColorTexture times COLOR_0); the texture alone is not it (the test tells them
    apart)."""
    from PIL import Image

    Image.new("RGB", (4, 4), (128, 64, 200)).save(tmp_path / "kd.png")
    colour = np.array([0.2, 0.5, 0.7])
    base = primitives.plane(size=2.0)
    quad = Mesh(base.positions, base.indices, normals=base.normals, texcoords=base.texcoords,
                colors=np.tile(colour, (4, 1)))
    both = s.material("lambert", kd_source="texture_vertex", texture=str(tmp_path / "kd.png"))
    assert both.kd_source == "texture_vertex"
    camera = Camera(position=(0.0, 0.0, 6.0), fov=40.0)
    scene = make_scene(ctx, [s.light("directional", direction=(0.0, 0.0, 1.0))], camera,
                       [(quad, both, model_matrix(rotation=(90, 0, 0)))])
    size = (48, 48)
    img = draw8(scene, size)
    x, y = project(camera, size, (0, 0, 0))
    srgb = np.array([128, 64, 200]) / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    assert np.abs(linear - linear * colour).max() > 20 * TOL
    # N.L = 1: the 8-bit sRGB decode (exact on llvmpipe) times the colour, within TOL
    assert img[y, x] == pytest.approx(linear * colour, abs=TOL)
    assert quad.buffers_created == {"aPosition", "aNormal", "aTexcoord", "aColor"}


def test_a_16_bit_grey_texture_draws_its_8_bit_level(ctx, tmp_path):
    """A hostile-input find: Pillow's convert("RGBA") clips 16-bit greys at 255, so a
    16-bit PNG of level 0.25 drew white. Its level rounded to 8 bits draws as the 8-bit
    PNG of that level."""
    from PIL import Image

    level16 = round(0.25 * 65535)  # 16384
    level8 = round(level16 / 65535 * 255)  # 64
    Image.fromarray(np.full((4, 4), level16, dtype=np.uint16)).save(tmp_path / "grey16.png")
    Image.new("L", (4, 4), level8).save(tmp_path / "grey8.png")
    assert Image.open(tmp_path / "grey16.png").mode.startswith("I;16")  # what it tests
    base = primitives.plane(size=2.0)
    camera = Camera(position=(0.0, 0.0, 6.0), fov=40.0)
    images = []
    for name in ("grey16.png", "grey8.png"):
        scene = make_scene(ctx, [s.light("directional", direction=(0.0, 0.0, 1.0))], camera,
                           [(base, s.material("lambert", texture=str(tmp_path / name)),
                             model_matrix((0, 0, 0), (90, 0, 0)))])
        images.append(draw8(scene, (32, 32)))
    centre = project(camera, (32, 32), (0, 0, 0))
    srgb = level8 / 255.0
    linear = ((srgb + 0.055) / 1.055) ** 2.4
    assert images[0][centre[1], centre[0]] == pytest.approx([linear] * 3, abs=TOL)
    assert np.array_equal(images[0], images[1])

