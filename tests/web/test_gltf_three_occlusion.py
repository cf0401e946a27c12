"""The occlusion map against three.js (issue 25): the maps plane (tests/gltf/scenes.py
maps_plane) with a base colour, a metallic-roughness, an emissive and an occlusion
texture (an ORM-style image: occlusion in R, other ramps in G and B), under its point
light and an ambient light of irradiance AMBIENT: ``shadergen render --gltf-ambient``
against three.js's GLTFLoader and MeshStandardMaterial with an AmbientLight of that
irradiance, compared as tests/web/test_gltf_three.py compares its assets.

glTF has no ambient light, and KHR_lights_punctual brings no indirect light: the
occlusionTexture darkens nothing in a file's own scene, in either renderer. Under an
ambient light of irradiance E both take its diffuse reflection, E (1 - metallic) base /
pi (three.js: irradiance x BRDF_Lambert(diffuseContribution), RE_IndirectDiffuse_Physical),
times the same occlusion, 1 + strength (R - 1) (three.js's aomap_fragment, aoMapIntensity =
strength), and add the emission unoccluded. The systematic difference, measured below:
three.js also takes away its DFG table's specular albedo, (1 - F_ss E_ss - F_ms E_ms) at
(roughness, N.V), energy its specular lobe would reflect of an environment; with no
environment map that energy is reflected nowhere. shadergen keeps the Lambert part whole
(what glTF's fresnel_mix would give a uniform white sky is beyond both)."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from shadergen.cli import main

from gltf import scenes  # tests/gltf (pytest puts tests/ on sys.path)
from .gltf_three import eroded, three_render
from .helpers import ERODE, compare
from .test_gltf_three import DEPARTURES, SIZE, ids_of, measured

pytestmark = pytest.mark.full  # every browser comparison is in the full tier

#: the ambient light's irradiance (linear): bright enough that the occlusion's ramp and
#: the metalness's spans many 8-bit levels on the plane
AMBIENT = (1.5, 1.5, 1.5)
MAPS = ("base_color", "metallic_roughness", "emissive", "occlusion")
#: three.js's departures turned off: those of its direct light, and its ambient light's
#: specular albedo
NEUTRAL = (*DEPARTURES, "ambient_albedo")


@pytest.fixture(scope="module")
def plane(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return scenes.maps_plane(tmp_path_factory.mktemp("gltf-three-ao"), MAPS,
                             name="maps-occlusion.glb")


def _render(path: Path, *extra: str) -> np.ndarray:
    with tempfile.TemporaryDirectory() as tmp:
        png = Path(tmp) / "render.png"
        assert main(["render", str(path), "-o", str(png), "--size", f"{SIZE[0]}x{SIZE[1]}",
                     "--samples", "0", "--encoding", "srgb", *extra]) == 0
        with Image.open(png) as img:
            return np.asarray(img.convert("RGB")).copy()


def _ambient() -> tuple[str, str]:
    return ("--gltf-ambient", ",".join(repr(x) for x in AMBIENT))


def test_the_occlusion_map_against_three(page, plane, monkeypatch):
    """Both darken the ambient light's term by the map's R at its strength: within the
    comparison's rule once three.js's departures are off. Its sabotage: the map left
    out (the ambient term whole)."""
    mask = eroded(ids_of(page, plane)[0], ERODE)
    ours = _render(plane, *_ambient())
    three = three_render(page, plane, SIZE, neutral=NEUTRAL, ambient=AMBIENT)
    result = compare(three, ours, mask)
    print(f"occlusion plane, three.js without {', '.join(NEUTRAL)}: "
          f"{measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)
    import shadergen.gltf_scene as gltf_scene
    from shadergen.material import material

    def unoccluded(*args, **kwargs):
        maps = {k: v for k, v in kwargs["maps"].items() if k != "occlusion"}
        return material(*args, **{**kwargs, "maps": maps})

    monkeypatch.setattr(gltf_scene, "material", unoccluded)
    whole = compare(three, _render(plane, *_ambient()), mask)
    print(f"occlusion map left out: {whole}")
    assert not whole.passes and whole.max_levels > 16, str(whole)


def test_without_an_ambient_light_the_occlusion_map_changes_nothing(page, plane):
    """The file's own scene (no --gltf-ambient, no AmbientLight): no indirect light, so
    shadergen leaves the map out (a note) and three.js's aoMap darkens a zero term; the
    two agree as on the maps plane without it."""
    mask = eroded(ids_of(page, plane)[0], ERODE)
    ours = _render(plane)
    three = three_render(page, plane, SIZE, neutral=DEPARTURES)
    result = compare(three, ours, mask)
    print(f"occlusion plane, no ambient light: {measured(three, ours, mask)}; {result}")
    assert result.passes, str(result)


def test_three_takes_its_specular_albedo_from_the_ambient_diffuse(page, plane):
    """With its ambient_albedo on, three.js is darker where the plane is a dielectric
    (the metalness ramp's bottom: metallic 0, diffuseContribution the base colour) by
    its specular albedo's share, and unchanged where it is a metal (no diffuse to
    take from)."""
    mask = eroded(ids_of(page, plane)[0], ERODE)
    ours = _render(plane, *_ambient())
    stock = three_render(page, plane, SIZE, neutral=DEPARTURES, ambient=AMBIENT)
    neutral = three_render(page, plane, SIZE, neutral=NEUTRAL, ambient=AMBIENT)
    darker = neutral.astype(int) - stock.astype(int)
    h = SIZE[1]
    bottom, top = mask.copy(), mask.copy()
    bottom[: h * 5 // 8] = False  # the plane's lower part: the dielectric end
    top[h * 3 // 8:] = False  # its upper part: the metal end
    print(f"three.js's ambient albedo: {measured(stock, ours, mask)}; darker by "
          f"{darker[bottom].mean():.2f} levels at the dielectric end, "
          f"{darker[top].mean():.2f} at the metal end")
    assert darker[bottom].mean() > 2.0 * max(darker[top].mean(), 0.25)
    assert (darker[mask] >= 0).all()  # it only ever takes away
