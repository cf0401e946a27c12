"""A glTF file as a scene (shadergen/gltf_scene.py): its lights in KHR_lights_punctual's
units, its camera, its materials' factors and textures, and the commands that take it.
Expectations are derived from the numbers tests/gltf/make.py writes."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pygltflib as g
import pytest

from shadergen import gltf_scene
from shadergen.maps import Sampling
from shadergen.output.stages import srgb_exact
from shadergen.runtime.transforms import look_at, perspective

from . import make


def _unit(v):
    v = np.asarray(v, np.float64)
    return v / np.linalg.norm(v)


def _rotate(q, v):
    """v turned by the unit quaternion q = (x, y, z, w)."""
    u, w = np.asarray(q[:3], np.float64), q[3]
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def test_lights_in_the_extensions_units(tmp_path):
    d = gltf_scene.describe(make.lights(tmp_path))
    kinds = [lt.kind for lt in d.lights.lights]
    assert kinds == ["positional_windowed", "spot", "directional"], kinds
    for lt, (given, translation, rotation) in zip(d.lights.lights, make.LIGHTS):
        colour = np.asarray(given.get("color", [1.0, 1.0, 1.0])) * given["intensity"]
        np.testing.assert_allclose(lt.params["color"], colour, rtol=1e-7)
        points = _rotate(rotation, np.array([0.0, 0.0, -1.0]))  # a light looks down -Z
        if given["type"] == "directional":  # the project's direction is towards the light
            np.testing.assert_allclose(lt.params["direction"], -points, atol=1e-7)
            continue
        np.testing.assert_allclose(lt.params["position"], translation, atol=1e-7)
        if given["type"] == "spot":
            np.testing.assert_allclose(lt.params["direction"], points, atol=1e-7)
            assert lt.params["angle_min"] == pytest.approx(
                math.degrees(given["spot"]["innerConeAngle"]))
            assert lt.params["angle_max"] == pytest.approx(
                math.degrees(given["spot"]["outerConeAngle"]))
        if "range" in given:
            assert lt.params["range"] == pytest.approx(given["range"])


def test_the_files_camera(tmp_path):
    d = gltf_scene.describe(make.camera(tmp_path))
    # node 1 (the perspective camera) is a child of node 2, moved by [0, 0, 1]
    eye = np.add(make.CAMERA["translation"], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(d.camera.position, eye)
    np.testing.assert_allclose(_unit(np.subtract(d.camera.look_at, d.camera.position)),
                               [0.0, 0.0, -1.0])
    given = make.CAMERA["perspective"]
    assert d.camera.fov == pytest.approx(math.degrees(given["yfov"]))
    assert (d.camera.near, d.camera.far) == (pytest.approx(given["znear"]),
                                             pytest.approx(given["zfar"]))
    assert any("orthographic" in note for note in d.notes)


def test_a_file_without_a_camera_is_framed_whole(tmp_path):
    """Every corner of the scene's bounds lands inside the framed camera's view (NDC in
    [-1, 1], depth inside the near and far planes) at a square frame."""
    path = make.hierarchy(tmp_path)
    d = gltf_scene.describe(path)
    from shadergen.gltf import load

    low, high = load(path).bounds()
    corners = np.array([[x, y, z, 1.0] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])])
    c = d.camera
    clip = corners @ (perspective(c.fov, 1.0, c.near, c.far)
                      @ look_at(c.position, c.look_at, c.up)).T
    ndc = clip[:, :3] / clip[:, 3:]
    assert (clip[:, 3] > 0).all() and (np.abs(ndc) <= 1.0).all(), ndc


def test_no_lights_gives_a_headlight_and_says_so(tmp_path):
    d = gltf_scene.describe(make.box(tmp_path))
    (lt,) = d.lights.lights
    assert lt.kind == "directional"
    towards_eye = _unit(np.subtract(d.camera.position, d.camera.look_at))
    np.testing.assert_allclose(lt.params["direction"], towards_eye, atol=1e-7)
    assert any("no KHR_lights_punctual light" in note for note in d.notes)


def test_factors_reach_the_material_and_share_one_pair(tmp_path):
    """Two materials that differ in factors only: one program (the key), each object its
    own values."""
    b = make.Builder()
    mesh0 = b.triangle_mesh()
    b.gltf.materials = [
        g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(
            baseColorFactor=[0.9, 0.5, 0.2, 1.0], metallicFactor=0.0, roughnessFactor=0.3)),
        g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(
            baseColorFactor=[0.1, 0.2, 0.3, 1.0], metallicFactor=1.0, roughnessFactor=0.8))]
    b.gltf.meshes[mesh0].primitives[0].material = 0
    mesh1 = b.triangle_mesh(make.TRIANGLE + 2.0, "other")
    b.gltf.meshes[mesh1].primitives[0].material = 1
    b.node(mesh=mesh0)
    b.node(mesh=mesh1)
    d = gltf_scene.describe(b.save(tmp_path / "two.gltf"))
    a, c = (obj.material for obj in d.objects)
    assert a.structure == c.structure
    for m, given in zip((a, c), b.gltf.materials):
        pbr = given.pbrMetallicRoughness
        assert m.colours["kd"] == pytest.approx(tuple(pbr.baseColorFactor[:3]))
        assert m.specular.params["metallic"] == pbr.metallicFactor
        assert m.specular.params["roughness"] == pbr.roughnessFactor
    from shadergen import compose

    assert compose(a, d.lights).key == compose(c, d.lights).key


def test_the_base_colour_texture_and_its_transform(tmp_path):
    """The quad's texcoords (set 1, KHR_texture_transform's texCoord) moved by the
    transform T R S and turned to GL's bottom origin, per vertex; emission becomes Ka,
    carried by a black ambient light (KHR_lights_punctual brings no indirect light)."""
    d = gltf_scene.describe(make.textured_quad(tmp_path))
    (obj,) = d.objects
    # COLOR_0 beside the texture: their product
    assert obj.material.kd_source == "texture_vertex" and obj.material.texture in d.images
    # the image itself: a base colour factor of 1 bakes nothing in
    np.testing.assert_array_equal(d.images[obj.material.texture], make.QUAD_PIXELS)
    t = make.TEXTURE_TRANSFORM
    c, s = math.cos(t["rotation"]), math.sin(t["rotation"])
    given = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float64) * 2  # TEXCOORD_1
    # T R S: scaled first, then turned ([[c, s], [-s, c]] in uv, v down), then moved
    su, sv = t["scale"]
    moved = np.array([[t["offset"][0] + c * su * u + s * sv * v,
                       t["offset"][1] - s * su * u + c * sv * v] for u, v in given])
    arrays = d.meshes[obj.mesh]
    np.testing.assert_allclose(arrays.texcoords[:, 0], moved[:, 0], atol=1e-6)
    np.testing.assert_allclose(arrays.texcoords[:, 1], 1.0 - moved[:, 1], atol=1e-6)
    assert d.lights.lights[0].kind == "ambient"
    assert tuple(d.lights.lights[0].params["color"]) == (0.0, 0.0, 0.0)
    assert obj.material.colours["ka"] == pytest.approx((0.5 * 4, 0.25 * 4, 0.0))
    # alphaMode MASK with alphaCutoff 0.3 is the material's mask; the sampler (clamped s,
    # mirrored t, nearest) its sampling, the mirror drawn as a repeat and said
    assert (obj.material.alpha_mode, obj.material.alpha_cutoff) == ("mask", 0.3)
    assert obj.material.sampling["texture"] == Sampling("nearest", "nearest", "clamp_to_edge",
                                                        "mirrored_repeat")
    assert any("MIRRORED_REPEAT is drawn as REPEAT" in note for note in d.notes)


def test_a_base_colour_factor_is_baked_within_half_a_level():
    """The baked texel is the sRGB encoding of linear(texel) x factor, rounded: within
    0.5/255 of the exact product, which glTF takes per fragment."""
    rng = np.random.default_rng(3)
    image = rng.integers(0, 256, (16, 16, 4), dtype=np.uint8)
    factor = np.array([0.7, 0.35, 1.0])
    baked = gltf_scene._baked(image, factor)
    srgb = image[..., :3] / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    exact = srgb_exact(linear * factor) * 255.0
    assert np.abs(baked[..., :3] - exact).max() <= 0.5 + 1e-9
    np.testing.assert_array_equal(baked[..., 3], image[..., 3])
    assert not np.array_equal(baked, image)  # the check is not vacuous


def test_vertex_colours_times_the_factor(tmp_path):
    b = make.Builder()
    colours = np.array([[1.0, 0.5, 0.25], [0.2, 0.4, 0.6], [0.0, 1.0, 0.0]], np.float32)
    prim = g.Primitive(attributes=g.Attributes(POSITION=b.accessor(make.TRIANGLE),
                                               COLOR_0=b.accessor(colours)), material=0)
    b.gltf.materials = [g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[0.5, 0.5, 2.0 / 3.0, 1.0]))]
    b.node(mesh=b.mesh([prim]))
    d = gltf_scene.describe(b.save(tmp_path / "colours.gltf"))
    (obj,) = d.objects
    assert obj.material.kd_source == "vertex"
    np.testing.assert_allclose(d.meshes[obj.mesh].colors, colours * [0.5, 0.5, 2.0 / 3.0],
                               rtol=1e-6)


def test_vertex_colours_beside_a_texture_multiply_it(tmp_path):
    """COLOR_0 beside a baseColorTexture: Kd = texture x COLOR_0 per fragment. The factor
    is baked into the texture (_baked), so the colours keep their own values: a factor on
    both would count it twice."""
    b = make.Builder()
    colours = np.array([[1.0, 0.5, 0.25], [0.2, 0.4, 0.6], [0.0, 1.0, 0.0]], np.float32)
    b.gltf.images.append(g.Image(bufferView=b.view(make.png_bytes()), mimeType="image/png"))
    b.gltf.textures.append(g.Texture(source=0))
    prim = g.Primitive(attributes=g.Attributes(
        POSITION=b.accessor(make.TRIANGLE), COLOR_0=b.accessor(colours),
        TEXCOORD_0=b.accessor(make.TRIANGLE[:, :2])), material=0)
    factor = [0.5, 0.5, 2.0 / 3.0]
    b.gltf.materials = [g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[*factor, 1.0], baseColorTexture=g.TextureInfo(index=0)))]
    b.node(mesh=b.mesh([prim]))
    d = gltf_scene.describe(b.save(tmp_path / "textured-colours.gltf"))
    (obj,) = d.objects
    assert obj.material.kd_source == "texture_vertex"
    np.testing.assert_array_equal(d.meshes[obj.mesh].colors, colours)
    baked = d.images[obj.material.texture]
    np.testing.assert_array_equal(baked, gltf_scene._baked(make.QUAD_PIXELS,
                                                           np.asarray(factor)))
    assert not any("COLOR_0" in note for note in d.notes)


def _shadergen(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shadergen", *args], capture_output=True,
                          text=True, timeout=300)


def test_render_a_glb_and_its_forms(tmp_path):
    """`shadergen render` draws a .glb (exit 0, lit pixels); the filament form, without
    glTF's 1 - F on the diffuse, is brighter on the box (metallic 0.25) by (1 - m) F_d
    base / pi N.L, at most 1/0.96 of the definition's: its one light is the headlight,
    along the view, so V.H >= cos(fov / 4) and F_d = 0.04 + 0.96 (1 - V.H)^5 < 0.0400001."""
    path = make.glb(tmp_path)
    from PIL import Image

    out = {}
    for form in ("mix", "filament"):
        png = tmp_path / f"{form}.png"
        done = _shadergen("render", str(path), "-o", str(png), "--size", "64x48",
                          "--gltf-brdf", form)
        assert done.returncode == 0, done.stderr
        out[form] = np.asarray(Image.open(png).convert("RGB"), np.float64)
    lit = out["mix"].sum(axis=2) > 30
    assert lit.mean() > 0.05
    # 8-bit levels: the ratio of two roundings is within 1/0.96 plus a level over the value
    mix, filament = out["mix"][lit], out["filament"][lit]
    assert (filament >= mix).all() and (filament > mix).any()
    assert (filament <= mix / 0.96 + 1.0).all()


def _truncated(tmp_path: Path) -> Path:
    data = make.glb(tmp_path).read_bytes()
    bad = tmp_path / "cut.glb"
    bad.write_bytes(data[:len(data) // 2])
    return bad


def _not_base64(tmp_path: Path) -> Path:
    return make.edit_json(make.box(tmp_path), lambda tree: tree["buffers"][0].update(
        uri="data:application/octet-stream;base64,@@@@"), tmp_path / "bad64.gltf")


def _draco(tmp_path: Path) -> Path:
    return make.edit_json(make.box(tmp_path), lambda tree: tree.update(
        extensionsUsed=["KHR_draco_mesh_compression"]), tmp_path / "draco.gltf")


@pytest.mark.parametrize("bad, words", [(_truncated, "truncated"),
                                        (_not_base64, "base64"),
                                        (_draco, "KHR_draco_mesh_compression")])
@pytest.mark.parametrize("command", ["render", "generate"])
def test_a_bad_file_is_one_line_and_status_2(tmp_path, bad, words, command):
    path = bad(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    done = _shadergen(command, str(path), "-o", str(out / "x.png" if command == "render"
                                                    else out))
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and path.name in lines[0] and words in lines[0], done.stderr
    assert "Traceback" not in done.stderr
    assert not any(out.iterdir())  # nothing half-written


def _emissive_quad(tmp_path: Path, double_sided: bool, camera_z: float,
                   mirror: bool = False) -> Path:
    """A quad in z = 0 facing +z (counter-clockwise seen from +z), emissive (seen whatever
    its normal), and a camera on the z axis looking at it from ``camera_z``; ``mirror``:
    its node scaled by -1 in x, which turns its winding."""
    b = make.Builder()
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    prim = g.Primitive(attributes=g.Attributes(
        POSITION=b.accessor(quad), NORMAL=b.accessor(np.tile([0.0, 0.0, 1.0], (4, 1)))),
        indices=b.accessor(np.array([0, 1, 2, 0, 2, 3]), make.USHORT), material=0)
    b.gltf.materials = [g.Material(emissiveFactor=[1.0, 0.5, 0.25], doubleSided=double_sided)]
    b.node(mesh=b.mesh([prim]), scale=[-1.0, 1.0, 1.0] if mirror else None)
    b.gltf.cameras = [g.Camera(type="perspective", perspective=g.Perspective(
        yfov=0.8, znear=0.1, zfar=20.0))]
    behind = camera_z < 0  # looking along +z: the camera turned half a turn about y
    b.node(camera=0, translation=[0.0, 0.0, camera_z],
           rotation=[0.0, 1.0, 0.0, 0.0] if behind else None)
    return b.save(tmp_path / f"quad-{double_sided}-{camera_z}-{mirror}.gltf")


@pytest.mark.parametrize("double_sided, camera_z, mirror, seen", [
    (False, 3.0, False, True), (False, -3.0, False, False), (True, -3.0, False, True),
    (False, 3.0, True, True), (False, -3.0, True, False)])
def test_single_sided_back_faces_are_culled(tmp_path, double_sided, camera_z, mirror, seen):
    """glTF draws a material that is not doubleSided from the front only; a mirroring node
    (negative determinant) keeps its front face (its winding turns with it)."""
    from PIL import Image

    path = _emissive_quad(tmp_path, double_sided, camera_z, mirror)
    png = tmp_path / "q.png"
    done = _shadergen("render", str(path), "-o", str(png), "--size", "32x32", "--samples", "0")
    assert done.returncode == 0, done.stderr
    centre = np.asarray(Image.open(png).convert("RGB"))[16, 16]
    assert (centre.max() > 100) == seen, centre


def test_a_double_sided_back_face_is_lit_from_behind(tmp_path):
    """A doubleSided quad seen from behind, lit from behind (the headlight): its normal is
    turned towards the back face (glTF), so it is lit; the same quad through the API with
    double_sided off and no culling keeps the front's normal, facing away: unlit."""
    from PIL import Image

    b = make.Builder()
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    prim = g.Primitive(attributes=g.Attributes(
        POSITION=b.accessor(quad), NORMAL=b.accessor(np.tile([0.0, 0.0, 1.0], (4, 1)))),
        indices=b.accessor(np.array([0, 1, 2, 0, 2, 3]), make.USHORT), material=0)
    b.gltf.materials = [g.Material(doubleSided=True, pbrMetallicRoughness=g.PbrMetallicRoughness(
        metallicFactor=0.0, roughnessFactor=1.0))]
    b.node(mesh=b.mesh([prim]))
    b.gltf.cameras = [g.Camera(type="perspective", perspective=g.Perspective(
        yfov=0.8, znear=0.1, zfar=20.0))]
    b.node(camera=0, translation=[0.0, 0.0, -3.0], rotation=[0.0, 1.0, 0.0, 0.0])
    path = b.save(tmp_path / "back.gltf")
    png = tmp_path / "back.png"
    done = _shadergen("render", str(path), "-o", str(png), "--size", "32x32", "--samples", "0")
    assert done.returncode == 0, done.stderr
    assert np.asarray(Image.open(png).convert("RGB"))[16, 16].min() > 100

    from dataclasses import replace

    from shadergen import compose
    from shadergen.runtime.assemble import build_scene
    from shadergen.runtime.context import shared_headless
    from shadergen.runtime.render import render_linear

    d = gltf_scene.describe(path)
    (obj,) = d.objects
    assert obj.material.double_sided
    assert "vec3 N = safeNormalize(gl_FrontFacing" in compose(obj.material, d.lights).fragment
    one_sided = replace(d, objects=(replace(obj, material=replace(obj.material,
                                                                  double_sided=False)),))
    scene = build_scene(shared_headless(), one_sided)
    scene.objects[0].cull_back = False  # drawn from behind, with the front's normal
    try:
        assert render_linear(scene, (32, 32), 0)[16, 16].max() < 1e-3
    finally:
        scene.release()


