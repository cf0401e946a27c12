"""Proof against a renderer nobody here wrote (issue 25): three.js (npm three 0.187.0,
pinned in tests/web/npm) draws glTF files with its own GLTFLoader, MeshStandardMaterial
and KHR_lights_punctual lights in headless Chromium (tests/web/pages/gltf_three.html);
``shadergen render`` draws the same files with glTF's metallic-roughness BRDF. The two
are compared on three.js's interior pixels (its object-id image eroded by ERODE px), in
sRGB 8 bits, by the page tests' rule (helpers.compare).

What three.js 0.187 computes for a punctual light (its shader chunks):
``RE_Direct_Physical`` (lights_physical_pars_fragment) adds
irradiance x BRDF_GGX x multiScatteringCompensation to the specular and
irradiance x BRDF_Lambert(diffuseContribution) x (1 - F) to the diffuse, with
F = F_Schlick(0.04, 1, V.H): the (1 - F) that glTF's Appendix B has ("glTF fresnel_mix",
its comment says; earlier releases had none, and the `filament` form of
metallic_roughness leaves it out as they and Filament do). BRDF_GGX is F_Schlick of
mix(0.04, base, metallic) x V_GGX_SmithCorrelated x D_GGX at alpha = roughness^2, the
Appendix B specular term for term. Two departures remain, both of three.js's material,
not of its lights:

- ``multiScatteringCompensation`` (lights_fragment_begin): 1 + F0 (1 / Ess - 1), Ess
  from its DFG table (DFGLUTData.js) at (roughness, N.V): Turquin's energy
  compensation, on direct light too. It brightens specular in proportion to F0 and
  to the energy single scattering loses: x 1.9 to 2.7 in red on the roughness-1 metal,
  x 1.03 to 1.07 on the roughness-0.4 one, ~1 % on a dielectric (F0 = 0.04).
- ``geometryRoughness`` (lights_physical_fragment): the largest screen-space derivative
  of the normal added to roughness (after its floor, 0.045 in 0.187, no longer r150's
  0.0525; our smallest roughness, 0.05, is above both). A grid sphere's radius is ~21
  px, so the normal turns ~0.047 a pixel at its centre, more towards its outline: a
  roughness-0.05 highlight is widened and its peak drops by up to 174/255.

Its lights follow Filament rather than KHR_lights_punctual's recommendation: the
spot is getSpotAttenuation = smoothstep(cos outer, cos inner, cd), the range window
getDistanceAttenuation's saturate(1 - (d/range)^4)^2, the falloff 1 / max(d^2, 0.01).
shadergen's spot (lights/spot.glsl: t^2 (3 - 2t)) and range window
(templates/library/range_window.glsl: squared) are the same, so these agree; turning
three.js's into KHR's recommendation (t^2, an unsquared window) makes the comparison fail.
The falloffs' floors differ (shadergen's d^2 >= 1e-4, lights/positional_highp.glsl; three's
0.01) but only within 0.1 of a light, and no surface here is nearer than 2.5.

The page can turn each departure off (gltf_three.html's NEUTRAL, which patches the chunk
for its materials alone): with multiscatter and geometry_roughness off, every asset
passes the page tests' rule against the `mix` form.
"""

from __future__ import annotations

import functools
import math
import re
import tempfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from shadergen.cli import main

from gltf import make, scenes  # tests/gltf (pytest puts tests/ on sys.path)
from .gltf_three import eroded, three_ids, three_render
from .serve import npm_package
from .helpers import ERODE, LOOSE_LEVELS, Comparison, compare

pytestmark = pytest.mark.full  # every browser comparison is in the full tier (pyproject.toml)

SIZE = (320, 240)
#: three.js's two departures from glTF's BRDF (gltf_three.html's NEUTRAL)
DEPARTURES = ("multiscatter", "geometry_roughness")
GRIDS = tuple(f"grid-{light}" for light in scenes.GRID_LIGHTS)
SPHERES = tuple(f"sphere-{kind}" for kind in scenes.SPHERES)
#: a needle (see needles): within 12 % in linear light, at most MAX_NEEDLES an asset
NEEDLE = 0.12
MAX_NEEDLES = 3
#: a needle stands at least this many levels above its 8 neighbours
NEEDLE_STEP = 32


