"""shadergen.gltf.load on damaged, hostile or unsupported files: each one a UserError
of one line that begins with the file's name and names what the file says (the
extension, the accessor, the node), and never another exception type."""

from __future__ import annotations

import base64
import json
import math
import struct
import tracemalloc
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadergen.errors import UserError
from shadergen.gltf import load
from shadergen.gltf.read import shown_name

from . import make


def refused(path: Path | str | bytes, *words: str) -> str:
    """load(path)'s message, checked: a UserError, one line, the file's name first, and
    each of ``words`` in it."""
    with pytest.raises(Exception) as info:
        load(path)
    assert type(info.value) is UserError, f"{type(info.value).__name__}: {info.value}"
    message = str(info.value)
    assert "\n" not in message and "\r" not in message, message
    assert message.startswith(f"{shown_name(path)}: "), message
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"
    return message


def edited(tmp_path: Path, change: Callable[[dict], object], builder=make.triangle) -> Path:
    return make.edit_json(builder(tmp_path), change)


def glb_edited(tmp_path: Path, change: Callable[[dict, bytearray], object]) -> Path:
    """The box .glb with ``change(tree, blob)`` applied, written again by pack_glb."""
    tree, blob = make.glb_parts(make.glb(tmp_path))
    blob = bytearray(blob)
    change(tree, blob)
    path = tmp_path / "edited.glb"
    path.write_bytes(make.pack_glb(tree, bytes(blob)))
    return path


def write(tmp_path: Path, name: str, data: bytes) -> Path:
    (tmp_path / name).write_bytes(data)
    return tmp_path / name


# -- extensions --------------------------------------------------------------------------


def test_required_extension_not_read(tmp_path):
    refused(edited(tmp_path, lambda t: t.update(extensionsRequired=["KHR_mesh_quantization"],
                                                extensionsUsed=["KHR_mesh_quantization"])),
            "extensionsRequired", "KHR_mesh_quantization")


def test_read_extensions_may_be_required(tmp_path):
    names = ["KHR_lights_punctual", "KHR_texture_transform",
             "KHR_materials_emissive_strength"]
    path = make.edit_json(make.textured_quad(tmp_path),
                          lambda t: t.update(extensionsRequired=names))
    assert load(path).materials[0].base_color_texture is not None


@pytest.mark.parametrize("name", ["KHR_draco_mesh_compression", "EXT_meshopt_compression"])
def test_compression_in_extensions_used_only(tmp_path, name):
    refused(edited(tmp_path, lambda t: t.update(extensionsUsed=[name])), name)


def test_draco_on_a_primitive(tmp_path):
    def change(tree):
        tree["meshes"][0]["primitives"][0]["extensions"] = {
            "KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}}

    refused(edited(tmp_path, change), "mesh 0 primitive 0", "KHR_draco_mesh_compression")


def test_meshopt_on_a_buffer_view(tmp_path):
    def change(tree):
        tree["bufferViews"][0]["extensions"] = {"EXT_meshopt_compression": {"buffer": 0}}

    refused(edited(tmp_path, change), "bufferView 0", "EXT_meshopt_compression")


# -- the container -----------------------------------------------------------------------


def test_truncated_glb_header(tmp_path):
    refused(write(tmp_path, "short.glb", b"glTF\x02\x00"), "truncated GLB", "12-byte header")


def test_truncated_glb_body(tmp_path):
    data = make.glb(tmp_path).read_bytes()
    refused(write(tmp_path, "cut.glb", data[:len(data) - 10]), "truncated GLB",
            f"{len(data)} bytes")


def test_wrong_magic(tmp_path):
    data = make.glb(tmp_path).read_bytes()
    refused(write(tmp_path, "magic.glb", b"glTX" + data[4:]), "not a glTF file",
            "expected a .gltf JSON or .glb", "'glTX'")


def test_glb_version_1(tmp_path):
    data = bytearray(make.glb(tmp_path).read_bytes())
    data[4:8] = struct.pack("<I", 1)
    refused(write(tmp_path, "v1.glb", bytes(data)), "GLB version 1")


def test_chunk_length_past_the_end(tmp_path):
    data = bytearray(make.glb(tmp_path).read_bytes())
    json_size = struct.unpack_from("<I", data, 12)[0]
    data[20 + json_size:24 + json_size] = struct.pack("<I", 1 << 30)  # the BIN chunk
    refused(write(tmp_path, "long.glb", bytes(data)), "chunk 1", "runs past the end")


def test_json_chunk_not_first(tmp_path):
    tree, blob = make.glb_parts(make.glb(tmp_path))
    text = json.dumps(tree).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(blob), 0x004E4942) + blob
    body += struct.pack("<II", len(text), 0x4E4F534A) + text
    data = b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body
    refused(write(tmp_path, "order.glb", data), "first chunk is not JSON")