def test_deferred_accuracy_takes_a_gltf_file(tmp_path):
    """accuracy --cases deferred --scene FILE.glb: the glTF scene's G-buffers against its
    forward pair and the float64 reference, each within its bound (the command's exit 0)."""
    path = make.glb(tmp_path)
    done = _shadergen("accuracy", "--cases", "deferred", "--scene", str(path), "--frames", "0",
                      "--size", "64", "--no-progress")
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    rows = [line.split() for line in done.stdout.splitlines() if line.startswith(path.name)]
    assert [r[1] for r in rows] == ["precise", "compact"], done.stdout
    for r in rows:
        assert float(r[6]) <= 1.0 and r[7] == "0", r  # within the bound, no NaN/Inf


@pytest.mark.parametrize("sample", ["BoxTextured", "BoxVertexColors"])
def test_python_draws_a_gltf_file_as_render_does(tmp_path, sample):
    """``scene_from_file(ctx, path)``, the Python API's glTF (and TOML) scene: the picture
    ``shadergen render`` draws of the same file, pixel for pixel (the same programs on the
    same GL). A bad path is the commands' one line."""
    from PIL import Image

    from shadergen.cli import main
    from shadergen.errors import UserError
    from shadergen.runtime.assemble import scene_from_file
    from shadergen.runtime.context import shared_headless
    from shadergen.runtime.render import render_linear, to_8bit

    path = Path(__file__).parent / "samples" / sample / f"{sample}.gltf"
    out = tmp_path / "render.png"
    assert main(["render", str(path), "-o", str(out), "--size", "96x72", "--samples", "0",
                 "--encoding", "srgb"]) == 0
    from shadergen.output import Output

    scene = scene_from_file(shared_headless(), path, output=Output("none", "srgb"))
    try:
        got = to_8bit(render_linear(scene, (96, 72), samples=0))
    finally:
        scene.release()
    with Image.open(out) as img:
        want = np.asarray(img.convert("RGB"))
    assert (want.max(axis=2) > 8).mean() > 0.05  # something is drawn
    assert np.array_equal(got, want)
    with pytest.raises(UserError, match="no-such.glb"):
        scene_from_file(shared_headless(), tmp_path / "no-such.glb")


