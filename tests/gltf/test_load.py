"""shadergen.gltf.load on well-formed files (tests/gltf/make.py): each expectation is
derived from the numbers the builder wrote, not read back through the loader."""

from __future__ import annotations

import math

import numpy as np
import pytest

from shadergen.gltf import GltfScene, load

from . import make


def _rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _trs(t: list[float], r: np.ndarray, s: list[float]) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = r @ np.diag(s)
    out[:3, 3] = t
    return out


def test_triangle(tmp_path):
    scene = load(make.triangle(tmp_path))
    assert isinstance(scene, GltfScene)
    (p,) = scene.primitives
    assert p.name == "tri/0"
    np.testing.assert_array_equal(p.positions, make.TRIANGLE)
    assert p.positions.dtype == np.float32 and p.indices is None and p.material is None
    assert p.normals is None and p.tangents is None and p.colors is None and p.texcoords == ()
    np.testing.assert_array_equal(p.world, np.eye(4))
    assert scene.materials == () and scene.lights == () and scene.camera is None
    assert scene.notes == ()


def test_an_empty_scene_is_a_note(tmp_path):
    scene = load(make.edit_json(make.triangle(tmp_path), lambda t: t["scenes"][0].update(
        nodes=[])))
    assert scene.primitives == () and scene.notes == ("the scene draws no triangles",)
    assert [b.tolist() for b in scene.bounds()] == [[0, 0, 0], [0, 0, 0]]


@pytest.mark.parametrize("builder", [make.box, make.glb])
def test_box_indexed_with_material(tmp_path, builder):
    scene = load(builder(tmp_path))
    (p,) = scene.primitives
    assert p.indices.dtype == np.uint32
    np.testing.assert_array_equal(p.indices, make.BOX_INDICES)
    (m,) = scene.materials
    assert p.material == 0 and m.name == "red"
    assert m.base_color == (1, 0, 0, 1) and (m.metallic, m.roughness) == (0.25, 0.75)
    assert m.alpha_mode == "OPAQUE" and m.alpha_cutoff == 0.5 and not m.double_sided
    assert m.emissive == (0, 0, 0) and m.base_color_texture is None
    lo, hi = scene.bounds()
    np.testing.assert_array_equal(lo, make.BOX.min(axis=0))
    np.testing.assert_array_equal(hi, make.BOX.max(axis=0))


def test_glb_has_a_bin_chunk(tmp_path):
    path = make.glb(tmp_path)
    assert path.read_bytes()[:4] == b"glTF"
    tree, blob = make.glb_parts(path)
    assert "uri" not in tree["buffers"][0] and len(blob) >= tree["buffers"][0]["byteLength"]


def test_hierarchy_world_matrices(tmp_path):
    scene = load(make.hierarchy(tmp_path))
    h = make.HIERARCHY
    root = np.array(h["root_matrix"], float).reshape(4, 4).T  # column-major in the file
    child = root @ _trs(h["child"]["translation"], _rot_y(math.pi / 4), h["child"]["scale"])
    grand = child @ _trs(h["grandchild"]["translation"], _rot_x(math.pi / 3),
                         h["grandchild"]["scale"])
    worlds = [p.world for p in scene.primitives]
    assert len(worlds) == 3
    np.testing.assert_allclose(worlds[0], root, atol=1e-12)  # parents first, depth first
    np.testing.assert_allclose(worlds[1], child, atol=1e-12)
    np.testing.assert_allclose(worlds[2], grand, atol=1e-12)
    assert worlds[0][3].tolist() == [0, 0, 0, 1] and worlds[0][:3, 3].tolist() == [1, 2, 3]
    # one mesh on three nodes: its arrays are shared and read-only
    assert scene.primitives[0].positions is scene.primitives[2].positions
    assert not scene.primitives[0].positions.flags.writeable
    points = [(w @ np.c_[make.TRIANGLE, np.ones(3)].T).T[:, :3] for w in (root, child, grand)]
    lo, hi = scene.bounds()
    np.testing.assert_allclose(lo, np.min([q.min(axis=0) for q in points], axis=0), atol=1e-6)
    np.testing.assert_allclose(hi, np.max([q.max(axis=0) for q in points], axis=0), atol=1e-6)