@pytest.fixture(scope="module")
def assets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Every asset by name: the grid under each light alone, and each single sphere."""
    folder = tmp_path_factory.mktemp("gltf-three")
    made = {f"grid-{light}": scenes.sphere_grid(folder, [light]) for light in scenes.GRID_LIGHTS}
    made.update({f"sphere-{kind}": scenes.single_sphere(folder, kind) for kind in scenes.SPHERES})
    return made


@functools.cache
def render(path: Path, form: str = "mix", encoding: str = "srgb",
           size: tuple[int, int] = SIZE) -> np.ndarray:
    """``shadergen render FILE --gltf-brdf FORM --encoding ENCODING --samples 0`` at
    ``size`` as uint8 RGB."""
    with tempfile.TemporaryDirectory() as tmp:
        png = Path(tmp) / "render.png"
        assert main(["render", str(path), "-o", str(png), "--size", f"{size[0]}x{size[1]}",
                     "--samples", "0", "--encoding", encoding, "--gltf-brdf", form]) == 0
        with Image.open(png) as img:
            return np.asarray(img.convert("RGB")).copy()


_ids: dict[tuple[Path, tuple[int, int]], tuple[np.ndarray, list[str]]] = {}


def ids_of(page, path: Path, size: tuple[int, int] = SIZE) -> tuple[np.ndarray, list[str]]:
    """three.js's object ids of ``path`` and its meshes' names, drawn once a process."""
    if (path, size) not in _ids:
        _ids[path, size] = three_ids(page, path, size)
    return _ids[path, size]


def interior_of(page, path: Path, size: tuple[int, int] = SIZE) -> np.ndarray:
    return eroded(ids_of(page, path, size)[0], ERODE)


def to_linear(srgb: np.ndarray) -> np.ndarray:
    x = srgb.astype(float) / 255
    return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def needles(three: np.ndarray, ours: np.ndarray, ids: np.ndarray, names: list[str]) -> np.ndarray:
    """The peak pixel of a roughness-0.05 highlight narrower than a pixel, where the two
    drawings are within NEEDLE of each other in linear light. GGX at alpha = 0.0025
    falls to half ~0.0016 rad off its peak (D ~ 1 / (alpha^2 + theta^2)^2), so its
    value changes by up to 2 / alpha = 800 per radian there; on a grid sphere the normal
    turns ~0.047 rad a pixel, so the two rasterisers' sub-pixel placement of the same
    vertices (a few thousandths of a pixel) moves the peak pixel by ~10 %. That one
    pixel, brighter than its 8 neighbours (~35/255 around 170/255), lies outside
    helpers.displaced's reach. Only on the grid's bottom row (ROUGHNESS[0])."""
    value = ours.astype(int).max(axis=-1)
    padded = np.pad(value, 1, constant_values=0)
    windows = np.lib.stride_tricks.sliding_window_view(padded, (3, 3)).reshape(*value.shape, 9)
    around = np.delete(windows, 4, axis=-1).max(axis=-1)  # the 8 neighbours
    peak = value >= around + NEEDLE_STEP
    smooth = np.isin(ids, [i for i, n in enumerate(names) if n.endswith("_r0")])
    a, b = to_linear(three), to_linear(ours)
    near = (np.abs(a - b) <= NEEDLE * np.maximum(a, b)).all(axis=-1)
    return peak & smooth & near


def agreement(three: np.ndarray, ours: np.ndarray, mask: np.ndarray, ids: np.ndarray,
              names: list[str]) -> tuple[Comparison, int]:
    """helpers.compare on ``mask`` less the needles beyond LOOSE_LEVELS, and how many it
    left out."""
    apart = np.abs(three.astype(int) - ours.astype(int)).max(axis=-1) > LOOSE_LEVELS
    left_out = mask & apart & needles(three, ours, ids, names)
    result = compare(three, ours, mask & ~left_out)
    count = int(left_out.sum())
    return result, count


def measured(three: np.ndarray, ours: np.ndarray, mask: np.ndarray) -> str:
    diff = np.abs(three.astype(int) - ours.astype(int)).max(axis=-1)[mask]
    signed = (three.astype(int) - ours.astype(int)).mean(axis=-1)[mask].mean()
    return (f"largest {diff.max()}/255, {100 * (diff > LOOSE_LEVELS).mean():.2f} % over "
            f"{LOOSE_LEVELS}/255, mean three.js - shadergen {signed:+.2f}/255")


def test_three_draws_the_grid_lit_where_its_lights_are(page, assets):
    """three.js's own drawing, before any comparison: 16 spheres in the mask, in grid
    order, each lit by the sun on its upper right (the sun stands at +x +y +z); under
    the spot alone the lower left corner, outside its 0.45 rad cone, is black."""
    path = assets["grid-directional"]
    ids, names = ids_of(page, path)
    mask = interior_of(page, path)
    assert names == [f"m{c}_r{r}" for r in range(4) for c in range(4)], names
    image = three_render(page, path, SIZE).astype(int).max(axis=-1)
    ys, xs = np.indices(ids.shape)
    for i, name in enumerate(names):
        where = mask & (ids == i)
        assert where.sum() > 600, (name, int(where.sum()))
        cy, cx = ys[where].mean(), xs[where].mean()
        upper_right = where & (ys < cy) & (xs > cx)
        lower_left = where & (ys > cy) & (xs < cx)
        assert image[upper_right].mean() > image[lower_left].mean() + 10, name
    spot = three_render(page, assets["grid-spot"], SIZE).astype(int).max(axis=-1)
    assert spot[mask & (ids == names.index("m0_r0"))].max() == 0
    assert spot[mask & (ids == names.index("m1_r1"))].mean() > 40


@pytest.mark.parametrize("name", GRIDS + SPHERES)
def test_three_without_its_two_departures_draws_what_render_draws(page, assets, name):
    """With multiscatter and geometry_roughness turned off, three.js draws what
    ``render --gltf-brdf mix`` draws: the page tests' rule (every interior pixel within
    4/255 but a highlight displaced by a fraction of a pixel, at most 0.5 % beyond 2/255).
    Measured: the spheres within 2/255; the grids within 2/255 but for 1 to 3 pixels an
    asset on the roughness-0.05 highlights (up to 14/255), displaced by a fraction of a
    pixel (helpers.displaced) or a needle (see needles)."""
    path = assets[name]
    ids, names = ids_of(page, path)
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result, left_out = agreement(three, render(path), mask, ids, names)
    print(f"{name}, three.js without {' and '.join(DEPARTURES)} against mix: "
          f"{measured(three, render(path), mask)}; {result}; {left_out} needles left out")
    assert result.passes and left_out <= MAX_NEEDLES, (str(result), left_out)


@pytest.mark.parametrize("name", GRIDS + SPHERES)
def test_three_as_it_stands_against_render(page, assets, name):
    """Stock three.js against the `mix` form, the bound each asset meets and why.

    - sphere-dielectric: the page tests' rule holds as is (largest 2/255): F0 = 0.04
      makes the compensation ~1 + 0.04 (1/Ess - 1) on an already small specular, and the
      sphere's normal turns ~0.012 a pixel at its centre (radius 82 px), ~0.01 on
      roughness 0.5.
    - sphere-metal: three.js brighter on average, by the compensation (F0 = base colour,
      roughness 0.4: largest 14/255 from it alone) and the widened highlight (largest 19
      with both); fails the rule, passes it with both off (the test above).
    - the grids: fail the rule on the roughness-0.05 row (geometry_roughness, up to
      174/255) and the rough metals (multiscatter); the roughness-1 row is untouched by
      geometry_roughness (three.js clamps roughness to 1), so turning multiscatter off
      alone makes that row pass."""
    path = assets[name]
    ids, names = ids_of(page, path)
    mask = interior_of(page, path)
    ours = render(path)
    three = three_render(page, path, SIZE)
    result = compare(three, ours, mask)
    print(f"{name}, stock three.js against mix: {measured(three, ours, mask)}; {result}")
    if name == "sphere-dielectric":
        assert result.passes and result.max_levels <= 3, str(result)
        return
    assert not result.passes, str(result)
    diff = three.astype(int) - ours.astype(int)
    assert diff[mask].mean() > 0.5, "three.js is brighter: its compensation adds energy"
    if name.startswith("grid"):
        no_multiscatter = three_render(page, path, SIZE, neutral=["multiscatter"])
        rough = mask & np.isin(ids, [names.index(f"m{c}_r3") for c in range(4)])
        assert agreement(no_multiscatter, ours, rough, ids, names)[0].passes
        assert not compare(three, ours, rough).passes
        smooth = mask & np.isin(ids, [names.index(f"m{c}_r{r}") for c in range(4)
                                      for r in (0, 1)])
        no_widening = three_render(page, path, SIZE, neutral=["geometry_roughness"])
        assert agreement(no_widening, ours, smooth, ids, names)[0].passes
        assert not compare(three, ours, smooth).passes


@pytest.mark.parametrize("name, light", [("grid-spot", "spot"), ("grid-point_range", "range")])
def test_khr_recommendations_in_three_fail(page, assets, name, light):
    """shadergen's spot cone and range window are three.js's (smoothstep, a squared
    window), not KHR_lights_punctual's recommended t^2 and unsquared window: three.js
    patched to the recommendation no longer matches."""
    path = assets[name]
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, neutral=[*DEPARTURES, light])
    result = compare(three, render(path), mask)
    print(f"{name}, three.js with KHR's {light} against mix: {result}")
    assert not result.passes, str(result)


def test_the_filament_form_fails_against_three_js(page, assets):
    """three.js 0.187 has glTF's (1 - F) on the diffuse (RE_Direct_Physical), so the
    `filament` form (no 1 - F, as three.js before its fresnel_mix change) is ~4 % too bright
    on the dielectric's diffuse: measured largest 5/255, ~77 % of pixels beyond 2/255."""
    path = assets["sphere-dielectric"]
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    result = compare(three, render(path, "filament"), mask)
    print(f"sphere-dielectric, three.js against the filament form: {result}")
    assert not result.passes, str(result)