def _toml_of(description, gltf: str, placements: list[str]) -> str:
    """A TOML scene with ``description``'s camera and lights, placing ``gltf`` once per
    placement (an object table's keys)."""
    c = description.camera
    lines = [f"[camera]\nposition = {list(c.position)}\nlook_at = {list(c.look_at)}\n"
             f"up = {list(c.up)}\nfov = {c.fov}\nnear = {c.near}\nfar = {c.far}\n"]
    for lt in description.lights.lights:
        params = "\n".join(f"{k} = {list(v) if isinstance(v, tuple) else v}"
                           for k, v in lt.params.items())
        lines.append(f"[[lights]]\nkind = \"{lt.kind}\"\n{params}\n")
    for i, extra in enumerate(placements):
        lines.append(f"[[objects]]\nname = \"box{i}\"\ngltf = \"{gltf}\"\n{extra}\n")
    return "\n".join(lines)


def test_a_toml_scene_places_a_gltf_file_as_an_object(tmp_path):
    """``[[objects]] gltf = "FILE.gltf"``: the file's primitives with their glTF materials,
    placed by the object's translate/rotate/scale times their node matrices. At the
    identity, under the file's own camera and lights, it is the picture of the file itself,
    pixel for pixel; placed twice, two of it; a bad key is one line."""
    import shutil

    from shadergen import scenes
    from shadergen.errors import UserError
    from shadergen.runtime.assemble import build_scene
    from shadergen.runtime.context import shared_headless
    from shadergen.runtime.render import render_linear, to_8bit

    sample = Path(__file__).parent / "samples" / "BoxVertexColors"
    shutil.copytree(sample, tmp_path / "box")
    own = gltf_scene.describe(tmp_path / "box" / "BoxVertexColors.gltf")
    scene_path = tmp_path / "placed.toml"
    scene_path.write_text(_toml_of(own, "box/BoxVertexColors.gltf", [""]))
    placed = scenes.load(scene_path)
    assert [o.name for o in placed.objects] == [f"box0/{o.name}" for o in own.objects]
    assert [o.material for o in placed.objects] == [o.material for o in own.objects]

    def picture(description):
        scene = build_scene(shared_headless(), description)
        try:
            return to_8bit(render_linear(scene, (96, 72), samples=0))
        finally:
            scene.release()

    alone = picture(own)
    assert (alone.max(axis=2) > 8).mean() > 0.05
    assert np.array_equal(picture(placed), alone)
    scene_path.write_text(_toml_of(own, "box/BoxVertexColors.gltf",
                                   ["translate = [-0.6, 0, 0]\nscale = 0.5",
                                    "translate = [0.6, 0, 0]\nscale = 0.5\nrotate = [0, 45, 0]"]))
    twice = scenes.load(scene_path)
    assert len(twice.objects) == 2 * len(own.objects)
    matrices = [o.matrix for o in twice.objects]
    assert matrices[0][0, 3] == pytest.approx(-0.6) and matrices[-1][0, 3] == pytest.approx(0.6)
    assert not np.array_equal(picture(twice), alone)
    for extra, said in (('material = { diffuse = "lambert" }', "unknown key 'material'"),
                        ('gltf_brdf = "ggx"', "unknown gltf_brdf 'ggx'"),):
        scene_path.write_text(_toml_of(own, "box/BoxVertexColors.gltf", [extra]))
        with pytest.raises(UserError, match=said):
            scenes.load(scene_path)
    scene_path.write_text(_toml_of(own, "box/box.obj", [""]))
    with pytest.raises(UserError, match=r"gltf = 'box/box.obj' must be a .gltf or .glb file"):
        scenes.load(scene_path)
    scene_path.write_text(_toml_of(own, "box/none.gltf", [""]))
    with pytest.raises(UserError, match="none.gltf"):
        scenes.load(scene_path)