def test_json_that_does_not_parse(tmp_path):
    refused(write(tmp_path, "bad.gltf", b'{"asset": {"version": "2.0"},'),
            "malformed JSON", "line 1")
    refused(write(tmp_path, "bad.glb", make.pack_glb({})[:20] + b"{oops}  "),
            "malformed JSON")


@pytest.mark.parametrize("data", [b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR", b"hello world",
                                  b'{"meshes": []}', b"[1, 2]", b""])
def test_not_a_gltf_file(tmp_path, data):
    refused(write(tmp_path, "thing.gltf", data), "not a glTF file",
            "expected a .gltf JSON or .glb")


@pytest.mark.parametrize("version", ["1.0", "3.0", 2, None])
def test_asset_version_not_2(tmp_path, version):
    refused(edited(tmp_path, lambda t: t["asset"].update(version=version)), "asset.version",
            "only glTF 2.x")


def test_a_folder(tmp_path):
    (tmp_path / "scene.gltf").mkdir()
    refused(tmp_path / "scene.gltf", "folder")


def test_missing_file(tmp_path):
    refused(tmp_path / "nothing.glb", "not found")


@pytest.mark.parametrize("name", ["new\nline.gltf", "tab\there.gltf", "bad\udcff.gltf"])
def test_odd_bytes_in_the_path(tmp_path, name):
    path = make.triangle(tmp_path, "x.gltf")
    try:
        target = tmp_path / name
        path.rename(target)
    except (OSError, UnicodeEncodeError):
        pytest.skip("the file system cannot hold this name")
    assert len(load(target).primitives) == 1  # a legal name: read
    (target.parent / (target.name + ".bin")).write_bytes(b"junk")
    message = refused(target.parent / (target.name + ".bin"), "not a glTF file")
    assert message.isprintable()


def test_nul_in_the_path(tmp_path):
    refused(str(tmp_path / "a\0b.gltf"), "NUL")


def test_lone_surrogate_in_the_path(tmp_path):
    message = refused(str(tmp_path / "a\ud800b.gltf"), "not valid text")
    assert message.isprintable()


@pytest.mark.parametrize("path", [None, 3, ["a.gltf"], ""])
def test_not_a_path(path):
    with pytest.raises(UserError, match="path"):
        load(path)  # type: ignore[arg-type]


def test_numbers_past_every_range(tmp_path):
    refused(edited(tmp_path, lambda t: t["nodes"][0].update(translation=[10 ** 400, 0, 0])),
            "malformed glTF", "OverflowError")  # pygltflib's own float()
    refused(edited(tmp_path, lambda t: t["extensions"]["KHR_lights_punctual"]["lights"][0]
                   .update(intensity=10 ** 400), make.lights),
            "KHR_lights_punctual light 0.intensity", "finite")
    path = make.triangle(tmp_path)
    path.write_text(path.read_text().replace('"mesh": 0', '"mesh": ' + "9" * 5000))
    refused(path, "malformed JSON", "digits")
    path.write_text('{"asset": ' * 100_000 + "}" * 100_000)
    refused(path, "malformed JSON", "nested too deeply")