def test_the_widening_is_screen_space(page, assets):
    """geometryRoughness is a screen-space derivative: drawn at twice the size, the
    roughness-0.05 metal's excess over shadergen (the linear energy of its interior
    pixels, three.js / shadergen - 1; multiscatter off) falls by half or more (measured
    3.3 at 320 x 240, 1.1 at 640 x 480), and with geometry_roughness off it is none at
    either size, within 5 %: most of this black mirror's energy is in its one-pixel
    highlight, which the two rasterisers sample up to NEEDLE apart (measured -1.8 %)."""
    path = assets["grid-directional"]
    excess = {}
    for size in (SIZE, (2 * SIZE[0], 2 * SIZE[1])):
        ids, names = ids_of(page, path, size)
        where = interior_of(page, path, size) & (ids == names.index("m3_r0"))
        ours = to_linear(render(path, size=size))[where].sum()
        for neutral in (("multiscatter",), DEPARTURES):
            three = to_linear(three_render(page, path, size, neutral=neutral))[where].sum()
            excess[size, neutral] = three / ours - 1
    print("roughness-0.05 metal, three.js's excess energy by size and what is off:",
          {f"{w}x{h} {'+'.join(n)}": round(float(e), 3) for ((w, h), n), e in excess.items()})
    small, large = (excess[size, ("multiscatter",)] for size in (SIZE, (2 * SIZE[0], 2 * SIZE[1])))
    assert small > 1 and large < 0.5 * small
    assert all(abs(e) < 0.05 for (_, n), e in excess.items() if n == DEPARTURES)


