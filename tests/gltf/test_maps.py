"""A glTF material's textures as shadergen's maps (gltf_scene._material): which become a
map, which are left out and said, and the committed maps plane the page tests draw."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pygltflib as g

from shadergen import gltf_scene
from shadergen.maps import MAPS

from . import make, scenes

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "tests" / "web" / "scenes" / "maps.glb"
EVERY = ("normal", "metallic_roughness", "emissive", "base_color")
#: the maps the plane's file draws in its own scene: all but the occlusion map, which
#: darkens indirect light alone (none there: KHR_lights_punctual brings none)
DRAWN = tuple(name for name in MAPS if name != "occlusion")
#: the occlusion plane's maps (tests/web/scenes/occlusion.glb)
OCCLUSION_PLANE = ("base_color", "metallic_roughness", "emissive", "occlusion")


def _material(path: Path):
    (obj,) = gltf_scene.describe(path).objects
    return obj.material


def test_the_committed_maps_plane_is_what_the_builder_writes(tmp_path):
    made = scenes.maps_plane(tmp_path, EVERY, name="maps.glb")
    assert made.read_bytes() == COMMITTED.read_bytes(), \
        "tests/web/scenes/maps.glb is stale: rewrite it with scenes.maps_plane"


def test_the_committed_maps_plane_with_tangents_is_what_the_builder_writes(tmp_path):
    made = scenes.maps_plane(tmp_path, EVERY, tangent_w=-1.0, name="maps_tangents.glb")
    assert made.read_bytes() == (COMMITTED.parent / "maps_tangents.glb").read_bytes(), \
        "tests/web/scenes/maps_tangents.glb is stale: rewrite it with scenes.maps_plane"


def test_the_committed_alpha_planes_are_what_the_builder_writes(tmp_path):
    made = scenes.alpha_planes(tmp_path, name="alpha.glb")
    assert made.read_bytes() == (COMMITTED.parent / "alpha.glb").read_bytes(), \
        "tests/web/scenes/alpha.glb is stale: rewrite it with scenes.alpha_planes"


def test_the_committed_maps_plane_on_two_texcoord_sets_is_what_the_builder_writes(tmp_path):
    made = scenes.maps_plane(tmp_path, EVERY, second=("normal", "metallic_roughness"),
                             name="maps_uv1.glb")
    assert made.read_bytes() == (COMMITTED.parent / "maps_uv1.glb").read_bytes(), \
        "tests/web/scenes/maps_uv1.glb is stale: rewrite it with scenes.maps_plane"


def test_the_committed_cases_row_is_what_the_builder_writes(tmp_path):
    made = scenes.cases_row(tmp_path, name="cases.glb")
    assert made.read_bytes() == (COMMITTED.parent / "cases.glb").read_bytes(), \
        "tests/web/scenes/cases.glb is stale: rewrite it with scenes.cases_row"


def test_alpha_modes_become_the_materials(tmp_path):
    d = gltf_scene.describe(scenes.alpha_planes(tmp_path))
    by_name = {o.name.split("/")[0]: o.material for o in d.objects}  # mesh/primitive
    for label, _, mode, factor, cutoff, _ in scenes.ALPHA_PLANES:
        mat = by_name[label]
        assert mat.alpha_mode == mode.lower() and mat.alpha == factor[3], label
        if cutoff is not None:
            assert mat.alpha_cutoff == cutoff
    assert not [n for n in d.notes if "alphaMode" in n]


def test_the_committed_occlusion_plane_is_what_the_builder_writes(tmp_path):
    made = scenes.maps_plane(tmp_path, OCCLUSION_PLANE, name="occlusion.glb")
    assert made.read_bytes() == (COMMITTED.parent / "occlusion.glb").read_bytes(), \
        "tests/web/scenes/occlusion.glb is stale: rewrite it with scenes.maps_plane"


def test_an_occlusion_texture_is_a_map_only_under_indirect_light(tmp_path):
    """glTF's occlusionTexture darkens indirect light alone: in the file's own scene
    (punctual lights) it is left out with a note; with an ambient light added
    (describe's ``ambient``, the commands' --gltf-ambient) or placed in a TOML scene it
    is the ``occlusion`` map, its strength the material's."""
    path = scenes.maps_plane(tmp_path, OCCLUSION_PLANE, name="ao.glb")
    own = gltf_scene.describe(path)
    assert "occlusion" not in own.objects[0].material.maps
    assert any("occlusionTexture darkens indirect light only" in n for n in own.notes)
    lit = gltf_scene.describe(path, ambient=(0.5, 0.5, 0.5))
    mat = lit.objects[0].material
    assert "occlusion" in mat.structure.maps
    assert mat.occlusion_strength == scenes.MAPS_OCCLUSION_STRENGTH
    assert not [n for n in lit.notes if "occlusionTexture" in n]
    ambient = [x for x in lit.lights if x.module.ambient]
    assert [tuple(x.params["color"]) for x in ambient] == [(0.5, 0.5, 0.5)]  # the one added
    placed = gltf_scene.objects_of(path).objects[0].material
    assert "occlusion" in placed.maps


