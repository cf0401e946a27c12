"""Khronos's glTF sample models (tests/gltf/samples, copied byte for byte from
KhronosGroup/glTF-Sample-Assets; README.md there names each source and licence) read and
drawn by ``shadergen.gltf.load``, ``gltf_scene.describe`` and ``shadergen render``.

Every expectation comes from the file itself, read here with the json module and a small
reader of its own (data-URI buffers, float and unsigned accessors, node matrices and TRS),
not from shadergen's reader: the counts of primitives, materials and cameras; the notes
the file's skins, animations and orthographic cameras earn; where the model lies in the
image (each pixel's ray cast against the file's triangles, seen from the file's first
perspective camera, else from the camera ``describe`` frames); the base colour texture's
texels and the vertex colours at the pixels that show them.
"""

from __future__ import annotations

import base64
import io
import json
import math
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

SAMPLES = Path(__file__).parent / "samples"
NAMES = ("AnimatedTriangle", "BoxTextured", "BoxVertexColors", "Cameras")
W, H = 160, 120
#: a pixel brighter than this (any channel, 8-bit sRGB) is lit; the background is black
LIT = 8


def _path(name: str) -> Path:
    return SAMPLES / name / f"{name}.gltf"


@lru_cache(maxsize=None)
def _tree(name: str) -> dict:
    return json.loads(_path(name).read_text(encoding="utf-8"))


# --- the file read here, apart from shadergen.gltf -------------------------------------

def _buffer(tree: dict, i: int) -> bytes:
    uri = tree["buffers"][i]["uri"]
    assert uri.startswith("data:") and ";base64," in uri  # the samples are self-contained
    return base64.b64decode(uri.split(",", 1)[1])


_COMPONENTS = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def _accessor(tree: dict, i: int) -> np.ndarray:
    acc = tree["accessors"][i]
    view = tree["bufferViews"][acc["bufferView"]]
    data = _buffer(tree, view["buffer"])
    dtype = np.dtype(_COMPONENTS[acc["componentType"]]).newbyteorder("<")
    width = _WIDTHS[acc["type"]]
    stride = view.get("byteStride", dtype.itemsize * width)
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = [np.frombuffer(data, dtype, width, start + k * stride)
            for k in range(acc["count"])]
    out = np.array(rows, np.float64)
    if acc.get("normalized") and dtype.kind == "u":
        out /= np.iinfo(dtype).max
    return out if width > 1 else out[:, 0]


def _local(node: dict) -> np.ndarray:
    if "matrix" in node:
        return np.array(node["matrix"], np.float64).reshape(4, 4).T  # column-major
    q = np.asarray(node.get("rotation", (0.0, 0.0, 0.0, 1.0)), np.float64)
    x, y, z, w = q / np.linalg.norm(q)  # Cameras.gltf's is unit to 3e-6 only
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.asarray(node.get("scale", (1.0, 1.0, 1.0)))
    m[:3, 3] = node.get("translation", (0.0, 0.0, 0.0))
    return m


def _placed(tree: dict) -> list[tuple[int, np.ndarray]]:
    """Every node of the default scene with its world matrix, depth first."""
    out = []

    def walk(n: int, parent: np.ndarray) -> None:
        world = parent @ _local(tree["nodes"][n])
        out.append((n, world))
        for c in tree["nodes"][n].get("children", []):
            walk(c, world)

    for n in tree["scenes"][tree.get("scene", 0)]["nodes"]:
        walk(n, np.eye(4))
    return out


def _triangles(tree: dict) -> list[dict]:
    """Each drawn primitive's world-space triangles (t, 3, 3) and its per-corner
    attributes (t, 3, k) as the file has them, with its material index."""
    out = []
    for n, world in _placed(tree):
        node = tree["nodes"][n]
        if "mesh" not in node:
            continue
        for prim in tree["meshes"][node["mesh"]]["primitives"]:
            assert prim.get("mode", 4) == 4
            attrs = {k: _accessor(tree, a) for k, a in prim["attributes"].items()}
            pos = attrs["POSITION"] @ world[:3, :3].T + world[:3, 3]
            idx = (_accessor(tree, prim["indices"]).astype(int) if "indices" in prim
                   else np.arange(len(pos))).reshape(-1, 3)
            out.append({"corners": pos[idx], "material": prim.get("material"),
                        **{k: v[idx] for k, v in attrs.items()}})
    return out