def test_the_lerp_f0_form_differs_between_metallic_0_and_1_only(page, assets):
    """three.js mixes the dielectric and the metal as Appendix B defines (its diffuse
    (1 - metallic) base x (1 - F(0.04)), its specular F(mix(0.04, base, metallic))):
    the `lerp_f0` form, equal to `mix` at metallic 0 and 1, agrees there and fails on
    the grid's metallic 1/3 and 2/3 columns, whose diffuse it darkens by 1 - F(F0)."""
    path = assets["grid-directional"]
    ids, names = ids_of(page, path)
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    ours = render(path, "lerp_f0")
    ends = mask & np.isin(ids, [i for i, n in enumerate(names) if n[1] in "03"])
    between = mask & ~ends
    result, _ = agreement(three, ours, ends, ids, names)
    assert result.passes, str(result)
    result = compare(three, ours, between)
    print(f"grid-directional, metallic 1/3 and 2/3, three.js against lerp_f0: {result}")
    assert not result.passes, str(result)


def test_a_doubled_light_fails(page, assets, tmp_path):
    """The metal sphere with its light's intensity doubled, drawn by shadergen, against
    three.js's drawing of the file as it is (both departures off): the comparison fails."""
    path = assets["sphere-metal"]
    tree, blob = make.glb_parts(path)
    tree["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] *= 2
    doubled = tmp_path / "doubled.glb"
    doubled.write_bytes(make.pack_glb(tree, blob))
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, neutral=DEPARTURES)
    assert compare(three, render(path), mask).passes
    result = compare(three, render(doubled), mask)
    print(f"sphere-metal, shadergen with the light doubled: {result}")
    assert not result.passes, str(result)


