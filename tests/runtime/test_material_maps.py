"""A material's maps drawn (shadergen/maps.py): pixels against their formulas in numpy,
what reaches a program by GL introspection, and the stiff cases of a normal map.

The plane faces the camera with +u along +x and +v along +y, so the normal map's frame
from screen-space derivatives is (x, y, z) exactly: positions and texcoords interpolate
affinely across a plane. A constant image's mipmaps are itself, so a texel is sampled
as its 8-bit value over 255 (a linear map) or that value decoded from sRGB (the emissive
map, GL's sRGB8 decode being a table exact to 8 bits). The pixels are then their formula
within helpers.TOL (one 8-bit level, see there)."""

from __future__ import annotations

import numpy as np
import pytest

import shadergen as s
from materials.metallic_roughness import MetallicRoughness
from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.maps import MAPS
from shadergen.runtime import primitives
from shadergen.runtime.transforms import model_matrix
from shadergen.scene_file import Camera

from .helpers import TOL, draw8, hit_plane, make_scene, unit


# the fast tier (no marker): a few draws of 33 x 33 px
FACING = model_matrix(rotation=(90.0, 0.0, 0.0))  # +u along +x, +v along +y, N = +z
CAMERA = Camera(position=(0.0, 0.0, 3.0), fov=40.0)
SIZE = (33, 33)
CENTRE = (16, 16)


def _image(path, rgb) -> str:
    from PIL import Image

    Image.new("RGB", (4, 4), rgb).save(path)
    return str(path)


def _texel_normal(rgb, scale: float = 1.0) -> np.ndarray:
    """glTF's n = (2 texel - 1) * (scale, scale, 1), normalised, in the plane's frame."""
    n = np.asarray(rgb, np.float64) / 255.0 * 2.0 - 1.0
    n[:2] *= scale
    return unit(n)


def _draw(ctx, lights, mat) -> np.ndarray:
    scene = make_scene(ctx, lights, CAMERA, [(primitives.plane(size=2.0), mat, FACING)])
    return draw8(scene, SIZE)


@pytest.mark.parametrize("rgb, scale", [((200, 128, 230), 1.0), ((40, 220, 200), 0.5),
                                         ((200, 128, 230), -1.0)])
def test_normal_map_turns_the_lambert_normal(ctx, tmp_path, rgb, scale):
    to_light = unit((1.0, 0.4, 1.0))
    kd = (0.8, 0.8, 0.8)
    mat = s.material("lambert", kd=kd, maps={"normal": _image(tmp_path / "n.png", rgb)},
                     normal_scale=scale)
    img = _draw(ctx, [s.light("directional", direction=tuple(to_light))], mat)
    n = _texel_normal(rgb, scale)
    expected = np.multiply(kd, max(0.0, float(n @ to_light)))
    assert img[CENTRE[1], CENTRE[0]] == pytest.approx(expected, abs=TOL)
    # the sabotage the comparison must see: the frame's u and v swapped
    swapped = np.multiply(kd, max(0.0, float(n[[1, 0, 2]] @ to_light)))
    assert np.max(np.abs(img[CENTRE[1], CENTRE[0]] - swapped)) > 2 * TOL


