"""The maps against three.js (issue 25): the maps plane (tests/gltf/scenes.py maps_plane)
with a normal, a metallic-roughness, an emissive and a base colour texture, each alone and
all together, drawn by three.js's GLTFLoader and MeshStandardMaterial and by
``shadergen render``, compared as tests/web/test_gltf_three.py compares its assets.

No asset has TANGENT, so both build the normal map's frame from screen-space derivatives:
three.js's getTangentFrame (normalmap_pars_fragment) and shadergen's perturbNormal
(templates/library/normal_map.glsl) are the same cotangent frame. three.js keeps glTF's uv
(v down the image, texture flipY false) and so negates normalScale.y for derivative
frames (GLTFLoader's assignFinalMaterial); shadergen turns v up (1 - v) and uploads rows
bottom first, where +v is the image's up, glTF's +Y: no sign to flip.

Measured (SwiftShader, 320 x 240): with three.js's two departures off, every asset
within 1/255 of render. As it stands, three.js is brighter by its multiple-scattering
compensation on the plane's metal (factor metallic 1, roughness 1, as glTF's defaults;
test_gltf_three.py explains it), the one systematic difference.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from shadergen.cli import main
from shadergen.runtime.resources import Resources

from gltf import scenes  # tests/gltf (pytest puts tests/ on sys.path)
from .gltf_three import eroded, three_render
from .helpers import ERODE, compare
from .test_gltf_three import DEPARTURES, SIZE, ids_of, measured, render

pytestmark = pytest.mark.full  # every browser comparison is in the full tier

#: each asset by name: its maps
MAP_ASSETS = {"maps-all": ("normal", "metallic_roughness", "emissive", "base_color"),
              "maps-normal": ("normal",), "maps-metallic_roughness": ("metallic_roughness",),
              "maps-emissive": ("emissive",), "maps-base_color": ("base_color",)}


@pytest.fixture(scope="module")
def map_assets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("gltf-three-maps")
    made = {name: scenes.maps_plane(folder, maps, name=f"{name}.glb")
            for name, maps in MAP_ASSETS.items()}
    made["maps-all-flipped"] = scenes.maps_plane(folder, MAP_ASSETS["maps-all"], scale=-1.0,
                                                 name="maps-all-flipped.glb")
    made["maps-all-uv1"] = scenes.maps_plane(folder, MAP_ASSETS["maps-all"],
                                             second=("normal", "metallic_roughness"),
                                             name="maps-uv1.glb")
    for w, label in ((1.0, "tangents"), (-1.0, "tangents-mirrored")):
        made[f"maps-all-{label}"] = scenes.maps_plane(folder, MAP_ASSETS["maps-all"],
                                                      tangent_w=w, name=f"maps-{label}.glb")
    return made


def _uncached_render(path: Path) -> np.ndarray:
    with tempfile.TemporaryDirectory() as tmp:
        png = Path(tmp) / "render.png"
        assert main(["render", str(path), "-o", str(png), "--size", f"{SIZE[0]}x{SIZE[1]}",
                     "--samples", "0", "--encoding", "srgb", "--gltf-brdf", "mix"]) == 0
        with Image.open(png) as img:
            return np.asarray(img.convert("RGB")).copy()


@pytest.mark.parametrize("name", list(MAP_ASSETS))
def test_maps_without_three_departures_draw_what_render_draws(page, map_assets, name):
    path = map_assets[name]
    mask = eroded(ids_of(page, path)[0], ERODE)
    ours = render(path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, ours, mask)
    print(f"{name}, three.js without {' and '.join(DEPARTURES)}: "
          f"{measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)


@pytest.mark.parametrize("name", list(MAP_ASSETS))
def test_maps_against_stock_three(page, map_assets, name):
    """As it stands three.js is brighter on the plane's metal, by its compensation (it
    fails the rule on every asset: the plane's factors are a rough metal)."""
    path = map_assets[name]
    mask = eroded(ids_of(page, path)[0], ERODE)
    ours = render(path)
    three = three_render(page, path, SIZE)
    result = compare(three, ours, mask)
    print(f"{name}, stock three.js: {measured(three, ours, mask)}; {result}")
    assert not result.passes
    assert (three.astype(int) - ours.astype(int))[mask].mean() > 0.5