@pytest.mark.parametrize("name", ["sphere-dielectric", "grid-point"])
def test_linear_output_matches_too(page, assets, name):
    """outputColorSpace LinearSRGBColorSpace against --encoding linear: the same rule."""
    path = assets[name]
    mask = interior_of(page, path)
    three = three_render(page, path, SIZE, encoding="linear", neutral=DEPARTURES)
    result = compare(three, render(path, encoding="linear"), mask)
    print(f"{name}, linear output: {result}")
    assert result.passes, str(result)


@functools.cache
def dfg_table() -> np.ndarray:
    """three.js's DFG table, (N.V rows, roughness columns, (scale, bias)), 16 x 16, read
    from its DFGLUTData.js (half floats)."""
    js = (npm_package("three") / "src" / "renderers" / "shaders" / "DFGLUTData.js").read_text()
    body = js[js.index("new Uint16Array( ["):js.index("] );")]
    halves = np.array([int(h, 16) for h in re.findall(r"0x[0-9a-f]{4}", body)], np.uint16)
    return halves.view(np.float16).astype(float).reshape(16, 16, 2)


def dfg(roughness: float, n_dot_v: np.ndarray) -> np.ndarray:
    """The table as a LinearFilter, ClampToEdge texture samples it at
    (roughness, n_dot_v): bilinear between texel centres."""
    table = dfg_table()
    s = np.clip(np.full_like(n_dot_v, roughness) * 16 - 0.5, 0, 15)
    t = np.clip(n_dot_v * 16 - 0.5, 0, 15)
    i0, j0 = np.floor(s).astype(int), np.floor(t).astype(int)
    i1, j1 = np.minimum(i0 + 1, 15), np.minimum(j0 + 1, 15)
    fs, ft = (s - i0)[..., None], (t - j0)[..., None]
    return ((table[j0, i0] * (1 - fs) + table[j0, i1] * fs) * (1 - ft)
            + (table[j1, i0] * (1 - fs) + table[j1, i1] * fs) * ft)


def n_dot_v(camera: dict, centre: list[float], radius: float) -> tuple[np.ndarray, np.ndarray]:
    """N.V at each pixel centre of SIZE for the (exact) sphere ``centre``, ``radius``
    seen by the glTF ``camera`` (looking down -z), and where the sphere is hit."""
    w, h = SIZE
    tan = math.tan(camera["perspective"]["yfov"] / 2)
    ys, xs = np.indices((h, w)) + 0.5
    ray = np.stack([(2 * xs / w - 1) * tan * w / h, (1 - 2 * ys / h) * tan,
                    -np.ones((h, w))], axis=-1)
    ray /= np.linalg.norm(ray, axis=-1, keepdims=True)
    eye = np.subtract(camera["translation"], centre)
    b = ray @ eye
    disc = b * b - (eye @ eye - radius * radius)
    normal = eye + (-b - np.sqrt(np.maximum(disc, 0)))[..., None] * ray
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return np.clip(-(normal * ray).sum(axis=-1), 0, 1), disc > 0