def test_metallic_roughness_map_scales_the_factors(ctx, tmp_path):
    rgb = (0, 150, 90)  # roughness in G, metalness in B
    metallic, roughness, base = 0.9, 0.8, (0.9, 0.6, 0.3)
    mat = s.material(None, "metallic_roughness", kd=base, metallic=metallic,
                     roughness=roughness,
                     maps={"metallic_roughness": _image(tmp_path / "mr.png", rgb)})
    to_light = unit((0.3, 0.2, 1.0))
    img = _draw(ctx, [s.light("directional", direction=tuple(to_light))], mat)
    P = hit_plane(CAMERA, SIZE, *CENTRE, (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    V = unit(np.asarray(CAMERA.position) - P)
    args = (np.array([[0.0, 0.0, 1.0]]), to_light[None], V[None])
    mapped = MetallicRoughness.reference(*args, roughness=roughness * rgb[1] / 255.0,
                                         metallic=metallic * rgb[2] / 255.0,
                                         base=np.array([base]))[0]
    assert img[CENTRE[1], CENTRE[0]] == pytest.approx(mapped, abs=TOL)
    factors = MetallicRoughness.reference(*args, roughness=roughness, metallic=metallic,
                                          base=np.array([base]))[0]
    assert np.max(np.abs(img[CENTRE[1], CENTRE[0]] - factors)) > 2 * TOL  # the map counts


def test_emissive_map_is_ka_per_fragment_in_srgb(ctx, tmp_path):
    rgb, ka = (200, 90, 30), (0.5, 1.0, 0.8)
    mat = s.material(None, "metallic_roughness", ka=ka, kd=(0.0, 0.0, 0.0),
                     maps={"emissive": _image(tmp_path / "e.png", rgb)})
    img = _draw(ctx, [s.light("ambient", color=(1.0, 1.0, 1.0)),
                      s.light("directional", direction=(0.0, 0.0, 1.0), color=(0.0,) * 3)],
                mat)
    srgb = np.asarray(rgb) / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    assert img[CENTRE[1], CENTRE[0]] == pytest.approx(np.multiply(ka, linear), abs=TOL)
    # read as data (no sRGB decode) it would be far off
    assert np.max(np.abs(img[CENTRE[1], CENTRE[0]] - np.multiply(ka, srgb))) > 2 * TOL


@pytest.mark.parametrize("lit", [True, False])
def test_occlusion_map_darkens_the_ambient_reflection_not_the_emission(ctx, tmp_path, lit):
    """metallic_roughness under an ambient light of irradiance E: its emission Ka plus
    E (1 - metallic) base / pi times 1 + strength (R - 1) (glTF's occlusion, read from R
    alone); unlit (ambient alone) or beside a black directional light."""
    rgb, strength = (60, 200, 10), 0.8  # occlusion in R: G and B must not count
    E, base, ka, metallic = (0.9, 0.8, 0.7), (0.9, 0.6, 0.3), (0.05, 0.1, 0.02), 0.25
    mat = s.material(None, "metallic_roughness", kd=base, ka=ka, metallic=metallic,
                     occlusion_strength=strength,
                     maps={"occlusion": _image(tmp_path / "ao.png", rgb)})
    lights = [s.light("ambient", color=E)]
    if lit:
        lights.append(s.light("directional", direction=(0.0, 0.0, 1.0), color=(0.0,) * 3))
    pixel = _draw(ctx, lights, mat)[CENTRE[1], CENTRE[0]]
    occlusion = 1.0 + strength * (rgb[0] / 255.0 - 1.0)
    reflected = np.multiply(E, base) * (1.0 - metallic) / np.pi
    assert pixel == pytest.approx(np.add(ka, occlusion * reflected), abs=TOL)
    # the sabotages it must see: the map left out, the emission occluded too, the
    # course's Ka x E (the ambient term before the metallic-roughness one had its own)
    for wrong in (np.add(ka, reflected), occlusion * np.add(ka, reflected),
                  occlusion * np.multiply(ka, E)):
        assert np.max(np.abs(pixel - wrong)) > 2 * TOL


@pytest.mark.parametrize("rgb", [(128, 128, 0), (255, 128, 128), (128, 128, 128)])
def test_normal_map_below_the_horizon_or_zero_stays_finite(ctx, tmp_path, rgb):
    """A texel pointing into the surface (z = -1), along it (z = 0, x = 1), or the zero
    vector ((128, 128, 128) is n = (0.004, 0.004, 0.004)): finite everywhere, and no light
    from behind the perturbed normal."""
    mat = s.material(None, "metallic_roughness", kd=(0.8, 0.8, 0.8), roughness=0.05,
                     metallic=0.0, maps={"normal": _image(tmp_path / "n.png", rgb)})
    scene = make_scene(ctx, [s.light("directional", direction=(0.0, 0.0, 1.0)),
                             s.light("positional", position=(0.0, 0.0, 0.5))], CAMERA,
                       [(primitives.plane(size=2.0), mat, FACING)])
    from shadergen.runtime.render import render_linear

    linear = render_linear(scene, SIZE, 0)
    assert np.isfinite(linear).all()
    assert linear.min() >= 0.0


def test_a_constant_mapping_keeps_the_normal(ctx, tmp_path):
    """Texcoords that do not change across the plane give no frame: N is kept, so the
    plane is lit as without the map (a degenerate mapping is not a NaN)."""
    base = primitives.plane(size=2.0)
    from shadergen.runtime.mesh import Mesh

    flat = Mesh(base.positions, base.indices, normals=base.normals,
                texcoords=np.full((len(base.positions), 2), 0.5))
    kd = (0.8, 0.8, 0.8)
    to_light = unit((1.0, 0.0, 1.0))
    mat = s.material("lambert", kd=kd,
                     maps={"normal": _image(tmp_path / "n.png", (255, 128, 128))})
    scene = make_scene(ctx, [s.light("directional", direction=tuple(to_light))], CAMERA,
                       [(flat, mat, FACING)])
    img = draw8(scene, SIZE)
    assert img[CENTRE[1], CENTRE[0]] == pytest.approx(np.multiply(kd, to_light[2]), abs=TOL)


def _members(ctx, pair) -> set[str]:
    prog = ctx.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
    try:
        return set(prog)
    finally:
        prog.release()


def test_each_map_reaches_a_program_only_where_its_value_is_read(ctx):
    every = {name: f"{name}.png" for name in MAPS}
    mat = s.material(None, "metallic_roughness", maps=every)
    lit = compose(mat, [s.light("ambient"), s.light("directional")])
    assert {m.uniform for m in MAPS.values()} <= _members(ctx, lit)
    # no ambient light: no Ka, so no emissive map
    dark = _members(ctx, compose(mat, [s.light("directional")]))
    assert MAPS["emissive"].uniform not in dark
    assert {MAPS["normal"].uniform, MAPS["metallic_roughness"].uniform} <= dark
    # ambient alone: nothing is lit, so no normal map; the metallic-roughness map's
    # metallic still scales what the term reflects of the ambient light, its roughness not
    unlit = _members(ctx, compose(mat, [s.light("ambient")]))
    assert {MAPS["emissive"].uniform, MAPS["occlusion"].uniform,
            MAPS["metallic_roughness"].uniform, "uMetallicRoughnessMetallic"} <= unlit
    assert not {MAPS["normal"].uniform, "uNormalScale", "aNormal",
                "uMetallicRoughnessRoughness"} & unlit
    # no ambient light: nothing for the occlusion map to darken
    assert MAPS["occlusion"].uniform not in dark and "uOcclusionStrength" not in dark
    # and two materials whose maps differ only in their images share one program
    other = s.material(None, "metallic_roughness", maps={k: "b.png" for k in MAPS})
    assert compose(other, [s.light("directional")]).key == \
        compose(mat, [s.light("directional")]).key


def test_a_metallic_roughness_map_needs_its_term():
    with pytest.raises(UserError, match="metallic_roughness map feeds"):
        s.material("lambert", "cook_torrance", maps={"metallic_roughness": "mr.png"})


def test_a_texture_is_sampled_as_its_sampling_says(ctx, tmp_path):
    """Kd's texture of 2 x 2 texels (black, white): at the plane's centre, between all
    four, a linear filter gives their mean and a nearest one a texel itself."""
    from PIL import Image

    from shadergen.maps import Sampling

    Image.fromarray(np.array([[[0, 0, 0], [255, 255, 255]], [[0, 0, 0], [255, 255, 255]]],
                             np.uint8), "RGB").save(tmp_path / "kd.png")
    light = s.light("directional", direction=(0.0, 0.0, 1.0))
    centre = {}
    for name, sampling in (("linear", Sampling("linear", "linear")),
                           ("nearest", Sampling("nearest", "nearest"))):
        mat = s.material("lambert", kd=(1.0, 1.0, 1.0), texture=str(tmp_path / "kd.png"),
                         sampling={"texture": sampling})
        centre[name] = _draw(ctx, [light], mat)[CENTRE[1], CENTRE[0]]
    # GL's sRGB decode happens before filtering: the mean of 0 and 1 in linear light
    assert centre["linear"] == pytest.approx([0.5] * 3, abs=TOL)
    assert centre["nearest"].tolist() in ([0.0] * 3, [1.0] * 3)


def test_the_mesh_frame_is_the_normal_maps_where_asked(ctx, tmp_path):
    """tangent_frame: the map's x along the mesh's tangents, y along its bitangents. The
    plane's tangents along +y and bitangents along +x (a mirrored frame, glTF's w = -1)
    turn a texel tilted towards x into a normal tilted towards y, where the derivatives'
    frame (+u = +x, +v = +y) keeps it towards x."""
    from shadergen.runtime.mesh import Mesh

    base = primitives.plane(size=2.0)
    n_vertices = len(base.positions)
    # object space: FACING turns -z to +y and +x stays +x
    framed = Mesh(base.positions, base.indices, normals=base.normals, texcoords=base.texcoords,
                  tangents=np.tile([0.0, 0.0, -1.0], (n_vertices, 1)),
                  bitangents=np.tile([1.0, 0.0, 0.0], (n_vertices, 1)))
    rgb, kd = (220, 128, 200), (0.8, 0.8, 0.8)
    to_light = unit((0.2, 1.0, 1.0))
    image = _image(tmp_path / "n.png", rgb)
    n = _texel_normal(rgb)
    for tangent_frame, world in ((True, n[[1, 0, 2]]), (False, n)):
        mat = s.material("lambert", kd=kd, maps={"normal": image},
                         tangent_frame=tangent_frame)
        scene = make_scene(ctx, [s.light("directional", direction=tuple(to_light))], CAMERA,
                           [(framed, mat, FACING)])
        img = draw8(scene, SIZE)
        expected = np.multiply(kd, max(0.0, float(world @ to_light)))
        assert img[CENTRE[1], CENTRE[0]] == pytest.approx(expected, abs=TOL), tangent_frame


def test_the_two_frames_differ_by_the_mappings_stretch(ctx, tmp_path):
    """Screen-space derivatives against the mesh's tangents (Lengyel's, with MikkTSpace's
    handedness w), on a UV sphere under the maps plane's normal map of waves, 128 x 128:
    the derivatives' cotangent frame keeps the mapping's stretch (T and B scaled by one
    factor), a tangent frame is unit along both. The sphere's texcoords run 2:1 (u once
    around, v pole to pole), and its equator differs by up to ~30/255; with u doubled the
    stretch is 1:1 there and the two agree within 2/255 (8-bit rounding and the
    interpolated frame)."""
    from PIL import Image

    from gltf import scenes  # tests/gltf
    from shadergen.runtime.mesh import Mesh
    from shadergen.runtime.render import render_linear

    Image.fromarray(scenes.maps_images()["normal"], "RGBA").save(tmp_path / "n.png")
    sphere = primitives.uv_sphere()
    camera = Camera(position=(0.0, 0.0, 3.0), fov=45.0)
    size = (128, 128)

    def frames_apart(texcoords: np.ndarray) -> np.ndarray:
        mesh = Mesh(sphere.positions, sphere.indices, normals=sphere.normals,
                    texcoords=texcoords)
        drawn = []
        for tangent_frame in (False, True):
            mat = s.material("lambert", kd=(0.8, 0.8, 0.8), tangent_frame=tangent_frame,
                             maps={"normal": str(tmp_path / "n.png")})
            scene = make_scene(ctx, [s.light("directional", direction=(0.5, 0.6, 1.0))],
                               camera, [(mesh, mat, None)])
            drawn.append(np.rint(np.clip(render_linear(scene, size, 0), 0, 1) * 255))
        # the equator's rows, within ~7 degrees of it (the sphere's radius ~52 px): the
        # stretch, sin of the angle from the pole, stays within 1 % of its value there
        band = slice(size[1] * 9 // 20, size[1] * 11 // 20)
        lit = drawn[0][band].max(axis=-1) > 0
        return np.abs(drawn[1][band] - drawn[0][band]).max(axis=-1)[lit]

    stretched = frames_apart(sphere.texcoords)
    even = frames_apart(sphere.texcoords * np.array([2.0, 1.0]))
    assert stretched.max() > 16 and (stretched > 2).mean() > 0.5
    assert even.max() <= 2


def test_a_map_on_the_second_stream_reads_texcoords1(ctx, tmp_path):
    """An emissive map of two texels (red | green, nearest): the mesh's texcoords all fall
    on the red one, its texcoords1 on the green one. map_texcoords={"emissive": 1} draws
    green, the first stream red; a mesh without texcoords1 is a one-line error."""
    from PIL import Image

    from shadergen.maps import Sampling
    from shadergen.runtime.mesh import Mesh

    image = np.array([[[255, 0, 0], [0, 255, 0]]], np.uint8)
    Image.fromarray(image).save(tmp_path / "e.png")
    base = primitives.plane(size=2.0)
    n = base.vertex_count
    first, second = np.tile([0.25, 0.5], (n, 1)), np.tile([0.75, 0.5], (n, 1))
    nearest = {"emissive_map": Sampling("nearest", "nearest")}
    drawn = {}
    for stream in (0, 1):
        mat = s.material("lambert", ka=(1.0, 1.0, 1.0), sampling=nearest,
                         maps={"emissive": str(tmp_path / "e.png")},
                         map_texcoords={"emissive": stream})
        mesh = Mesh(base.positions, base.indices, normals=base.normals, texcoords=first,
                    texcoords1=second)
        scene = make_scene(ctx, [s.light("ambient", color=(1.0, 1.0, 1.0))], CAMERA,
                           [(mesh, mat, FACING)])
        drawn[stream] = draw8(scene, SIZE)[CENTRE[1], CENTRE[0]]
        assert mesh.buffers_created == {"aPosition", "aTexcoord1" if stream else "aTexcoord"}
    assert drawn[0] == pytest.approx([1.0, 0.0, 0.0], abs=TOL)
    assert drawn[1] == pytest.approx([0.0, 1.0, 0.0], abs=TOL)
    lacking = Mesh(base.positions, base.indices, normals=base.normals, texcoords=first)
    mat = s.material("lambert", maps={"emissive": str(tmp_path / "e.png")},
                     map_texcoords={"emissive": 1})
    scene = make_scene(ctx, [s.light("ambient")], CAMERA, [(lacking, mat, FACING)])
    with pytest.raises(UserError, match="has no second texture coordinates"):
        draw8(scene, SIZE)


def test_a_tangent_frame_on_texcoords1_needs_given_tangents(ctx, tmp_path):
    """The tangents a mesh computes follow its first texcoord set: a normal map on
    texcoords1 in the mesh's frame takes given tangents (glTF's TANGENT), else one line."""
    from shadergen.runtime.mesh import Mesh
    from shadergen.runtime.scene import Scene

    base = primitives.plane(size=2.0)
    n = base.vertex_count
    uv = np.asarray(base.texcoords)
    mat = s.material("lambert", maps={"normal": _image(tmp_path / "n.png", (128, 128, 255))},
                     tangent_frame=True, map_texcoords={"normal": 1})
    scene = Scene(ctx, [s.light("directional")])
    bare = Mesh(base.positions, base.indices, normals=base.normals, texcoords=uv,
                texcoords1=uv[:, ::-1].copy())
    with pytest.raises(UserError, match="has no tangents: give Mesh"):
        scene.add(bare, mat)
    given = Mesh(base.positions, base.indices, normals=base.normals, texcoords=uv,
                 texcoords1=uv[:, ::-1].copy(), tangents=np.tile([0.0, 1.0, 0.0], (n, 1)))
    scene.add(given, mat)  # accepted
    _ = bare.tangents  # computed (from the first set): still not given
    assert not bare.given_tangents and given.given_tangents
