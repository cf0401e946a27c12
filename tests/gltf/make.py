"""Small glTF test assets written with pygltflib, for any test that needs a .gltf or .glb.

Each builder writes one file into ``folder`` and returns its path; its geometry and
transforms are the module's constants, so a test derives what it expects from the same
numbers (``HIERARCHY``, ``LIGHTS``, ...) without reading the file back. ``edit_json``
and ``pack_glb`` make the damaged files of the hostile tests.
"""

from __future__ import annotations

import base64
import io
import json
import math
import struct
from pathlib import Path
from typing import Any

import numpy as np
import pygltflib as g
from PIL import Image

FLOAT, UBYTE, USHORT, UINT = g.FLOAT, g.UNSIGNED_BYTE, g.UNSIGNED_SHORT, g.UNSIGNED_INT
_DTYPES = {FLOAT: "<f4", UBYTE: "<u1", USHORT: "<u2", UINT: "<u4", g.BYTE: "<i1",
           g.SHORT: "<i2"}
_TYPES = {1: g.SCALAR, 2: g.VEC2, 3: g.VEC3, 4: g.VEC4}

#: one triangle in the z = 0 plane
TRIANGLE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
#: the unit cube's corners and its 12 triangles (outward, counter-clockwise)
BOX = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)],
               np.float32) * 0.5
BOX_INDICES = np.array([0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                        2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5], np.uint16)
#: the node hierarchy: a root with a matrix (column-major, as glTF writes it), a child
#: and a grandchild with translation, rotation (xyzw), scale
HIERARCHY = {
    "root_matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1],
    "child": {"translation": [0, 1, 0],
              "rotation": [0, math.sin(math.pi / 8), 0, math.cos(math.pi / 8)],
              "scale": [1, 2, 3]},
    "grandchild": {"translation": [5, 0, -1],
                   "rotation": [math.sin(math.pi / 6), 0, 0, math.cos(math.pi / 6)],
                   "scale": [0.5, 0.5, 0.5]},
}
#: KHR_lights_punctual: (light, the node's translation, the node's rotation xyzw)
LIGHTS = [
    ({"type": "point", "color": [1, 0.5, 0.25], "intensity": 40, "range": 12,
      "name": "bulb"}, [1, 2, 3], [0, 0, 0, 1]),
    ({"type": "spot", "intensity": 300, "spot": {"innerConeAngle": 0.2,
                                                 "outerConeAngle": 0.6}},
     [0, 4, 0], [-math.sin(math.pi / 4), 0, 0, math.cos(math.pi / 4)]),  # looks down
    ({"type": "directional", "intensity": 3}, [9, 9, 9],
     [0, math.sin(math.pi / 6), 0, math.cos(math.pi / 6)]),
]
#: the perspective camera: its node's translation and its perspective object
CAMERA = {"translation": [0, 1, 5],
          "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 50, "aspectRatio": 1.5}}
#: the vertex a sparse accessor puts in (sparse_triangle)
SPARSE_VALUE = [5.0, 6.0, 7.0]
#: the textured quad's 2 x 2 image (RGBA rows, top first) and KHR_texture_transform
QUAD_PIXELS = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]],
                        [[0, 0, 255, 255], [255, 255, 255, 128]]], np.uint8)
TEXTURE_TRANSFORM = {"offset": [0.25, 0.5], "rotation": 0.3, "scale": [2, 3]}