def test_each_texture_becomes_its_map(tmp_path):
    mat = _material(scenes.maps_plane(tmp_path, EVERY))
    assert mat.structure.maps == DRAWN  # every map it has, in the table's order
    assert mat.kd_source == "texture"
    assert mat.normal_scale == 1.0
    assert len(set(mat.maps.values()) | {mat.texture}) == len(DRAWN) + 1  # an image each
    d = gltf_scene.describe(scenes.maps_plane(tmp_path, EVERY, scale=-0.5, name="s.glb"))
    assert d.objects[0].material.normal_scale == -0.5
    assert not [n for n in d.notes if "Texture" in n]  # nothing left out


def test_maps_on_another_set_or_transform_read_the_second_stream(tmp_path):
    """A texcoord stream is a set moved by a transform: the base colour texture's is the
    first; the first map on another set or transform makes the second, each map on it is
    in second_texcoords, and the mesh's texcoords1 is that set moved (and turned to GL's
    origin at the bottom, as the first)."""
    d = gltf_scene.describe(scenes.maps_plane(tmp_path, EVERY, second=("normal", "emissive"),
                                              name="uv1.glb"))
    (obj,) = d.objects
    assert obj.material.structure.maps == DRAWN  # nothing left out
    assert obj.material.structure.second_texcoords == ("normal", "emissive")
    arrays = d.meshes[obj.mesh]
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float64)  # maps_plane's TEXCOORD_0
    t = scenes.SECOND_TRANSFORM
    moved = uv[:, ::-1] * t["scale"] + t["offset"]  # TEXCOORD_1: u and v swapped
    np.testing.assert_allclose(arrays.texcoords1, np.column_stack(
        [moved[:, 0], 1.0 - moved[:, 1]]), atol=1e-6)
    np.testing.assert_allclose(arrays.texcoords, np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]))
    assert not [n for n in d.notes if "texcoord" in n], d.notes
    # one stream only: no second stream in the mesh or the structure
    one = gltf_scene.describe(scenes.maps_plane(tmp_path, EVERY, name="one.glb"))
    assert one.meshes[one.objects[0].mesh].texcoords1 is None
    assert one.objects[0].material.structure.second_texcoords == ()