def test_pygltflib_exceptions_are_user_errors(tmp_path):
    refused(edited(tmp_path, lambda t: t.update(meshes="x")), "meshes")
    refused(edited(tmp_path, lambda t: t["meshes"][0]["primitives"][0].update(attributes=5)),
            "malformed glTF")
    refused(edited(tmp_path, lambda t: t["nodes"][0].update(translation="abc")),
            "malformed glTF")


# -- buffers and accessors ---------------------------------------------------------------


def test_accessor_past_its_buffer_view(tmp_path):
    refused(edited(tmp_path, lambda t: t["accessors"][0].update(count=4)),
            "accessor 0 (POSITION)", "runs past the end of bufferView 0")


def test_accessor_offset_past_its_buffer_view(tmp_path):
    refused(edited(tmp_path, lambda t: t["accessors"][0].update(byteOffset=4)),
            "accessor 0", "runs past the end of bufferView 0")


def test_buffer_view_past_its_buffer(tmp_path):
    refused(edited(tmp_path, lambda t: t["bufferViews"][0].update(byteLength=400)),
            "bufferView 0", "runs past the end of buffer 0")


def test_buffer_shorter_than_its_byte_length(tmp_path):
    refused(edited(tmp_path, lambda t: t["buffers"][0].update(byteLength=4000)),
            "buffer 0", "byteLength says 4000")


def test_index_past_the_vertex_count(tmp_path):
    def change(tree, blob):
        view = tree["bufferViews"][tree["accessors"][1]["bufferView"]]
        blob[view["byteOffset"]:view["byteOffset"] + 2] = struct.pack("<H", 8)

    refused(glb_edited(tmp_path, change), "index 8 (accessor 1)", "8 vertices")


@pytest.mark.parametrize("value, semantic", [(math.nan, "POSITION"), (math.inf, "NORMAL")])
def test_nan_or_inf(tmp_path, value, semantic):
    b = make.Builder()
    positions = make.TRIANGLE.copy()
    normals = np.tile(np.float32([0, 0, 1]), (3, 1))
    (positions if semantic == "POSITION" else normals)[1, 2] = value
    prim = make.g.Primitive(attributes=make.g.Attributes(POSITION=b.accessor(positions),
                                                         NORMAL=b.accessor(normals)))
    b.node(mesh=b.mesh([prim]))
    refused(b.save(tmp_path / "nan.gltf"), semantic, "NaN or infinity", "element 1")


def test_data_uri_not_base64(tmp_path):
    def change(tree):
        tree["buffers"][0]["uri"] = tree["buffers"][0]["uri"][:-4] + "!!!!"

    refused(edited(tmp_path, change), "buffer 0", "base64 is not valid")


def test_missing_external_buffer(tmp_path):
    refused(edited(tmp_path, lambda t: t["buffers"][0].update(uri="geometry%20data.bin")),
            "buffer 0", "'geometry data.bin' not found")


def test_external_buffer_read(tmp_path):
    path = make.triangle(tmp_path)
    tree = json.loads(path.read_text())
    uri = tree["buffers"][0]["uri"]
    (tmp_path / "tri.bin").write_bytes(base64.b64decode(uri.partition(",")[2]))
    make.edit_json(path, lambda t: t["buffers"][0].update(uri="tri.bin"))
    assert len(load(path).primitives) == 1


@pytest.mark.parametrize("uri", ["http://example.com/a.bin", "/etc/passwd", "a\nb.bin"])
def test_uris_not_beside_the_file(tmp_path, uri):
    refused(edited(tmp_path, lambda t: t["buffers"][0].update(uri=uri)), "buffer 0.uri")


def test_glb_buffer_without_bin_chunk(tmp_path):
    tree, _ = make.glb_parts(make.glb(tmp_path))
    refused(write(tmp_path, "nobin.glb", make.pack_glb(tree)), "buffer 0 has no uri")