def test_two_primitives_indexed_and_not(tmp_path):
    scene = load(make.two_primitives(tmp_path))
    first, second = scene.primitives
    assert (first.name, second.name) == ("pair/0", "pair/1")
    np.testing.assert_array_equal(first.indices, make.BOX_INDICES)
    assert second.indices is None
    np.testing.assert_array_equal(second.positions, make.TRIANGLE + 3)
    lo, hi = scene.bounds()
    np.testing.assert_array_equal(lo, [-0.5, -0.5, -0.5])
    np.testing.assert_array_equal(hi, [4, 4, 3])


def test_strip_and_fan_become_triangles(tmp_path):
    strip, fan = load(make.strip_and_fan(tmp_path)).primitives
    # the spec: strip triangle k is (k, k+1+k%2, k+2-k%2); fan triangle k is (k+1, k+2, 0)
    assert strip.indices.tolist() == [0, 1, 2, 1, 3, 2, 2, 3, 4]
    order = [4, 3, 2, 1, 0]  # the fan's own indices
    assert fan.indices.tolist() == [order[i] for i in (1, 2, 0, 2, 3, 0, 3, 4, 0)]
    assert strip.indices.dtype == fan.indices.dtype == np.uint32


def test_textured_quad(tmp_path):
    scene = load(make.textured_quad(tmp_path))
    (p,) = scene.primitives
    uv0, uv1 = p.texcoords
    np.testing.assert_allclose(uv0, [[0, 0], [1, 0], [1, 1], [0, 32768 / 65535]], rtol=1e-6)
    assert uv0.dtype == uv1.dtype == np.float32
    np.testing.assert_array_equal(uv1, np.array([[0, 0], [2, 0], [2, 2], [0, 2]]))
    # COLOR_0: normalized uint8 vec3, alpha 1 added
    np.testing.assert_allclose(p.colors, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1],
                                          [0.2, 0.4, 1, 1]], rtol=1e-6)
    np.testing.assert_array_equal(p.normals, np.tile([0, 0, 1], (4, 1)))
    (m,) = scene.materials
    tex = m.base_color_texture
    np.testing.assert_array_equal(tex.image, make.QUAD_PIXELS)
    assert tex.image.dtype == np.uint8 and tex.image.shape == (2, 2, 4)
    assert tex.texcoord == 1  # KHR_texture_transform's texCoord overrides the info's 0
    assert (tex.sampler.wrap_s, tex.sampler.wrap_t) == (33071, 33648)
    assert (tex.sampler.mag_filter, tex.sampler.min_filter) == (9728, 9728)
    assert m.emissive == (0.5 * 4, 0.25 * 4, 0)  # emissiveFactor x emissiveStrength
    assert (m.alpha_mode, m.alpha_cutoff, m.double_sided) == ("MASK", 0.3, True)
    assert m.metallic_roughness_texture is None and m.normal_texture is None
    assert (m.normal_scale, m.occlusion_strength) == (1, 1)


def test_texture_transform_is_the_extensions_formula(tmp_path):
    tex = load(make.textured_quad(tmp_path)).materials[0].base_color_texture
    t = make.TEXTURE_TRANSFORM
    (ox, oy), r, (sx, sy) = t["offset"], t["rotation"], t["scale"]
    # T * R * S as the Khronos sample viewer writes them (gl-matrix, column by column)
    c, s = math.cos(r), math.sin(r)
    translation = np.array([[1, 0, 0], [0, 1, 0], [ox, oy, 1]]).T
    rotation = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T
    scale = np.array([[sx, 0, 0], [0, sy, 0], [0, 0, 1]]).T
    np.testing.assert_allclose(tex.transform, translation @ rotation @ scale, atol=1e-15)


def test_texture_transform_does_the_extensions_example(tmp_path):
    """The extension's example: offset [0, 1], rotation pi/2, scale 0.5 "utilizes only
    the lower left quadrant of the source image" (uv (0, 0) is the image's top left)."""
    example = {"offset": [0, 1], "rotation": math.pi / 2, "scale": [0.5, 0.5]}
    path = make.edit_json(make.textured_quad(tmp_path), lambda tree: tree["materials"][0][
        "pbrMetallicRoughness"]["baseColorTexture"]["extensions"].update(
        KHR_texture_transform=example))
    m = load(path).materials[0].base_color_texture.transform
    corners = np.array([m @ [u, v, 1] for u in (0, 1) for v in (0, 1)])[:, :2]
    np.testing.assert_allclose(corners.min(axis=0), [0, 0.5], atol=1e-12)  # left, lower
    np.testing.assert_allclose(corners.max(axis=0), [0.5, 1], atol=1e-12)  # half
    # rotated: the uv square's u axis runs up the image (v decreasing)
    np.testing.assert_allclose((m @ [1, 0, 1])[:2] - (m @ [0, 0, 1])[:2], [0, -0.5],
                               atol=1e-12)