@pytest.mark.parametrize("label", ["tangents", "tangents-mirrored"])
def test_the_mesh_tangents_against_three(page, map_assets, label):
    """The maps plane with a TANGENT of (1, 0, 0, w): both take the mesh's frame (three.js
    its vertex tangents, vBitangent = cross(normal, tangent) * w). w = 1 is the frame the
    derivatives build on this plane, so the picture is the derivatives' one; w = -1
    mirrors the bitangent, and both renderers draw it mirrored."""
    path = map_assets[f"maps-all-{label}"]
    mask = eroded(ids_of(page, path)[0], ERODE)
    ours = render(path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, ours, mask)
    print(f"maps plane, {label}, three.js without its departures: "
          f"{measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)
    derivatives = compare(render(map_assets["maps-all"]), ours, mask)
    assert derivatives.passes == (label == "tangents"), str(derivatives)


def test_maps_on_the_second_texcoord_set_against_three(page, map_assets, monkeypatch):
    """The maps plane with its normal and metallic-roughness maps on TEXCOORD_1 (u and v
    swapped: a mirrored mapping) under a KHR_texture_transform of their own, the base
    colour and emissive maps on TEXCOORD_0: shadergen's second texcoord stream
    (aTexcoord1), three.js's texture channel 1. Its sabotage: every map read through the
    first stream (the base colour texture's), as before the second existed."""
    path = map_assets["maps-all-uv1"]
    mask = eroded(ids_of(page, path)[0], ERODE)
    ours = render(path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, ours, mask)
    print(f"maps plane, normal and metallic-roughness maps on TEXCOORD_1, three.js without "
          f"its departures: {measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)
    import shadergen.gltf_scene as gltf_scene
    from shadergen.material import material

    def one_stream(*args, **kwargs):
        return material(*args, **{**kwargs, "map_texcoords": None})

    monkeypatch.setattr(gltf_scene, "material", one_stream)
    first = compare(three, _uncached_render(path), mask)
    print(f"maps plane, TEXCOORD_1's maps read through TEXCOORD_0: {first}")
    assert not first.passes and first.max_levels > 32, str(first)


def test_a_flipped_normal_map_fails(page, map_assets):
    """The comparison sees the normal map's orientation: render's drawing of the plane
    with normalTexture.scale -1 (x and y of every texel negated) is far from three.js's
    of the plane as it is."""
    path = map_assets["maps-all"]
    mask = eroded(ids_of(page, path)[0], ERODE)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, render(map_assets["maps-all-flipped"]), mask)
    print(f"normal map flipped: {result}")
    assert not result.passes and result.max_levels > 16, str(result)


def test_data_maps_filtered_with_8_bit_weights_fail(page, map_assets, monkeypatch):
    """Why render uploads a data map as float texels (Resources.upload): as RGBA8,
    llvmpipe's bilinear filter weighs with 8 bits, and the normal and roughness between
    texels move a smooth metal's highlights (roughness 0.1 under a normal map of waves)
    by many levels from Chromium's (measured: 1.6 % of the pixels beyond 2/255, up to
    29/255 against three.js). The same maps as float texels agree within 1/255."""
    path = map_assets["maps-all"]
    mask = eroded(ids_of(page, path)[0], ERODE)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)

    def rgba8(self: Resources, rgba: np.ndarray, srgb: bool):
        size = (rgba.shape[1], rgba.shape[0])
        return self.ctx.texture(size, 4, np.ascontiguousarray(rgba).tobytes(),
                                **({"internal_format": 0x8C43} if srgb else {}))

    monkeypatch.setattr(Resources, "upload", rgba8)
    result = compare(three, _uncached_render(path), mask)
    print(f"data maps as RGBA8: {measured(three, _uncached_render(path), mask)}; {result}")
    assert not result.passes, str(result)


def test_alpha_modes_against_three(page, tmp_path, monkeypatch):
    """The alpha planes (tests/gltf/scenes.py alpha_planes): an opaque plane, a masked
    one cut in stripes, two blended ones in front, added in that order. Measured: stock
    three.js within 4/255 but for 49 pixels on the stripes' cut edges, which the two
    place a fraction of a pixel apart (helpers.displaced; three.js's id image does not
    cut the stripes, so they are not eroded); 0.22 % beyond 2/255. The dielectrics make
    its departures negligible here. Sabotages: the blended planes drawn in the file's
    order (the far one over the near), or the mask not cut."""
    path = scenes.alpha_planes(tmp_path)
    mask = eroded(ids_of(page, path)[0], ERODE)
    three = three_render(page, path, SIZE)
    result = compare(three, render(path), mask)
    print(f"alpha planes, stock three.js: {measured(three, render(path), mask)}; {result}")
    assert result.passes, str(result)
    import shadergen.runtime.scene as runtime_scene

    monkeypatch.setattr(runtime_scene, "draw_order", lambda objects, mat_v: objects)
    unsorted = compare(three, _uncached_render(path), mask)
    print(f"blended planes unsorted: {unsorted}")
    assert not unsorted.passes and unsorted.max_levels > 16, str(unsorted)
    monkeypatch.undo()
    monkeypatch.setattr("shadergen.runtime.frame.blending", lambda ctx, obj: None)
    monkeypatch.setattr(runtime_scene, "blending", lambda ctx, obj: None)
    unblended = compare(three, _uncached_render(path), mask)
    print(f"no blending: {unblended}")
    assert not unblended.passes and unblended.max_levels > 16, str(unblended)


