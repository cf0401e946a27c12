"""The three.js bridge (shadergen/web/three.js) in headless Chromium with npm's three.js
(pinned in tests/web/npm): a three.js scene lit by three.js lights, each object a
``threeMaterial`` of its pair, draws what ``shadergen render`` draws of the same scene
file, by the comparison of the page tests (interior pixels; helpers.compare). Lights left
in world space must fail it."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from shadergen.cli import main
from shadergen.web import runtime_files

from . import helpers
from .helpers import compare, interior, read_canvas, reference
from .serve import npm_package, serve


HERE = Path(__file__).resolve().parent
SCENE = "three"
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


@pytest.fixture(autouse=True)
def _scene(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(helpers.SCENES, SCENE, HERE / "scenes" / "three.toml")


def three_image(page, site: Path, **query: str):
    said: list[str] = []
    page.on("console", lambda m: said.append(f"{m.type}: {m.text}"))
    page.on("pageerror", lambda e: said.append(f"pageerror: {e}"))
    with serve(site) as url:
        page.goto(url + "index.html?" + "&".join(f"{k}={v}" for k, v in
                                                 {"size": f"{SIZE[0]}x{SIZE[1]}", **query}.items()))
        failed = page.evaluate("() => shadergenPage.ready.then(() => null, (e) => String(e && e.message || e))")
        assert failed is None and not [s for s in said if s.startswith("error")], (failed, said)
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