def test_missing_position(tmp_path):
    refused(edited(tmp_path, lambda t: t["meshes"][0]["primitives"][0].update(
        attributes={"NORMAL": 0})), "mesh 0 primitive 0", "no POSITION")


def test_count_zero(tmp_path):
    refused(edited(tmp_path, lambda t: t["accessors"][0].update(count=0)),
            "accessor 0 (POSITION).count", "must be >= 1")


@pytest.mark.parametrize("fields, words", [
    ({"componentType": 5121}, ("VEC3 of UNSIGNED_BYTE", "not valid for POSITION")),
    ({"type": "VEC2"}, ("VEC2 of FLOAT", "not valid for POSITION")),
    ({"componentType": 9999}, ("componentType 9999", "not a glTF accessor type")),
    ({"type": "VEC7"}, ("type 'VEC7'",)),
])
def test_accessor_type_invalid_for_its_semantic(tmp_path, fields, words):
    refused(edited(tmp_path, lambda t: t["accessors"][0].update(fields)), "accessor 0",
            *words)


def test_float_indices(tmp_path):
    refused(edited(tmp_path, lambda t: t["meshes"][0]["primitives"][0].update(indices=0)),
            "accessor 0 (indices)", "not valid for indices")


@pytest.mark.parametrize("change, words", [
    (lambda s: s.update(count=5), ("accessor 0 (POSITION).sparse.count = 5", "3 elements")),
    (lambda s: s["indices"].update(componentType=5126), ("sparse.indices.componentType",)),
    (lambda s: s["indices"].update(byteOffset=3), ("sparse.indices", "runs past the end")),
    (lambda s: s["values"].update(byteOffset=4), ("sparse.values", "runs past the end")),
    (lambda s: s.update(values=None), ("needs both indices and values",)),
])
def test_bad_sparse_accessor(tmp_path, change, words):
    refused(edited(tmp_path, lambda t: change(t["accessors"][0]["sparse"]),
                   make.sparse_triangle), *words)


def test_sparse_index_past_the_count(tmp_path):
    path = make.sparse_triangle(tmp_path, "s.glb")
    tree, blob = make.glb_parts(path)
    view = tree["bufferViews"][tree["accessors"][0]["sparse"]["indices"]["bufferView"]]
    blob = bytearray(blob)
    blob[view["byteOffset"]] = 3  # the one index: 3, past the 3 vertices
    path.write_bytes(make.pack_glb(tree, bytes(blob)))
    refused(path, "sparse.indices must increase strictly", "3 elements")


@pytest.mark.parametrize("where, change, words", [
    ("material", lambda t: t["meshes"][0]["primitives"][0].update(material=3),
     ("mesh 0 primitive 0.material = 3", "1 materials")),
    ("mesh", lambda t: t["nodes"][0].update(mesh=5), ("node 0.mesh = 5", "1 meshes")),
    ("node", lambda t: t["scenes"][0].update(nodes=[7]), ("scenes[0].nodes[0] = 7",)),
    ("child", lambda t: t["nodes"][0].update(children=[9]), ("node 0.children",)),
    ("accessor", lambda t: t["meshes"][0]["primitives"][0]["attributes"].update(POSITION=12),
     ("attributes.POSITION = 12", "2 accessors")),
    ("scene", lambda t: t.update(scene=4), ("scene = 4",)),
    ("bufferView", lambda t: t["accessors"][0].update(bufferView=6), ("bufferView = 6",)),
    ("negative", lambda t: t["nodes"][0].update(mesh=-1), ("node 0.mesh = -1",)),
])
def test_index_out_of_range(tmp_path, where, change, words):
    refused(edited(tmp_path, change, make.box), "out of range" if where != "negative"
            else ">= 0", *words)


def test_huge_count_allocates_nothing(tmp_path):
    tracemalloc.start()
    try:
        refused(edited(tmp_path, lambda t: t["accessors"][0].update(count=10 ** 12)),
                "accessor 0 (POSITION)", "1000000000000 elements", "runs past the end")
        refused(edited(tmp_path, lambda t: t["accessors"][0].update(count=10 ** 12,
                                                                    bufferView=None)),
                "accessor 0", "more than 64 MB of zeros")
        assert tracemalloc.get_traced_memory()[1] < 64 << 20
    finally:
        tracemalloc.stop()


