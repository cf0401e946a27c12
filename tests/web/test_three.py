"""The three.js bridge (shadergen/web/three.js) in headless Chromium with npm's three.js
(pinned in tests/web/npm): a three.js scene lit by three.js lights, each object a
``threeMaterial`` of its pair, draws what ``shadergen render`` draws of the same scene
file, by the comparison of the page tests (interior pixels; helpers.compare). Lights left
in world space must fail it.

The materials page (three_materials.html) draws a sphere and a torus in each of three
materials (Lambert + Blinn-Phong, Oren-Nayar + Cook-Torrance, toon). three.js is given
shadergen's own vertex data as BufferGeometry (not its TorusGeometry, whose tessellation
and parametrisation differ), so that both sides draw the same triangles. Given two pairs a
material (one point light, two), it switches pair when the page adds a point light."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

import pytest

from shadergen.cli import main
from shadergen.web import runtime_files

from . import helpers
from .helpers import compare, interior, read_canvas, reference
from .serve import npm_package, serve


HERE = Path(__file__).resolve().parent
SCENE = "three"
MATERIALS = "three_materials"
TWO = "three_materials_two"
SIZE = (320, 240)


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The page's folder: the test page, three.js's build, the runtime's modules and the
    pairs, meshes and scene.json `shadergen web` writes for the scene file."""
    three = npm_package("three")
    folder = tmp_path_factory.mktemp("three-site")
    shutil.copy(HERE / "pages" / "three.html", folder / "index.html")
    shutil.copytree(three / "build", folder / "three")
    (folder / "shadergen").mkdir()
    for name, content in runtime_files().items():
        (folder / "shadergen" / name).write_bytes(content)
    assert main(["web", str(HERE / "scenes" / "three.toml"), "-o", str(folder / "page")]) == 0
    return folder


@pytest.fixture(scope="module")
def materials_site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The materials page's folder: three_materials.html, three.js, the runtime, and what
    `shadergen web` writes for three_materials.toml (page/) and three_materials_two.toml
    (two/: the same objects' pairs for two point lights)."""
    three = npm_package("three")
    folder = tmp_path_factory.mktemp("three-materials-site")
    shutil.copy(HERE / "three_materials.html", folder / "index.html")
    shutil.copytree(three / "build", folder / "three")
    (folder / "shadergen").mkdir()
    for name, content in runtime_files().items():
        (folder / "shadergen" / name).write_bytes(content)
    for scene, out in ((MATERIALS, "page"), (TWO, "two")):
        assert main(["web", str(HERE / "scenes" / f"{scene}.toml"), "-o", str(folder / out)]) == 0
    return folder


@pytest.fixture(autouse=True)
def _scene(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in (SCENE, MATERIALS, TWO):
        monkeypatch.setitem(helpers.SCENES, name, HERE / "scenes" / f"{name}.toml")


@contextmanager
def three_page(page, site: Path, **query: str) -> Iterator[None]:
    """The page of ``site`` opened with ``query``, ready and without an error, while the
    block runs (its server up)."""
    said: list[str] = []
    page.on("console", lambda m: said.append(f"{m.type}: {m.text}"))
    page.on("pageerror", lambda e: said.append(f"pageerror: {e}"))
    with serve(site) as url:
        page.goto(url + "index.html?" + "&".join(f"{k}={v}" for k, v in
                                                 {"size": f"{SIZE[0]}x{SIZE[1]}", **query}.items()))
        failed = page.evaluate("() => shadergenPage.ready.then(() => null, (e) => String(e && e.message || e))")
        assert failed is None and not [s for s in said if s.startswith("error")], (failed, said)
        yield
        assert not [s for s in said if s.startswith(("error", "pageerror"))], said


def three_image(page, site: Path, **query: str):
    with three_page(page, site, **query):
        return read_canvas(page)


def test_three_scene_matches_render(page, site):
    web = three_image(page, site)
    mask = interior(SCENE, SIZE)
    assert web[mask].mean() > 20  # lit, not black
    result = compare(web, reference(SCENE, SIZE), mask)
    print(f"three.js bridge: {result}")
    assert result.passes, str(result)
    assert result.max_levels <= 2, str(result)


@pytest.mark.full  # 4 s more; the comparison above is the fast tier's check of the bridge
def test_lights_left_in_world_space_fail(page, site):
    result = compare(three_image(page, site, sabotage="scene_space_lights"),
                     reference(SCENE, SIZE), interior(SCENE, SIZE))
    print(f"three.js bridge, lights in world space: {result}")
    assert not result.passes, str(result)


def within_two_levels(web: np.ndarray, scene: str) -> str:
    """``web`` against render of ``scene``: the page tests' rule, and every interior pixel
    of every object lit and within 2/255, but on a toon object's step edges (a step the
    two rasterisers place a fraction of a pixel apart: helpers.displaced). Says how close."""
    ref = reference(scene, SIZE)
    mask = interior(scene, SIZE)
    result = compare(web, ref, mask)
    assert result.passes, str(result)
    ids = helpers.object_ids(scene, SIZE)
    diff = np.abs(web.astype(int) - ref.astype(int)).max(axis=-1)
    edges = helpers.displaced(web, ref)
    said = []
    for i, obj in enumerate(helpers.description(scene).objects):
        where = mask & (ids == i)
        assert where.sum() > 2000 and web[where].mean() > 15, (obj.name, int(where.sum()))
        toon = obj.material.quantizer is not None
        over = where & (diff > 2)
        assert not (over & ~edges).any() if toon else not over.any(), (obj.name, int(diff[where].max()))
        said.append(f"{obj.name} {int(diff[where & ~over].max())}/255"
                    + (f" ({int(over.sum())} step-edge pixels up to {int(diff[where].max())}/255)" if over.any() else ""))
    return f"{result}; by object: " + ", ".join(said)


def test_three_materials_on_a_sphere_and_a_torus_match_render(page, materials_site):
    said = within_two_levels(three_image(page, materials_site), MATERIALS)
    print(f"three.js bridge, three materials on a sphere and a torus: {said}")


def test_a_second_point_light_switches_the_pairs(page, materials_site):
    """Each material is given its pair and the pair for two point lights: it draws with
    the first, and once the page adds a PointLight, with the second (a new program), as
    render draws the scene file with both lights."""
    with three_page(page, materials_site, switch="1"):
        drawn = page.evaluate("() => shadergenPage.drawn")
        first = read_canvas(page)
        after = page.evaluate("() => shadergenPage.addLight()")
        second = read_canvas(page)
    assert all("positional1_" in name for name in drawn), drawn
    assert all("positional2_" in name for name in after), after
    mask = interior(TWO, SIZE)
    assert (interior(MATERIALS, SIZE) == mask).all()  # the same objects in the same places
    within_two_levels(first, MATERIALS)
    said = within_two_levels(second, TWO)
    print(f"three.js bridge, a second point light added at run time: {said}")
    assert not compare(second, reference(MATERIALS, SIZE), mask).passes  # the light shows


@pytest.mark.full  # 4 s more: the materials page with its lights left in world space
def test_three_materials_with_lights_left_in_world_space_fail(page, materials_site):
    result = compare(three_image(page, materials_site, sabotage="scene_space_lights"),
                     reference(MATERIALS, SIZE), interior(MATERIALS, SIZE))
    print(f"three.js bridge, three materials, lights in world space: {result}")
    assert not result.passes, str(result)