def _perspective_camera(tree: dict) -> tuple[np.ndarray, float] | None:
    """(world matrix, yfov) of the first perspective camera the default scene places."""
    for n, world in _placed(tree):
        c = tree["nodes"][n].get("camera")
        if c is not None and tree["cameras"][c]["type"] == "perspective":
            return world, tree["cameras"][c]["perspective"]["yfov"]
    return None


# --- the render, and what a ray from each pixel meets --------------------------------

@lru_cache(maxsize=None)
def _render(name: str, out_dir: str) -> tuple[subprocess.CompletedProcess, np.ndarray | None]:
    from PIL import Image

    png = Path(out_dir) / f"{name}.png"
    done = subprocess.run([sys.executable, "-m", "shadergen", "render", str(_path(name)),
                           "-o", str(png), "--size", f"{W}x{H}", "--encoding", "srgb"],
                          capture_output=True, text=True, timeout=300)
    image = (np.asarray(Image.open(png).convert("RGB"), np.float64)
             if done.returncode == 0 and png.exists() else None)
    return done, image


@pytest.fixture(scope="module")
def out_dir(tmp_path_factory) -> str:
    return str(tmp_path_factory.mktemp("samples"))


def _eye(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(position, forward, up, vertical fov in radians): the file's first perspective
    camera, else the one ``describe`` frames (the file has no view of its own to hold
    the framing to)."""
    found = _perspective_camera(_tree(name))
    if found is not None:
        world, yfov = found
        return (world[:3, 3], -world[:3, 2] / np.linalg.norm(world[:3, 2]),
                world[:3, 1] / np.linalg.norm(world[:3, 1]), yfov)
    from shadergen import gltf_scene

    cam = gltf_scene.describe(_path(name)).camera
    position = np.array(cam.position)
    forward = np.subtract(cam.look_at, position)
    return position, forward / np.linalg.norm(forward), np.array(cam.up), math.radians(cam.fov)


@lru_cache(maxsize=None)
def _hits(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each pixel centre: the index of the nearest triangle its ray meets (-1: none,
    over every primitive's triangles in order) and that point's barycentrics (h, w, 3)."""
    position, forward, up, fov = _eye(name)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    t = math.tan(fov / 2.0)
    xs = ((np.arange(W) + 0.5) / W * 2.0 - 1.0) * t * W / H
    ys = (1.0 - (np.arange(H) + 0.5) / H * 2.0) * t
    rays = (forward + xs[None, :, None] * right + ys[:, None, None] * true_up).reshape(-1, 3)
    corners = np.concatenate([p["corners"] for p in _triangles(_tree(name))])
    best = np.full(len(rays), np.inf)
    which = np.full(len(rays), -1)
    bary = np.zeros((len(rays), 3))
    for k, (a, b, c) in enumerate(corners):  # Moller-Trumbore, both faces
        e1, e2 = b - a, c - a
        p = np.cross(rays, e2)
        det = p @ e1
        ok = np.abs(det) > 1e-12
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = position - a
        u = (p @ s) * inv
        q = np.cross(s, e1)
        v = (rays @ q) * inv
        dist = (q @ e2) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (dist > 0) & (dist < best)
        best[hit], which[hit] = dist[hit], k
        bary[hit] = np.column_stack([1 - u - v, u, v])[hit]
    return which.reshape(H, W), bary.reshape(H, W, 3), corners


def _grow(mask: np.ndarray) -> np.ndarray:
    """``mask`` and its 8 neighbours."""
    out = mask.copy()
    padded = np.pad(mask, 1)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            out |= padded[1 + dy:1 + dy + H, 1 + dx:1 + dx + W]
    return out


def _interior(covered: np.ndarray) -> np.ndarray:
    return ~_grow(~covered)


def _attribute(name: str, key: str) -> np.ndarray:
    """The attribute ``key`` at each pixel's hit point (interpolated, as glTF does in the
    world, so perspective-correct), NaN where no ray meets the model."""
    which, bary, _ = _hits(name)
    values = np.concatenate([p[key] for p in _triangles(_tree(name))])
    out = np.full((H, W, values.shape[-1]), np.nan)
    hit = which >= 0
    out[hit] = np.einsum("pk,pkc->pc", bary[hit], values[which[hit]])
    return out


def _linear(srgb: np.ndarray) -> np.ndarray:
    c = srgb / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


# --- the tests ------------------------------------------------------------------------

@pytest.mark.parametrize("name", NAMES)
def test_load_reads_what_the_json_holds(name):
    from shadergen.gltf import load

    tree = _tree(name)
    scene = load(_path(name))
    drawn = [tree["nodes"][n]["mesh"] for n, _ in _placed(tree) if "mesh" in tree["nodes"][n]]
    assert len(scene.primitives) == sum(len(tree["meshes"][m]["primitives"]) for m in drawn)
    assert len(scene.materials) == len(tree.get("materials", []))
    assert len(scene.lights) == len(
        tree.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", []))
    found = _perspective_camera(tree)
    if found is None:
        assert scene.camera is None
    else:
        assert scene.camera is not None and scene.camera.yfov == found[1]
        np.testing.assert_allclose(scene.camera.world, found[0], atol=1e-12)
    # positions as placed: the bounds hold every corner of the file's triangles
    corners = np.concatenate([p["corners"] for p in _triangles(tree)]).reshape(-1, 3)
    low, high = scene.bounds()
    np.testing.assert_allclose(low, corners.min(axis=0), atol=1e-6)
    np.testing.assert_allclose(high, corners.max(axis=0), atol=1e-6)


@pytest.mark.parametrize("name", NAMES)
def test_notes_say_what_is_left_out(name):
    from shadergen.gltf import load

    tree = _tree(name)
    notes = " | ".join(load(_path(name)).notes)
    assert ("bind pose" in notes) == bool(tree.get("skins"))
    assert ("animations are not played" in notes) == bool(tree.get("animations"))
    ortho = [c for c in tree.get("cameras", []) if c["type"] == "orthographic"]
    assert ("orthographic" in notes) == bool(ortho)


@pytest.mark.parametrize("name", NAMES)
def test_render_draws_the_model_where_it_lies(name, out_dir):
    """Exit 0 and a PNG of the size asked; lit pixels cover a fair share of the image and
    lie where the file's triangles are: every pixel whose ray meets them (but for a
    one-pixel band at their outline, which multisampling blends) is lit, no pixel away
    from them is."""
    done, image = _render(name, out_dir)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert image is not None and image.shape == (H, W, 3)
    lit = image.max(axis=2) > LIT
    which, _, _ = _hits(name)
    covered = which >= 0
    assert covered.mean() > 0.05  # the view holds the model (a check of the test itself)
    assert lit.mean() > 0.5 * covered.mean()
    inside = _interior(covered)
    assert lit[inside].all(), f"{(~lit[inside]).sum()} pixels on the model are dark"
    assert not lit[~_grow(covered)].any(), \
        f"{lit[~_grow(covered)].sum()} lit pixels where the model is not"
    # the middle of the model's projection is lit
    ys, xs = np.nonzero(inside)
    k = np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2)
    assert lit[ys[k], xs[k]]


def test_cameras_uses_the_files_perspective_camera():
    from shadergen import gltf_scene

    tree = _tree("Cameras")
    first = next(c for c in tree["cameras"] if c["type"] == "perspective")
    cam = gltf_scene.describe(_path("Cameras")).camera
    assert cam.fov == pytest.approx(math.degrees(first["perspective"]["yfov"]), abs=1e-12)
    world, _ = _perspective_camera(tree)
    np.testing.assert_allclose(cam.position, world[:3, 3], atol=1e-12)
    np.testing.assert_allclose(np.subtract(cam.look_at, cam.position), -world[:3, 2],
                               atol=1e-12)
    assert cam.near == first["perspective"]["znear"]
    assert cam.far == first["perspective"]["zfar"]


def _texture(name: str) -> tuple[np.ndarray, dict]:
    """The base colour texture's image (h, w, 3) sRGB bytes, row 0 the top, decoded here
    with Pillow from the file's data URI, and its material."""
    from PIL import Image

    tree = _tree(name)
    (mat,) = tree["materials"]
    tex = tree["textures"][mat["pbrMetallicRoughness"]["baseColorTexture"]["index"]]
    uri = tree["images"][tex["source"]]["uri"]
    data = base64.b64decode(uri.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), np.float64), mat