def test_bad_stride(tmp_path):
    refused(edited(tmp_path, lambda t: t["bufferViews"][0].update(byteStride=8)),
            "bufferView 0.byteStride = 8", "12-byte elements")


def test_triangle_count_not_a_multiple_of_three(tmp_path):
    refused(edited(tmp_path, lambda t: t["accessors"][1].update(count=35), make.box),
            "35 indices", "multiple of 3")


# -- images ------------------------------------------------------------------------------


def test_image_that_does_not_decode(tmp_path):
    bad = "data:image/png;base64," + base64.b64encode(b"\x89PNG not really").decode()
    refused(edited(tmp_path, lambda t: t["images"][0].update(uri=bad), make.textured_quad),
            "image 0", "does not decode")


def test_missing_image_file(tmp_path):
    refused(edited(tmp_path, lambda t: t["images"][0].update(uri="tiles.png"),
                   make.textured_quad), "image 0", "'tiles.png' not found")


def test_image_too_large(tmp_path):
    import zlib

    width = height = 100_000  # the header says 10^10 pixels; the data is a few bytes
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)

    def chunk(kind: bytes, body: bytes) -> bytes:
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body)))

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"")) \
        + chunk(b"IEND", b"")
    uri = "data:image/png;base64," + base64.b64encode(png).decode()
    refused(edited(tmp_path, lambda t: t["images"][0].update(uri=uri), make.textured_quad),
            "image 0 has more than 67108864 pixels")
    width, height = 9000, 9000  # past our limit, below Pillow's own
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"")) \
        + chunk(b"IEND", b"")
    uri = "data:image/png;base64," + base64.b64encode(png).decode()
    refused(edited(tmp_path, lambda t: t["images"][0].update(uri=uri), make.textured_quad),
            "image 0 has more than 67108864 pixels (9000 x 9000)")


def test_colour_factor_out_of_range(tmp_path):
    refused(edited(tmp_path, lambda t: t["materials"][0]["pbrMetallicRoughness"].update(
        baseColorFactor=[1, 2, 0, 1]), make.box),
        "material 0.pbrMetallicRoughness.baseColorFactor", "[0, 1]")


def test_texcoord_2(tmp_path):
    def change(tree):
        tree["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"][
            "KHR_texture_transform"]["texCoord"] = 2

    refused(edited(tmp_path, change, make.textured_quad), "TEXCOORD_2")


# -- the scene graph ---------------------------------------------------------------------


def test_cycle_in_children(tmp_path):
    # make.hierarchy: node 2 (the root) > 1 > 0; 0's child 2 closes the ring
    refused(edited(tmp_path, lambda t: t["nodes"][0].update(children=[2]), make.hierarchy),
            "node 0 is its own ancestor (children 0 -> 2 -> 1 -> 0)", "a cycle")


def test_cycle_out_of_the_scene(tmp_path):
    def change(tree):
        tree["nodes"] += [{"children": [4]}, {"children": [3]}]  # nodes 3 and 4, undrawn

    refused(edited(tmp_path, change, make.hierarchy), "children 3 -> 4 -> 3")


def test_node_with_two_parents(tmp_path):
    refused(edited(tmp_path, lambda t: t["nodes"][2].update(children=[1, 0]),
                   make.hierarchy), "node 0", "must form trees")


def test_deep_chain_is_no_recursion_error(tmp_path):
    def change(tree):
        tree["nodes"] = [{"children": [i + 1]} for i in range(20_000)] + [{"mesh": 0}]
        tree["scenes"][0]["nodes"] = [0]

    assert len(load(edited(tmp_path, change)).primitives) == 1