def test_no_texture_transform_is_identity_and_default_sampler(tmp_path):
    def plain(tree):
        del tree["samplers"]
        del tree["textures"][0]["sampler"]

    path = make.edit_json(make.textured_quad(tmp_path, transform=False), plain)
    tex = load(path).materials[0].base_color_texture
    np.testing.assert_array_equal(tex.transform, np.eye(3))
    assert tex.texcoord == 0
    assert (tex.sampler.wrap_s, tex.sampler.wrap_t) == (10497, 10497)
    # an undefined minFilter is "auto filtering": trilinear, as three.js takes it
    assert (tex.sampler.mag_filter, tex.sampler.min_filter) == (9729, 9987)


def test_image_from_a_file_and_from_a_buffer_view(tmp_path):
    from PIL import Image

    Image.fromarray(make.QUAD_PIXELS, "RGBA").save(tmp_path / "tiles.png")
    path = make.edit_json(make.textured_quad(tmp_path), lambda t: t["images"][0].update(
        uri="tiles.png"))
    np.testing.assert_array_equal(load(path).materials[0].base_color_texture.image,
                                  make.QUAD_PIXELS)
    for name in ("inside.gltf", "inside.glb"):
        path = make.textured_quad(tmp_path, name, image_in_buffer=True)
        np.testing.assert_array_equal(load(path).materials[0].base_color_texture.image,
                                      make.QUAD_PIXELS)