SAMPLES = Path(__file__).resolve().parents[1] / "gltf" / "samples"


@pytest.mark.parametrize("name", ["BoxTextured", "BoxVertexColors", "Cameras",
                                  "AnimatedTriangle"])
def test_khronos_samples_against_three(page, name):
    """Khronos's own files (tests/gltf/samples): a base colour texture under its sampler,
    vertex colours, a file's cameras, an animated triangle's bind pose. Those without a
    camera or lights are seen and lit by three.js as shadergen frames and lights them
    (gltf_three.framing). Measured: within 1/255 with three.js's departures off, 3/255
    on BoxTextured (0.07 % beyond 2/255). Stock three.js, BoxTextured passes as it
    stands (3/255); the others leave metallic at glTF's default 1, a rough metal, and
    differ by three.js's compensation (up to 85/255), as the maps plane does."""
    path = SAMPLES / name / f"{name}.gltf"
    mask = eroded(ids_of(page, path)[0], ERODE)
    ours = render(path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, ours, mask)
    print(f"{name}, three.js without its departures: {measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)


def test_a_sampler_ignored_fails(page, monkeypatch):
    """BoxTextured's sampler minifies NEAREST_MIPMAP_LINEAR: drawn with the default
    trilinear filter instead (as render did before it read samplers), its logo's texels
    differ by up to 119/255 from three.js's, which honours the sampler."""
    import shadergen.gltf_scene as gltf_scene
    from shadergen.maps import Sampling

    path = SAMPLES / "BoxTextured" / "BoxTextured.gltf"
    mask = eroded(ids_of(page, path)[0], ERODE)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    monkeypatch.setattr(gltf_scene, "_sampling", lambda texture, notes: Sampling())
    result = compare(three, _uncached_render(path), mask)
    print(f"BoxTextured, its sampler ignored: {result}")
    assert not result.passes and result.max_levels > 32, str(result)


def test_the_cases_row_against_three(page, tmp_path, monkeypatch):
    """tests/gltf/scenes.py cases_row: a double-sided plane seen from its back, a checker
    under KHR_texture_transform, vertex colours, a checker times vertex colours,
    KHR_materials_emissive_strength. Its sabotages: the double-sided plane's normal not
    turned (the back shaded as the front, which faces away from the sun); the checker's
    vertex colours left out."""
    path = scenes.cases_row(tmp_path)
    mask = eroded(ids_of(page, path)[0], ERODE)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, render(path), mask)
    print(f"cases row, three.js without its departures: {measured(three, render(path), mask)}"
          f"; {result}")
    assert result.passes, str(result)
    stock = compare(three_render(page, path, SIZE), render(path), mask)
    print(f"cases row, stock three.js: {stock}")
    assert stock.passes, str(stock)  # dielectrics: three.js's departures are small here
    import shadergen.gltf_scene as gltf_scene
    from shadergen.material import material

    def one_sided_normal(*args, **kwargs):  # both sides still drawn (the object's flag)
        return material(*args, **{**kwargs, "double_sided": False})

    monkeypatch.setattr(gltf_scene, "material", one_sided_normal)
    unturned = compare(three, _uncached_render(path), mask)
    print(f"cases row, the back's normal not turned: {unturned}")
    assert not unturned.passes and unturned.max_levels > 32, str(unturned)

    def texture_alone(*args, **kwargs):  # COLOR_0 beside the texture not drawn
        if kwargs.get("kd_source") == "texture_vertex":
            kwargs["kd_source"] = "texture"
        return material(*args, **kwargs)

    monkeypatch.setattr(gltf_scene, "material", texture_alone)
    uncoloured = compare(three, _uncached_render(path), mask)
    print(f"cases row, the textured plane's vertex colours left out: {uncoloured}")
    assert not uncoloured.passes and uncoloured.max_levels > 32, str(uncoloured)