@pytest.mark.parametrize("field, value, words", [
    ("rotation", [0, 0, 0, 0], ("node 0.rotation", "unit quaternion")),
    ("matrix", [1] * 15, ("node 0.matrix", "16 numbers")),
    ("scale", [1, "x", 1], ("malformed glTF",)),
    ("translation", [1e308, 0, 0], ()),
])
def test_bad_transforms(tmp_path, field, value, words):
    def change(tree):
        tree["nodes"][0][field] = value
        if field == "translation":  # finite, but its children's world overflows
            tree["nodes"][0]["scale"] = [1e308] * 3
            tree["nodes"][0]["children"] = [1]
            tree["nodes"].append({"translation": [1e308, 0, 0], "mesh": 0})

    refused(edited(tmp_path, change), *(words or ("node 1's world matrix overflows",)))


def test_bad_lights(tmp_path):
    def change(tree):
        tree["extensions"]["KHR_lights_punctual"]["lights"][1]["spot"] = {
            "innerConeAngle": 0.7, "outerConeAngle": 0.6}

    refused(edited(tmp_path, change, make.lights), "KHR_lights_punctual light 1",
            "innerConeAngle (0.7) must be < outerConeAngle (0.6)")
    refused(edited(tmp_path, lambda t: t["nodes"][1]["extensions"]["KHR_lights_punctual"]
                   .update(light=9), make.lights), "light = 9", "out of range")


def test_bad_camera(tmp_path):
    refused(edited(tmp_path, lambda t: t["cameras"][1]["perspective"].update(zfar=0.01),
                   make.camera), "camera 1.perspective.zfar", "must be > znear")


# -- the promise: nothing but UserError ---------------------------------------------------


@settings(max_examples=150)
@given(st.data())
def test_damaged_bytes_are_user_errors_or_load(tmp_path_factory, data):
    """Any byte of a .glb or .gltf changed, or the file cut short: loaded, or refused
    with a UserError; no other exception type."""
    folder = tmp_path_factory.mktemp("fuzz")
    source = data.draw(st.sampled_from([make.glb, make.textured_quad, make.lights,
                                         make.sparse_triangle]))(folder)
    raw = bytearray(source.read_bytes())
    for _ in range(data.draw(st.integers(1, 4))):
        at = data.draw(st.integers(0, len(raw) - 1))
        raw[at] = data.draw(st.integers(0, 255))
    if data.draw(st.booleans()):
        raw = raw[:data.draw(st.integers(0, len(raw)))]
    source.write_bytes(bytes(raw))
    try:
        load(source)
    except UserError as exc:
        assert "\n" not in str(exc) and str(exc).startswith(shown_name(source))


@settings(max_examples=150)
@given(st.data())
def test_damaged_json_values_are_user_errors_or_load(tmp_path_factory, data):
    """Any value of the JSON replaced by another JSON value: loaded or a UserError."""
    folder = tmp_path_factory.mktemp("fuzzjson")
    path = data.draw(st.sampled_from([make.box, make.textured_quad, make.lights,
                                      make.camera, make.hierarchy]))(folder)
    tree = json.loads(path.read_text())
    spots: list[tuple[object, object]] = []

    def walk(node: object) -> None:
        items = node.items() if isinstance(node, dict) else (
            enumerate(node) if isinstance(node, list) else ())
        for key, value in items:
            if not (isinstance(value, str) and value.startswith("data:")):
                spots.append((node, key))
            walk(value)

    walk(tree)
    values = st.one_of(st.none(), st.booleans(), st.integers(-2, 70000),
                       st.sampled_from([1e300, -0.5, 2 ** 40, 5126, "", "VEC3", [], {},
                                        [0, 0, 0], {"a": 1}]))
    for _ in range(data.draw(st.integers(1, 3))):
        node, key = data.draw(st.sampled_from(spots))
        node[key] = data.draw(values)  # type: ignore[index]
    path.write_text(json.dumps(tree))
    try:
        load(path)
    except UserError as exc:
        assert "\n" not in str(exc) and str(exc).startswith(shown_name(path))
