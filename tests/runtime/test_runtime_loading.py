"""Mesh files through trimesh (OBJ, PLY, glTF) and scene files with meshes and textures."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from shadergen import scene_file
from shadergen.errors import UserError
from shadergen.runtime.assemble import build_scene
from shadergen.runtime.loading import load_mesh, mesh_from_name

trimesh = pytest.importorskip("trimesh", reason="the meshes extra (trimesh) is not installed")

TETRA_OBJ = """\
# a tetrahedron, no normals: they are computed
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4
"""


def test_a_windows_obj_reads_as_the_plain_one(tmp_path):
    """A byte-order mark, CRLF line ends and comments after the numbers (a hostile-input
    find: trimesh took the mark for part of the first vertex and lost it, and refused the
    whole file for one trailing comment) give the same mesh as the plain file, and an
    mtllib next to it is still found."""
    plain = tmp_path / "plain.obj"
    plain.write_text(TETRA_OBJ)
    (tmp_path / "tetra.mtl").write_text("newmtl red\nKd 1 0 0\n")
    lines = ["mtllib tetra.mtl", "usemtl red"] + [
        line + (" # corner" if line[:1] in "vf" else "") for line in TETRA_OBJ.splitlines()]
    windows = tmp_path / "windows.obj"
    windows.write_bytes(b"\xef\xbb\xbf" + "\r\n".join(lines).encode() + b"\r\n")
    a, b = load_mesh(plain), load_mesh(windows)
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.indices, b.indices)


def test_obj_without_normals_gets_area_weighted_ones(tmp_path):
    (tmp_path / "tetra.obj").write_text(TETRA_OBJ)
    mesh = load_mesh(tmp_path / "tetra.obj")
    assert (mesh.vertex_count, mesh.triangle_count) == (4, 4)
    # vertex 4 = (0, 0, 1): faces -x (area 1/2), -y (1/2) and the slanted one
    # (area sqrt(3)/2, normal (1, 1, 1)/sqrt 3): the sum of e1 x e2 is (0, 0, 1)
    assert mesh.normals[3] == pytest.approx([0.0, 0.0, 1.0], abs=1e-6)
    # vertex 1 = origin: three right triangles of area 1/2, normals -x, -y, -z
    assert mesh.normals[0] == pytest.approx(-np.ones(3) / np.sqrt(3.0), abs=1e-6)


def test_obj_normals_and_texcoords_from_the_file_are_kept(tmp_path):
    (tmp_path / "quad.obj").write_text(textwrap.dedent("""\
        v 0 0 0
        v 1 0 0
        v 0 1 0
        vt 0 0
        vt 1 0
        vt 0 1
        vn 0.6 0 0.8
        f 1/1/1 2/2/1 3/3/1
    """))
    mesh = load_mesh(tmp_path / "quad.obj")
    assert mesh.normals == pytest.approx(np.tile([0.6, 0.0, 0.8], (3, 1)), abs=1e-6)
    assert mesh.texcoords == pytest.approx(np.array([[0, 0], [1, 0], [0, 1]]))


def test_ply_vertex_colours_become_linear(tmp_path):
    ball = trimesh.creation.icosphere(subdivisions=1)
    ball.visual.vertex_colors = np.tile([188, 0, 255, 255], (len(ball.vertices), 1))
    ball.export(tmp_path / "ball.ply")
    mesh = load_mesh(tmp_path / "ball.ply")
    assert mesh.vertex_count == len(ball.vertices)
    # sRGB 188/255 is linear 0.5029 (IEC 61966-2-1)
    assert mesh.colors[0] == pytest.approx([0.50289, 0.0, 1.0], abs=1e-4)
    assert np.linalg.norm(mesh.normals, axis=1) == pytest.approx(1.0, abs=1e-6)


def test_gltf_parts_are_placed_by_their_node_transforms(tmp_path):
    scene = trimesh.Scene()
    box = trimesh.creation.box(extents=(1, 1, 1))
    scene.add_geometry(box, transform=trimesh.transformations.translation_matrix((5, 0, 0)))
    scene.add_geometry(box.copy(), transform=np.eye(4))
    scene.export(tmp_path / "two.glb")
    mesh = load_mesh(tmp_path / "two.glb")
    assert mesh.vertex_count == 2 * len(box.vertices)
    assert mesh.positions[:, 0].max() == pytest.approx(5.5)
    assert mesh.positions[:, 0].min() == pytest.approx(-0.5)


def test_bad_mesh_names_are_user_errors(tmp_path):
    with pytest.raises(UserError, match="mesh file not found: .*nothere.obj"):
        load_mesh(tmp_path / "nothere.obj")
    with pytest.raises(UserError, match="neither a primitive .* nor a mesh file"):
        mesh_from_name("teapot.xyz")
    (tmp_path / "broken.ply").write_text("ply\nthis is not a ply file\n")
    with pytest.raises(UserError, match="cannot read mesh file .*broken.ply"):
        load_mesh(tmp_path / "broken.ply")


def test_scene_file_finds_meshes_and_textures_beside_it(ctx, tmp_path):
    from PIL import Image

    (tmp_path / "tetra.obj").write_text(TETRA_OBJ)
    Image.new("RGB", (2, 2), (200, 100, 50)).save(tmp_path / "wood.png")
    (tmp_path / "scene.toml").write_text(textwrap.dedent("""\
        background = [0.1, 0.2, 0.3]
        [[lights]]
        kind = "directional"
        [[objects]]
        mesh = "tetra.obj"
        [[objects]]
        mesh = "plane"
        rotate = [90, 0, 0]
        [objects.material]
        texture = "wood.png"
    """))
    description = scene_file.load(tmp_path / "scene.toml")
    assert description.background == (0.1, 0.2, 0.3)
    scene = build_scene(ctx, description)
    from shadergen.runtime.render import render_linear

    img = render_linear(scene, (32, 32), samples=0)
    assert img[0, 0] == pytest.approx([0.1, 0.2, 0.3], abs=1e-6)  # float framebuffer
    assert img[16, 16].max() > 0.2  # the textured plane faces the camera


def test_scene_background_is_checked():
    with pytest.raises(UserError, match=r"scene.background = \[-1, 0, 0\] is outside"):
        scene_file.parse({"background": [-1, 0, 0], "lights": [{"kind": "ambient"}]})