def test_lights(tmp_path):
    scene = load(make.lights(tmp_path))
    point, spot, sun = scene.lights
    assert (point.kind, point.name, point.color, point.intensity, point.range) == (
        "point", "bulb", (1, 0.5, 0.25), 40, 12)
    assert point.position == (1, 2, 3)
    assert (spot.kind, spot.range, spot.inner_cone, spot.outer_cone) == ("spot", None, 0.2,
                                                                         0.6)
    assert (sun.kind, sun.intensity, sun.color) == ("directional", 3, (1, 1, 1))
    # -Z of each node: the spot turned -90 degrees about X looks down (-Y); the sun
    # turned +60 degrees about Y looks along (-sin 60, 0, -cos 60)
    np.testing.assert_allclose(point.direction, [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(spot.direction, _rot_x(-math.pi / 2) @ [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(sun.direction, _rot_y(math.pi / 3) @ [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(sun.direction, [-math.sin(math.pi / 3), 0,
                                               -math.cos(math.pi / 3)], atol=1e-12)
    assert spot.position == (0, 4, 0)


def test_light_defaults_and_a_scaled_node(tmp_path):
    def change(tree):
        tree["extensions"]["KHR_lights_punctual"]["lights"][1] = {"type": "spot"}
        tree["nodes"][2]["scale"] = [5, 5, 5]

    spot = load(make.edit_json(make.lights(tmp_path), change)).lights[1]
    assert (spot.inner_cone, spot.outer_cone, spot.intensity) == (0, math.pi / 4, 1)
    np.testing.assert_allclose(np.linalg.norm(spot.direction), 1)


def test_first_perspective_camera(tmp_path):
    scene = load(make.camera(tmp_path))
    cam = scene.camera
    p = make.CAMERA["perspective"]
    assert (cam.name, cam.yfov, cam.znear, cam.zfar, cam.aspect) == (
        "eye", p["yfov"], p["znear"], p["zfar"], p["aspectRatio"])
    expected = np.eye(4)
    expected[:3, 3] = np.add(make.CAMERA["translation"], [0, 0, 1])  # its parent's offset
    np.testing.assert_array_equal(cam.world, expected)
    assert any("orthographic" in note for note in scene.notes)


def test_camera_without_zfar_or_aspect(tmp_path):
    def change(tree):
        del tree["cameras"][1]["perspective"]["zfar"]
        del tree["cameras"][1]["perspective"]["aspectRatio"]

    cam = load(make.edit_json(make.camera(tmp_path), change)).camera
    assert cam.zfar is None and cam.aspect is None


def test_interleaved_stride_and_offsets(tmp_path):
    b = make.Builder()
    positions = b.accessor(make.TRIANGLE, stride=16)  # 12 bytes, padded to 16
    b.gltf.accessors[positions].byteOffset = 0
    b.node(mesh=b.mesh([make.g.Primitive(attributes=make.g.Attributes(POSITION=positions))]))
    (p,) = load(b.save(tmp_path / "strided.gltf")).primitives
    np.testing.assert_array_equal(p.positions, make.TRIANGLE)


@pytest.mark.parametrize("base", [True, False])
def test_sparse_accessor(tmp_path, base):
    (p,) = load(make.sparse_triangle(tmp_path, base=base)).primitives
    expected = (make.TRIANGLE if base else np.zeros((3, 3), np.float32)).copy()
    expected[2] = make.SPARSE_VALUE
    np.testing.assert_array_equal(p.positions, expected)


def test_scene_choice(tmp_path):
    """`scene` picks the scene; without scenes every root node is drawn."""
    path = make.hierarchy(tmp_path)

    def no_scenes(tree):
        del tree["scene"], tree["scenes"]

    assert len(load(make.edit_json(path, no_scenes, tmp_path / "roots.gltf")).primitives) == 3

    def second(tree):
        tree["scenes"].append({"nodes": [0]})  # node 0: the grandchild alone
        tree["scene"] = 1

    (p,) = load(make.edit_json(path, second, tmp_path / "second.gltf")).primitives
    h = make.HIERARCHY["grandchild"]
    np.testing.assert_allclose(p.world, _trs(h["translation"], _rot_x(math.pi / 3),
                                             h["scale"]), atol=1e-12)


def test_skins_morphs_points_unknown_extensions_are_notes(tmp_path):
    def change(tree):
        prim = tree["meshes"][0]["primitives"][0]
        prim["targets"] = [{"POSITION": prim["attributes"]["POSITION"]}]
        tree["meshes"][0]["primitives"].append(dict(prim, mode=0))  # POINTS
        tree["skins"] = [{"joints": [0]}]
        tree["nodes"][0]["skin"] = 0
        tree["extensionsUsed"] = ["KHR_materials_clearcoat"]

    scene = load(make.edit_json(make.triangle(tmp_path), change))
    assert len(scene.primitives) == 1
    notes = " | ".join(scene.notes)
    for word in ("bind pose", "morph targets", "POINTS", "KHR_materials_clearcoat"):
        assert word in notes
    assert all("\n" not in note for note in scene.notes)


def test_bytes_path_and_pathlike(tmp_path):
    path = make.triangle(tmp_path)
    assert len(load(str(path)).primitives) == len(load(bytes(path)).primitives) == 1


def test_a_file_trimesh_wrote(tmp_path):
    """Another writer's .glb (trimesh's exporter): the same triangles in world space."""
    trimesh = pytest.importorskip("trimesh")
    scene = trimesh.Scene()
    turned = trimesh.transformations.compose_matrix(translate=[1, 2, 3], angles=[0.3, 0.5, 0.1],
                                                    scale=[1, 2, 1])
    scene.add_geometry(trimesh.creation.box(extents=[1, 2, 3]), node_name="b",
                       transform=turned)
    scene.add_geometry(trimesh.creation.icosphere(subdivisions=1), node_name="s",
                       transform=trimesh.transformations.translation_matrix([5, 0, 0]))
    path = tmp_path / "trimesh.glb"
    scene.export(str(path))
    ours = load(path)
    theirs = scene.dump()
    assert len(ours.primitives) == len(theirs) == 2
    for p, mesh in zip(ours.primitives, theirs):
        world = (p.world @ np.c_[p.positions, np.ones(len(p.positions))].T).T[:, :3]
        np.testing.assert_allclose(world[p.indices.reshape(-1, 3)],
                                   mesh.vertices[mesh.faces], atol=1e-5)
    np.testing.assert_allclose(np.array(ours.bounds()), scene.bounds, atol=1e-6)
