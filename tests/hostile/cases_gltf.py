"""Issue 25's hostile inputs: glTF files that cannot be read, given to every command that
takes one (render, generate, web), each one line naming the file and what it says. The
reader's own suite (tests/gltf/test_load_hostile.py) holds every refusal of ``load``;
these hold the commands to the same promise: status 2, one line, nothing written.
cases.py adds them to its table."""

from __future__ import annotations

import base64
import json
import struct
from pathlib import Path
from typing import Any

from gltf.make import png_data_uri  # tests/gltf (pytest puts tests/ on sys.path)

from .cases import Case, toml

#: a triangle's three positions, float32
_TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def _uri(data: bytes) -> str:
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def _gltf(**changes: Any) -> str:
    """A one-triangle glTF, valid but for ``changes`` (top-level fields replaced)."""
    doc: dict[str, Any] = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": _uri(_TRIANGLE)}]}
    doc.update(changes)
    return json.dumps(doc)


#: (what, file name, content, a part of the one line)
_FILES: list[tuple[str, str, str | bytes, str]] = [
    ("a truncated GLB", "bad.glb", b"glTF\x02\x00\x00\x00\xff\x00\x00\x00", "truncated GLB"),
    ("a .glb that is not glTF", "bad.glb", b"hello there", "not a glTF file"),
    ("glTF JSON that does not parse", "bad.gltf", '{"asset": ', "malformed JSON"),
    ("a data URI that is not base64", "bad.gltf",
     _gltf(buffers=[{"byteLength": 36, "uri": "data:application/octet-stream;base64,@@@"}]),
     "base64 is not valid"),
    ("an extension required and not read", "bad.gltf",
     _gltf(extensionsRequired=["KHR_materials_volume"], extensionsUsed=["KHR_materials_volume"]),
     "KHR_materials_volume"),
    ("Draco compression", "bad.gltf", _gltf(extensionsUsed=["KHR_draco_mesh_compression"]),
     "KHR_draco_mesh_compression"),
    ("an accessor past its buffer view", "bad.gltf", _gltf(accessors=[
        {"bufferView": 0, "componentType": 5126, "count": 30, "type": "VEC3"}]),
     "runs past the end of bufferView 0"),
    ("NaN in POSITION", "bad.gltf", _gltf(buffers=[{"byteLength": 36, "uri": _uri(
        struct.pack("<9f", float("nan"), 0, 0, 1, 0, 0, 0, 1, 0))}]), "NaN or infinity"),
    ("a missing external buffer", "bad.gltf",
     _gltf(buffers=[{"byteLength": 36, "uri": "missing.bin"}]), "'missing.bin' not found"),
    ("glTF 1.0", "bad.gltf", _gltf(asset={"version": "1.0"}), "only glTF 2.x is read"),
    ("a mesh index out of range", "bad.gltf", _gltf(nodes=[{"mesh": 7}]),
     "node 0.mesh = 7 is out of range"),
    ("a node that is its own child", "bad.gltf", _gltf(nodes=[{"mesh": 0, "children": [0]}]),
     "a cycle"),
    ("a normal map's scale of 1e300", "bad.gltf", _gltf(
        materials=[{"normalTexture": {"index": 0, "scale": 1e300}}],
        textures=[{"source": 0}], images=[{"uri": png_data_uri()}],
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}]),
     "material 0.normalTexture.scale = 1e+300"),
    # each number finite, their product not: TEXCOORD_0 (1, 1, 0) moved by a scale of 1e300
    ("a texture transform past float32", "bad.gltf", _gltf(
        accessors=[{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                   {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"}],
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {
            "index": 0, "extensions": {"KHR_texture_transform": {"scale": [1e300, 1e300]}}}}}],
        extensionsUsed=["KHR_texture_transform"],
        textures=[{"source": 0}], images=[{"uri": png_data_uri()}],
        meshes=[{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                 "material": 0}]}]),
     "TEXCOORD_0 moved by its KHR_texture_transform leaves the float32 range"),
]


def _commands() -> list[Case]:
    out = []
    for what, name, content, expect in _FILES:
        for command in ("render", "generate", "web"):
            args = (command, name, "-o", "out.png" if command == "render" else "out")
            out.append(Case(f"glTF {command}: {what}", args, expect, ((name, content),),
                            gl=command == "render"))
    return out


def _maps() -> list[Case]:
    """A glTF file with maps through the deferred pipeline, which cannot carry them."""
    scenes = Path(__file__).resolve().parents[1] / "web" / "scenes"
    glb, occlusion = ((scenes / name).read_bytes() for name in ("maps.glb", "occlusion.glb"))
    return [Case("glTF render --pipeline deferred of a file with maps",
                 ("render", "maps.glb", "--pipeline", "deferred", "-o", "out.png"),
                 "deferred shading does not carry a material's maps (normal, "
                 "metallic_roughness, emissive)", (("maps.glb", glb),), gl=True),
            Case("glTF render --pipeline deferred --gltf-ambient of a file with an "
                 "occlusion texture", ("render", "ao.glb", "--pipeline", "deferred",
                                       "--gltf-ambient", "0.5", "-o", "out.png"),
                 "deferred shading does not carry a material's maps (metallic_roughness, "
                 "emissive, occlusion)", (("ao.glb", occlusion),), gl=True)]


def _ambient() -> list[Case]:
    """--gltf-ambient: an irradiance (one number or three, finite, at least 0), for a glTF
    file only."""
    glb = (Path(__file__).resolve().parents[1] / "web" / "scenes" / "occlusion.glb"
           ).read_bytes()
    files = (("ao.glb", glb),)
    out = [Case(f"glTF {command} --gltf-ambient {text}",
                (command, "ao.glb", "--gltf-ambient", text, "-o",
                 "out.png" if command == "render" else "out"),
                f"--gltf-ambient '{text}': give one number or R,G,B", files)
           for command in ("render", "generate", "web")
           for text in ("nan", "-1", "1,2", "0.5,0.5,inf", "bright", "1e999", "3.5e38")]
    out.append(Case("--gltf-ambient with a TOML scene", ("generate", "bad.toml",
                                                          "--gltf-ambient", "0.5"),
                    "--gltf-ambient goes with a glTF file, and 'bad.toml' is a scene file",
                    toml('[[lights]]\nkind = "ambient"\n[[objects]]\nmesh = "sphere"\n')))
    out.append(Case("--gltf-ambient with the showcase", ("render", "--gltf-ambient", "0.5",
                                                          "-o", "out.png"),
                    "--gltf-ambient '0.5' goes with a glTF file, and none is given"))
    return out


CLI_CASES: list[Case] = _commands() + _maps() + _ambient()