class Builder:
    """A pygltflib document and its one buffer, grown an accessor at a time."""

    def __init__(self) -> None:
        self.gltf = g.GLTF2(asset=g.Asset(version="2.0"), scene=0, scenes=[g.Scene(nodes=[])])
        self.blob = bytearray()

    def view(self, data: bytes, stride: int | None = None) -> int:
        while len(self.blob) % 4:
            self.blob.append(0)
        self.gltf.bufferViews.append(g.BufferView(buffer=0, byteOffset=len(self.blob),
                                                  byteLength=len(data), byteStride=stride))
        self.blob += data
        return len(self.gltf.bufferViews) - 1

    def accessor(self, values: Any, component: int = FLOAT, normalized: bool = False,
                 stride: int | None = None) -> int:
        """An accessor of ``values`` ((n,) or (n, k)) stored as ``component``."""
        array = np.asarray(values)
        width = 1 if array.ndim == 1 else array.shape[1]
        stored = array.astype(_DTYPES[component]).reshape(len(array), width)
        if stride:  # interleave: pad each element to ``stride`` bytes
            raw = np.zeros((len(array), stride), np.uint8)
            raw[:, :stored.itemsize * width] = stored.view(np.uint8).reshape(len(array), -1)
            data = raw.tobytes()
        else:
            data = stored.tobytes()
        bounded = component == FLOAT and bool(np.isfinite(stored).all())
        self.gltf.accessors.append(g.Accessor(
            bufferView=self.view(data, stride), componentType=component,
            normalized=normalized or None, count=len(array), type=_TYPES[width],
            min=stored.min(axis=0).tolist() if bounded else None,
            max=stored.max(axis=0).tolist() if bounded else None))
        return len(self.gltf.accessors) - 1

    def mesh(self, primitives: list[g.Primitive], name: str | None = None) -> int:
        self.gltf.meshes.append(g.Mesh(primitives=primitives, name=name))
        return len(self.gltf.meshes) - 1

    def node(self, root: bool = True, **fields: Any) -> int:
        self.gltf.nodes.append(g.Node(**fields))
        n = len(self.gltf.nodes) - 1
        if root:
            self.gltf.scenes[0].nodes.append(n)
        return n

    def triangle_mesh(self, positions: np.ndarray = TRIANGLE, name: str = "tri") -> int:
        return self.mesh([g.Primitive(attributes=g.Attributes(
            POSITION=self.accessor(positions)))], name)

    def save(self, path: Path) -> Path:
        """A .glb (BIN chunk) or a .gltf (the buffer as a base64 data URI), by suffix."""
        blob = bytes(self.blob)
        if path.suffix == ".glb":
            self.gltf.buffers = [g.Buffer(byteLength=len(blob))]
            self.gltf.set_binary_blob(blob)
            self.gltf.save_binary(str(path))
        else:
            uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
            self.gltf.buffers = [g.Buffer(byteLength=len(blob), uri=uri)]
            self.gltf.save_json(str(path))
        return path


def triangle(folder: Path, name: str = "triangle.gltf") -> Path:
    """One non-indexed triangle (TRIANGLE) on one root node, no material."""
    b = Builder()
    b.node(mesh=b.triangle_mesh())
    return b.save(folder / name)


def box(folder: Path, name: str = "box.gltf") -> Path:
    """The indexed unit cube (BOX, BOX_INDICES as uint16) with one red material."""
    b = Builder()
    prim = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(BOX)),
                       indices=b.accessor(BOX_INDICES, USHORT), material=0)
    b.gltf.materials.append(g.Material(name="red", pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[1, 0, 0, 1], metallicFactor=0.25, roughnessFactor=0.75)))
    b.node(mesh=b.mesh([prim], "box"))
    return b.save(folder / name)


def glb(folder: Path, name: str = "box.glb") -> Path:
    """The box of :func:`box` as a .glb: its buffer is the BIN chunk."""
    return box(folder, name)


def hierarchy(folder: Path, name: str = "hierarchy.gltf") -> Path:
    """HIERARCHY: root (matrix) > child (TRS) > grandchild (TRS), a triangle on each."""
    b = Builder()
    mesh = b.triangle_mesh()
    grandchild = b.node(root=False, mesh=mesh, **HIERARCHY["grandchild"])
    child = b.node(root=False, mesh=mesh, children=[grandchild], **HIERARCHY["child"])
    b.node(mesh=mesh, children=[child], matrix=HIERARCHY["root_matrix"])
    return b.save(folder / name)


