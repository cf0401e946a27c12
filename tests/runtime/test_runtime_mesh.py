"""Meshes: computed normals and tangents, lazy GPU buffers, cached vertex arrays."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

import shadergen as s
from shadergen.errors import UserError
from shadergen.params import Param
from shadergen.runtime import primitives
from shadergen.runtime.binding import MaterialBinding
from shadergen.runtime.mesh import Mesh
from shadergen.runtime.resources import Resources


def test_smooth_normals_are_area_weighted():
    # vertex 0 is shared by a triangle of area 2 facing +z and one of area 1 facing +x:
    # area weighting gives (1, 0, 2)/sqrt 5, a plain average would give (1, 0, 1)/sqrt 2
    positions = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, -1], [0, 2, 0]], float)
    mesh = Mesh(positions, [[0, 1, 2], [0, 3, 4]])
    assert mesh.normals[0] == pytest.approx(np.array([1.0, 0.0, 2.0]) / np.sqrt(5.0), abs=1e-6)
    assert mesh.normals[1] == pytest.approx([0.0, 0.0, 1.0], abs=1e-7)
    assert mesh.normals[3] == pytest.approx([1.0, 0.0, 0.0], abs=1e-7)


def test_computed_normals_of_a_closed_mesh_point_outwards():
    # the torus without its normals: each vertex's neighbourhood is symmetric, so the
    # area-weighted normal matches the analytic one up to the tessellation's O(h^2)
    exact = primitives.torus(segments=96, sides=48)
    computed = Mesh(exact.positions, exact.indices)
    seam = np.isclose(exact.texcoords, 0.0) | np.isclose(exact.texcoords, 1.0)
    inner = ~seam.any(axis=1)  # seam vertices are split, each sees half a neighbourhood
    cosines = np.sum(computed.normals[inner] * exact.normals[inner], axis=1)
    assert cosines.min() > 0.9999


def test_tangents_follow_u_and_need_texcoords():
    quad = primitives.plane()
    assert quad.tangents == pytest.approx(np.tile([1.0, 0.0, 0.0], (4, 1)), abs=1e-7)
    sphere = primitives.uv_sphere(segments=16, rings=8)
    t = sphere.tangents
    assert np.abs(np.sum(t * sphere.normals, axis=1)).max() < 1e-6  # orthogonal to N
    bare = Mesh(quad.positions, quad.indices)
    with pytest.raises(UserError, match="no texture coordinates"):
        _ = bare.tangents


def test_mesh_input_is_checked():
    with pytest.raises(UserError, match="index 7 is past its 3 vertices"):
        Mesh(np.zeros((3, 3)), [[0, 1, 7]])
    with pytest.raises(UserError, match=r"normals must be an array of shape \(n, 3\)"):
        Mesh(np.zeros((3, 3)), [[0, 1, 2]], normals=np.zeros((3, 2)))
    with pytest.raises(UserError, match="2 texcoords for 3 vertices"):
        Mesh(np.zeros((3, 3)), [[0, 1, 2]], texcoords=np.zeros((2, 2)))
    # a hostile-input find: a mesh of points and lines only drew a black image
    with pytest.raises(UserError, match="all its 2 triangles have zero area"):
        Mesh([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 1, 2], [0, 0, 1]])
    with pytest.raises(UserError, match=r"positions reach 1e\+39, past float32's largest"):
        Mesh([[0, 0, 0], [1e39, 0, 0], [0, 1, 0]], [[0, 1, 2]])


def test_a_tiny_triangle_is_not_taken_for_a_point():
    """The area test scales each triangle by its own size: one 1e-30 across (its area,
    1e-60, is a float32 zero) is real, and so is one of 1e-30 beside a degenerate one."""
    tiny = [[0, 0, 0], [1e-30, 0, 0], [0, 1e-30, 0]]
    assert Mesh(tiny, [[0, 1, 2]]).triangle_count == 1
    assert Mesh(tiny + [[0, 0, 0]], [[0, 1, 3], [0, 1, 2]]).triangle_count == 2


def _draw(ctx, mesh, mat, lights, resources=None):
    fbo = ctx.simple_framebuffer((8, 8))
    fbo.use()
    binding = MaterialBinding(resources or Resources(ctx), mat, lights)
    binding.draw(mesh, np.eye(4), np.eye(4))
    fbo.release()
    return binding


def test_lambert_draw_creates_no_tangent_texcoord_or_colour_buffer(ctx):
    base = primitives.uv_sphere(segments=16, rings=8)
    mesh = Mesh(base.positions, base.indices, normals=base.normals, texcoords=base.texcoords,
                colors=np.ones((base.vertex_count, 3)))
    lights = s.LightSet((s.light("directional"),))
    _draw(ctx, mesh, s.material("lambert"), lights)
    assert mesh.buffers_created == {"aPosition", "aNormal"}
    position_buffer = mesh.buffer(ctx, "aPosition")
    # a second material that reads vertex colours adds that buffer only, and the
    # buffers already made are reused, not made again
    _draw(ctx, mesh, s.material("lambert", kd_source="vertex"), lights)
    assert mesh.buffers_created == {"aPosition", "aNormal", "aColor"}
    assert mesh.buffer(ctx, "aPosition") is position_buffer
    assert mesh.vertex_array_count == 2


def test_a_material_that_needs_tangents_gets_them_computed(ctx, tmp_path):
    # no built-in BRDF reads the tangent: a user module does (as in test_user_modules)
    folder = tmp_path / "sheen"
    folder.mkdir()
    (folder / "sheen.glsl").write_text(textwrap.dedent("""\
        // Sheen along the tangent: brightest where H is across T.
        float sheen(vec3 N, vec3 T, vec3 L, vec3 H, float exponent)
        {
            float TdotH = dot(T, H);
            return step(0.0, dot(N, L)) * pow(max(1.0 - TdotH * TdotH, 0.0),
                                              max(exponent, MIN_EXPONENT));
        }
    """))
    module = type("Sheen", (s.BrdfModule,), {
        "snippet_dir": folder, "name": "sheen", "title": "Sheen", "role": "specular",
        "function": "sheen", "needs": frozenset({s.Need.N, s.Need.TANGENT, s.Need.L, s.Need.H}),
        "params": (Param("exponent", "float", 8.0, 0.0, 100.0, "sharpness"),)})
    registry = s.Registry()
    registry.register(module)
    registry.register(s.DEFAULT_REGISTRY.lights["directional"], check_glsl=False)
    mat = s.material(None, "sheen", registry=registry)
    lights = s.LightSet((s.light("directional"),), registry)
    mesh = primitives.plane()
    _draw(ctx, mesh, mat, lights)
    assert mesh.buffers_created == {"aPosition", "aNormal", "aTangent"}
    data = np.frombuffer(mesh.buffer(ctx, "aTangent").read(), np.float32).reshape(-1, 3)
    assert data == pytest.approx(np.tile([1.0, 0.0, 0.0], (4, 1)))


def test_select_twice_without_deselect_is_refused(ctx):
    binding = MaterialBinding(Resources(ctx), s.material("lambert"),
                              s.LightSet((s.light("directional"),)))
    mesh = primitives.plane()
    binding.select(mesh, np.eye(4), np.eye(4))
    with pytest.raises(RuntimeError, match="already selected"):
        binding.select(mesh, np.eye(4), np.eye(4))
    binding.deselect()
    binding.select(mesh, np.eye(4), np.eye(4))
    binding.deselect()


@pytest.mark.parametrize("name", ["sphere", "cube", "plane", "torus"])
def test_primitives_wind_counter_clockwise_seen_from_outside(name):
    mesh = primitives.primitive(name)
    p, t = mesh.positions.astype(float), mesh.indices
    face = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    real = np.linalg.norm(face, axis=1) > 1e-9  # the sphere's pole triangles are slivers
    outward = np.sum(face[real] * mesh.normals[t[real, 0]], axis=1)
    assert (outward > 0).all()
    assert mesh.texcoords is not None


def test_unknown_primitive():
    with pytest.raises(UserError, match="unknown primitive mesh 'sphre' .*did you mean 'sphere'"):
        primitives.primitive("sphre")