def test_box_textured_shows_its_texture(out_dir):
    """Where the box is, each pixel shows the texel its ray's uv names (glTF's (0, 0) the
    image's top left, REPEAT): lit by the headlight along the view, a rough dielectric
    shows its base colour within a few levels, so most interior pixels lie within 40
    levels of their texel (mipmapping blends the logo's edges); and the texture's
    dominant colours each appear."""
    done, image = _render("BoxTextured", out_dir)
    assert done.returncode == 0, done.stderr
    texels, mat = _texture("BoxTextured")
    assert "baseColorFactor" not in mat["pbrMetallicRoughness"]  # white: the texel itself
    which, _, _ = _hits("BoxTextured")
    inside = _interior(which >= 0)
    uv = _attribute("BoxTextured", "TEXCOORD_0")[inside]
    th, tw = texels.shape[:2]
    cols = np.floor(np.mod(uv[:, 0], 1.0) * tw).astype(int) % tw
    rows = np.floor(np.mod(uv[:, 1], 1.0) * th).astype(int) % th
    expected = texels[rows, cols]
    shown = image[inside]
    close = np.abs(shown - expected).max(axis=1) <= 40
    assert close.mean() > 0.85, f"{close.mean():.3f} of the box's pixels show their texel"
    # the texture's dominant colours (those covering 5% of it or more) are all drawn
    keys, counts = np.unique(texels.reshape(-1, 3), axis=0, return_counts=True)
    dominant = keys[counts > 0.05 * len(texels.reshape(-1, 3))]
    assert len(dominant) >= 3
    for colour in dominant:
        near = np.abs(shown - colour).max(axis=1) <= 24
        assert near.mean() > 0.02, f"texture colour {colour} is not drawn"