def test_a_map_on_a_third_stream_is_left_out_and_said(tmp_path):
    """Two streams are drawn: the base colour texture's (TEXCOORD_0), the normal map's
    (TEXCOORD_1), and the emissive map on TEXCOORD_0 under a transform of its own would be
    a third."""
    path = scenes.maps_plane(tmp_path, EVERY, second=("normal",), name="maps.gltf")

    def moved(tree):
        tree["materials"][0]["emissiveTexture"]["extensions"] = {
            "KHR_texture_transform": {"offset": [0.5, 0.0]}}

    make.edit_json(path, moved, tmp_path / "moved.gltf")
    d = gltf_scene.describe(tmp_path / "moved.gltf")
    mat = d.objects[0].material
    assert set(mat.maps) == {"normal", "metallic_roughness"}
    assert mat.second_texcoords == ("normal",)
    assert any("emissiveTexture reads a third texcoord set" in n for n in d.notes), d.notes

    def same_set_moved(tree):  # on TEXCOORD_0, moved: the second stream is that
        tree["materials"][0]["normalTexture"] = {"index": 0, "extensions": {
            "KHR_texture_transform": {"offset": [0.5, 0.0]}}}
        tree["meshes"][0]["primitives"][0]["attributes"].pop("TEXCOORD_1")

    make.edit_json(path, same_set_moved, tmp_path / "same.gltf")
    d = gltf_scene.describe(tmp_path / "same.gltf")
    mat = d.objects[0].material
    assert mat.second_texcoords == ("normal",) and set(mat.maps) == set(DRAWN)
    arrays = d.meshes[d.objects[0].mesh]
    np.testing.assert_allclose(arrays.texcoords1[:, 0], arrays.texcoords[:, 0] + 0.5)


def test_without_a_base_colour_texture_the_first_map_gives_the_texcoords(tmp_path):
    d = gltf_scene.describe(scenes.maps_plane(tmp_path, ("normal", "emissive")))
    mat = d.objects[0].material
    assert mat.kd_source == "uniform" and set(mat.maps) == {"normal", "emissive"}
    assert d.meshes[d.objects[0].mesh].texcoords is not None


def test_a_zero_emissive_factor_emits_nothing_and_occlusion_is_said(tmp_path):
    path = scenes.maps_plane(tmp_path, EVERY, name="maps.gltf")

    def dark(tree):
        tree["materials"][0]["emissiveFactor"] = [0, 0, 0]
        tree["materials"][0]["occlusionTexture"] = {"index": 0, "strength": 0.5}

    make.edit_json(path, dark, tmp_path / "dark.gltf")
    d = gltf_scene.describe(tmp_path / "dark.gltf")
    assert "emissive" not in d.objects[0].material.maps
    assert any("occlusionTexture darkens indirect light only" in n for n in d.notes)


def test_tangents_give_the_normal_maps_frame(tmp_path):
    """A primitive's TANGENT beside a normal map: the frame is the mesh's, its bitangents
    glTF's cross(normal, tangent) * w (w = -1 here: a mirrored frame)."""
    d = gltf_scene.describe(_with_tangents(tmp_path))
    (obj,) = d.objects
    assert obj.material.tangent_frame and obj.material.structure.tangent_frame
    arrays = d.meshes[obj.mesh]
    np.testing.assert_array_equal(arrays.tangents, np.tile([1.0, 0.0, 0.0], (4, 1)))
    np.testing.assert_array_equal(arrays.bitangents, np.tile([0.0, -1.0, 0.0], (4, 1)))
    plain = gltf_scene.describe(scenes.maps_plane(tmp_path, EVERY, name="plain.glb"))
    assert not plain.objects[0].material.tangent_frame


def _with_tangents(folder: Path) -> Path:
    """The maps plane with a TANGENT accessor of (1, 0, 0, -1) at every vertex."""
    path = scenes.maps_plane(folder, EVERY, name="tangents.glb")
    doc = g.GLTF2().load(str(path))
    blob = bytearray(doc.binary_blob())
    while len(blob) % 4:
        blob.append(0)
    data = np.tile(np.array([1, 0, 0, -1], np.float32), (4, 1)).tobytes()
    doc.bufferViews.append(g.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(data)))
    blob += data
    doc.accessors.append(g.Accessor(bufferView=len(doc.bufferViews) - 1,
                                    componentType=g.FLOAT, count=4, type=g.VEC4))
    doc.meshes[0].primitives[0].attributes.TANGENT = len(doc.accessors) - 1
    doc.buffers[0].byteLength = len(blob)
    doc.set_binary_blob(bytes(blob))
    out = folder / "with-tangents.glb"
    doc.save_binary(str(out))
    return out