def two_primitives(folder: Path, name: str = "two.gltf") -> Path:
    """One mesh, "pair": primitive 0 the indexed box, primitive 1 a non-indexed triangle."""
    b = Builder()
    boxed = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(BOX)),
                        indices=b.accessor(BOX_INDICES.astype(np.uint32), UINT))
    tri = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(TRIANGLE + 3)))
    b.node(mesh=b.mesh([boxed, tri], "pair"))
    return b.save(folder / name)


def strip_and_fan(folder: Path, name: str = "strips.gltf") -> Path:
    """Five vertices drawn as a TRIANGLE_STRIP (non-indexed) and as an indexed
    TRIANGLE_FAN over indices 4, 3, 2, 1, 0 (uint8)."""
    b = Builder()
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 2, 0]], np.float32)
    strip = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(points)),
                        mode=g.TRIANGLE_STRIP)
    fan = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(points)),
                      indices=b.accessor(np.array([4, 3, 2, 1, 0]), UBYTE),
                      mode=g.TRIANGLE_FAN)
    b.node(mesh=b.mesh([strip, fan], "strips"))
    return b.save(folder / name)


def png_data_uri(pixels: np.ndarray = QUAD_PIXELS) -> str:
    return "data:image/png;base64," + base64.b64encode(png_bytes(pixels)).decode()


def sparse_triangle(folder: Path, name: str = "sparse.gltf", base: bool = True) -> Path:
    """TRIANGLE whose POSITION accessor is sparse: vertex 2 replaced by SPARSE_VALUE
    (uint8 indices); without ``base`` the accessor has no bufferView (zeros below)."""
    b = Builder()
    positions = b.accessor(TRIANGLE)
    indices = b.view(np.array([2], np.uint8).tobytes())
    values = b.view(np.array([SPARSE_VALUE], np.float32).tobytes())
    acc = b.gltf.accessors[positions]
    acc.sparse = g.Sparse(count=1, indices=g.AccessorSparseIndices(
        bufferView=indices, componentType=UBYTE), values=g.AccessorSparseValues(
        bufferView=values))
    acc.min = acc.max = None
    if not base:
        acc.bufferView = None
    b.node(mesh=b.mesh([g.Primitive(attributes=g.Attributes(POSITION=positions))], "sparse"))
    return b.save(folder / name)


def png_bytes(pixels: np.ndarray = QUAD_PIXELS) -> bytes:
    out = io.BytesIO()
    Image.fromarray(pixels, "RGBA").save(out, "PNG")
    return out.getvalue()


def textured_quad(folder: Path, name: str = "quad.gltf", transform: bool = True,
                  image_in_buffer: bool = False) -> Path:
    """A quad with normals, TEXCOORD_0 as normalized uint16, TEXCOORD_1 as float,
    COLOR_0 as normalized uint8 vec3, and a material whose base colour texture is
    QUAD_PIXELS (an embedded PNG data URI, or a bufferView when ``image_in_buffer``;
    clamped, nearest) with TEXTURE_TRANSFORM (texCoord 1) when ``transform``; its
    emissive has KHR_materials_emissive_strength 4."""
    b = Builder()
    positions = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
    uv0 = np.array([[0, 0], [65535, 0], [65535, 65535], [0, 32768]])
    colors = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [51, 102, 255]])
    prim = g.Primitive(attributes=g.Attributes(
        POSITION=b.accessor(positions), NORMAL=b.accessor(np.tile([0, 0, 1], (4, 1))),
        TEXCOORD_0=b.accessor(uv0, USHORT, normalized=True),
        TEXCOORD_1=b.accessor(positions[:, :2] * 2),
        COLOR_0=b.accessor(colors, UBYTE, normalized=True)),
        indices=b.accessor(np.array([0, 1, 2, 0, 2, 3]), USHORT), material=0)
    b.gltf.images.append(g.Image(bufferView=b.view(png_bytes()), mimeType="image/png")
                         if image_in_buffer else g.Image(uri=png_data_uri()))
    b.gltf.samplers.append(g.Sampler(wrapS=g.CLAMP_TO_EDGE, wrapT=g.MIRRORED_REPEAT,
                                     magFilter=g.NEAREST, minFilter=g.NEAREST))
    b.gltf.textures.append(g.Texture(source=0, sampler=0))
    info = g.TextureInfo(index=0)
    if transform:
        info.extensions = {"KHR_texture_transform": dict(TEXTURE_TRANSFORM, texCoord=1)}
        b.gltf.extensionsUsed.append("KHR_texture_transform")
    b.gltf.extensionsUsed.append("KHR_materials_emissive_strength")
    b.gltf.materials.append(g.Material(
        name="tiles", pbrMetallicRoughness=g.PbrMetallicRoughness(baseColorTexture=info),
        emissiveFactor=[0.5, 0.25, 0], alphaMode="MASK", alphaCutoff=0.3, doubleSided=True,
        extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 4}}))
    b.node(mesh=b.mesh([prim], "quad"))
    return b.save(folder / name)