def test_box_vertex_colors_shows_its_colours(out_dir):
    """COLOR_0 reaches the image: at each interior pixel the drawn colour (linear) is the
    interpolated vertex colour up to a grey factor (the default material's shading), its
    chromaticity within 0.02 at 95% of them; and the four corners of the face seen show
    their own, distinct colours."""
    done, image = _render("BoxVertexColors", out_dir)
    assert done.returncode == 0, done.stderr
    tree = _tree("BoxVertexColors")
    assert "materials" not in tree  # glTF's default material: white, so COLOR_0 alone
    which, _, _ = _hits("BoxVertexColors")
    inside = _interior(which >= 0)
    expected = _attribute("BoxVertexColors", "COLOR_0")[inside][:, :3]
    shown = _linear(image[inside])
    assert (expected.sum(axis=1) > 0.3).all()  # no black corner faces the view

    def chroma(c: np.ndarray) -> np.ndarray:
        return c / c.sum(axis=1, keepdims=True)

    off = np.abs(chroma(shown) - chroma(expected)).max(axis=1)
    assert np.quantile(off, 0.95) < 0.02, f"95% of pixels within {np.quantile(off, 0.95):.3f}"
    # distinct colours: the pixels nearest each of the seen face's corners differ, each
    # with the dominant channel of its corner's colour
    ys, xs = np.nonzero(inside)
    picks = [np.argmin(sx * xs + sy * ys) for sx in (-1, 1) for sy in (-1, 1)]
    seen = [tuple(np.round(shown[k] / shown[k].max(), 1)) for k in picks]
    assert len(set(seen)) == 4, seen
    for k in picks:
        assert expected[k][np.argmax(shown[k])] >= expected[k].max() - 0.1