@pytest.mark.parametrize("name, sphere, neutral", [
    ("grid-point", "m3_r3", ()),  # roughness 1: geometryRoughness is clamped away
    ("sphere-metal", "metal", ("geometry_roughness",))])
def test_the_compensation_is_what_three_js_dfg_table_says(page, assets, name, sphere, neutral):
    """On a metal (no diffuse) three.js's drawing is shadergen's times
    multiScatteringCompensation = 1 + F0 (1 / (dfg.x + dfg.y) - 1), F0 the base colour,
    dfg its table at (roughness, N.V), in linear light: each pixel within the two
    sides' 8-bit rounding and 1 %, and within 1 % on average, where the factor itself is
    1.9 to 2.7 (red, roughness 1) or 1.03 to 1.07 (roughness 0.4)."""
    path = assets[name]
    ids, names = ids_of(page, path)
    if name.startswith("grid"):
        column, row = int(sphere[1]), int(sphere[4])
        camera, radius = scenes.GRID_CAMERA, scenes.GRID_RADIUS
        centre = scenes.grid_position(column, row)
        roughness = scenes.ROUGHNESS[row]
    else:
        camera, centre, radius = scenes.SPHERE_CAMERA, [0.0, 0.0, 0.0], scenes.SPHERE_RADIUS
        roughness = scenes.SPHERES[sphere][1]
    cos, hit = n_dot_v(camera, centre, radius)
    table = dfg(roughness, cos)
    factor = 1 + np.array(scenes.BASE_COLOR) * (1 / (table[..., 0] + table[..., 1]) - 1)[..., None]
    ours8, three8 = render(path), three_render(page, path, SIZE, neutral=neutral)
    ours, three = to_linear(ours8), to_linear(three8)
    unclipped = (ours8.max(axis=-1) < 255) & (three8.max(axis=-1) < 255)
    where = (interior_of(page, path) & (ids == names.index(sphere)) & hit & unclipped
             & (ours.min(axis=-1) > 0.02))
    predicted = ours[where] * factor[where]
    # each side rounded to 8 bits (half a step each), and 1 % for N.V on the exact
    # sphere instead of the 32 x 16 one's interpolated normal
    steps = [to_linear(np.minimum(x[where].astype(int) + 1, 255)) - to_linear(x[where])
             for x in (ours8, three8)]
    allowed = 0.5 * (steps[0] * factor[where] + steps[1]) + 0.01 * predicted
    off = three[where] / predicted - 1
    print(f"{name} {sphere}: compensation {factor[where].min(axis=0).round(3)} to "
          f"{factor[where].max(axis=0).round(3)}; three.js / (shadergen x it) - 1: mean "
          f"{off.mean(axis=0).round(4)}, largest {np.abs(off).max(axis=0).round(4)} on "
          f"{int(where.sum())} pixels; largest share of the allowance "
          f"{(np.abs(three[where] - predicted) / allowed).max():.2f}")
    assert where.sum() > 150
    assert (np.abs(three[where] - predicted) <= allowed).all()
    assert np.abs(off.mean(axis=0)).max() < 0.01
    assert np.abs(three[where] / ours[where] - 1).mean() > 0.005  # the factor is there


def test_both_take_the_image_aspect_not_the_files(page, assets):
    """The file's camera says aspectRatio 4/3; drawn at 2:1, both use the image's
    (three.js: the page sets camera.aspect; shadergen render the same) and agree."""
    path, size = assets["sphere-dielectric"], (400, 200)
    mask = interior_of(page, path, size)
    three = three_render(page, path, size, neutral=DEPARTURES)
    result = compare(three, render(path, size=size), mask)
    print(f"sphere-dielectric at 400 x 200: {result}")
    assert result.passes, str(result)