def lights(folder: Path, name: str = "lights.gltf") -> Path:
    """LIGHTS: a point (range 12), a spot and a directional light, each on its own node,
    and a triangle so the scene has something to light."""
    b = Builder()
    b.node(mesh=b.triangle_mesh())
    b.gltf.extensions = {"KHR_lights_punctual": {"lights": [light for light, _, _ in LIGHTS]}}
    b.gltf.extensionsUsed.append("KHR_lights_punctual")
    for i, (_, translation, rotation) in enumerate(LIGHTS):
        b.node(translation=translation, rotation=rotation,
               extensions={"KHR_lights_punctual": {"light": i}})
    return b.save(folder / name)


def camera(folder: Path, name: str = "camera.gltf") -> Path:
    """Node 2, a root translated by [0, 0, 1], holds an orthographic camera; its child,
    node 1, holds CAMERA, a perspective one ("eye"); node 0 is a triangle."""
    b = Builder()
    b.node(mesh=b.triangle_mesh())
    b.gltf.cameras = [
        g.Camera(type="orthographic", orthographic=g.Orthographic(xmag=1, ymag=1, zfar=10,
                                                                  znear=0.1)),
        g.Camera(type="perspective", name="eye", perspective=g.Perspective(
            **CAMERA["perspective"]))]
    eye = b.node(root=False, camera=1, translation=CAMERA["translation"])
    b.node(camera=0, children=[eye], translation=[0, 0, 1])
    return b.save(folder / name)


def edit_json(path: Path, change: Any, out: Path | None = None) -> Path:
    """The .gltf at ``path`` with ``change(tree)`` applied to its JSON, written to ``out``
    (default: ``path`` itself)."""
    tree = json.loads(path.read_text(encoding="utf-8"))
    change(tree)
    target = out or path
    target.write_text(json.dumps(tree), encoding="utf-8")
    return target


def pack_glb(tree: dict, blob: bytes | None = None, version: int = 2) -> bytes:
    """A .glb's bytes by hand: header, the JSON chunk (space padded), the BIN chunk."""
    text = json.dumps(tree).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob is not None:
        blob += b"\0" * (-len(blob) % 4)
        chunks += struct.pack("<II", len(blob), 0x004E4942) + blob
    return b"glTF" + struct.pack("<II", version, 12 + len(chunks)) + chunks


def glb_parts(path: Path) -> tuple[dict, bytes]:
    """A .glb written by these builders, as (its JSON, its BIN chunk)."""
    data = path.read_bytes()
    size = struct.unpack_from("<I", data, 12)[0]
    tree = json.loads(data[20:20 + size])
    blob_size = struct.unpack_from("<I", data, 20 + size)[0]
    return tree, data[28 + size:28 + size + blob_size]
