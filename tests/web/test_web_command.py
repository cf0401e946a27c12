"""``shadergen web`` without a browser: the files, the scene as JSON, the output folder
written whole or not at all, and bad input in one line with exit status 2."""

from __future__ import annotations

import base64
import io
import json
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from shadergen.cli import main
from shadergen.compose import compose
from shadergen.files import TEMP_PREFIX
from shadergen.runtime.transforms import model_matrix
from shadergen.web import HERE, runtime_source
from shadergen.web.page import GENERATOR, fill, index_html

from .helpers import SCENES, description, has_several_of_a_kind, write_page


def read_data(folder: Path) -> dict:
    text = (folder / "data.js").read_text(encoding="utf-8")
    prefix = text[:text.index("globalThis.SHADERGEN_DATA = ")] + "globalThis.SHADERGEN_DATA = "
    return json.loads(text[len(prefix):].rstrip().rstrip(";"))


def one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("shadergen web: error: "), err
    return err[0]


def test_the_files_of_a_page(tmp_path, capsys):
    out = write_page("textured", tmp_path / "page")
    assert capsys.readouterr().out.strip() == str(out / "index.html")
    names = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()}
    d = description("textured")
    pairs = {compose(o.material, d.lights, "es300").name for o in d.objects}
    assert names == {"index.html", "data.js", "scene.json", "shadergen.js",
                     "meshes/mesh0.bin", "meshes/mesh1.bin", "textures/texture0.png",
                     *(f"pairs/{n}.{ext}" for n in pairs for ext in ("vert", "frag", "json"))}
    index = (out / "index.html").read_text(encoding="utf-8")
    assert GENERATOR in index and runtime_source() in index  # the runtime, inlined
    assert '<script src="data.js"></script>' in index
    assert (out / "shadergen.js").read_text(encoding="utf-8") == runtime_source()
    for name in pairs:
        pair = next(compose(o.material, d.lights, "es300") for o in d.objects
                    if compose(o.material, d.lights, "es300").name == name)
        assert (out / "pairs" / f"{name}.vert").read_text() == pair.vertex
        assert (out / "pairs" / f"{name}.frag").read_text() == pair.fragment
        manifest = json.loads((out / "pairs" / f"{name}.json").read_text())
        assert manifest == json.loads(json.dumps(pair.manifest))
        assert manifest["manifest_version"] == 2


def test_scene_json_holds_scene_space_values_and_the_mesh_layout(tmp_path):
    out = write_page("vertex_colors", tmp_path / "page", "es100", loops=True)
    scene = json.loads((out / "scene.json").read_text())
    d = description("vertex_colors")
    assert scene["target"] == "es100" and scene["light_loops"] is True
    assert scene["camera"]["position"] == list(d.camera.position)
    assert [(lt["kind"], lt["params"]) for lt in scene["lights"]] == [
        (lt.kind, json.loads(json.dumps(dict(lt.params)))) for lt in d.lights.lights]
    for obj, src in zip(scene["objects"], d.objects):
        m = model_matrix(src.translate, src.rotate, src.scale)
        assert np.array_equal(np.array(obj["matM"]).reshape(4, 4).T, m)  # column-major
        assert obj["material"]["kd_source"] == "vertex"
        assert obj["material"]["diffuse"]["params"] == json.loads(json.dumps(
            dict(src.material.diffuse.params)))
    (mesh_id, layout), = scene["meshes"].items()  # both objects share the file's mesh
    assert layout["name"] == "meshes/ball.ply"
    # only the streams the programs read: no texcoords, no tangents
    assert set(layout["streams"]) == {"positions", "normals", "colors"}
    blob = (out / layout["file"]).read_bytes()
    assert base64.b64decode(read_data(out)["meshes"][mesh_id]) == blob
    n, t = layout["vertices"], layout["triangles"]
    assert len(blob) == 4 * (n * 9 + t * 3)
    colors = np.frombuffer(blob, "<f4", n * 3, layout["streams"]["colors"]["offset"])
    from shadergen.runtime.loading import mesh_from_name

    mesh = mesh_from_name("meshes/ball.ply", d.folder)
    assert np.array_equal(colors.reshape(n, 3), mesh.colors)  # linear, as render reads them
    indices = np.frombuffer(blob, "<u4", t * 3, layout["indices"]["offset"])
    assert np.array_equal(indices.reshape(t, 3), mesh.indices)


def test_a_texture_is_the_png_of_the_pixels_render_reads(tmp_path):
    out = write_page("textured", tmp_path / "page")
    png = (out / "textures" / "texture0.png").read_bytes()
    assert read_data(out)["textures"] == ["data:image/png;base64," + base64.b64encode(png).decode()]
    with Image.open(io.BytesIO(png)) as a, \
            Image.open(SCENES["textured"].parent / "textures" / "waves.png") as b:
        assert "icc_profile" not in a.info and "gamma" not in a.info
        assert np.array_equal(np.asarray(a), np.asarray(b.convert("RGBA")))


@pytest.mark.parametrize("name", [n for n in SCENES if not has_several_of_a_kind(n)])
def test_light_loops_change_nothing_with_one_light_per_kind(tmp_path, name):
    """The pixel tests draw --light-loops only where it changes the pairs."""
    a = write_page(name, tmp_path / "a", "es100")
    b = write_page(name, tmp_path / "b", "es100", loops=True)
    files = sorted(p.relative_to(a) for p in (a / "pairs").iterdir())
    assert files == sorted(p.relative_to(b) for p in (b / "pairs").iterdir())
    assert all((a / f).read_bytes() == (b / f).read_bytes() for f in files)


def test_default_folder_and_replacing_an_earlier_page(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["web", str(SCENES["spots"])]) == 0
    assert capsys.readouterr().out.strip() == str(Path("spots-web") / "index.html")
    page = tmp_path / "spots-web"
    (page / "pairs" / "stale.frag").write_text("from a page of another scene")
    assert main(["web", str(SCENES["spots"]), "--target", "es100"]) == 0
    assert not (page / "pairs" / "stale.frag").exists()  # replaced whole
    assert json.loads((page / "scene.json").read_text())["target"] == "es100"
    assert [p.name for p in tmp_path.iterdir()] == ["spots-web"]  # no temporary left


def test_files_a_page_did_not_write_are_not_deleted_with_it(tmp_path, capsys):
    """A hostile-input find: replacing an earlier page deleted a user's notes.txt and
    folder in it. Only what a page writes may be replaced; anything else is refused."""
    page = tmp_path / "page"
    assert main(["web", str(SCENES["spots"]), "-o", str(page)]) == 0
    capsys.readouterr()
    before = sorted(p.relative_to(page) for p in page.rglob("*"))
    (page / "notes.txt").write_text("keep me")
    (page / "mine").mkdir()
    (page / "meshes" / "mine.obj").write_text("v 0 0 0\n")
    assert main(["web", str(SCENES["spots"]), "-o", str(page)]) == 2
    line = one_error_line(capsys)
    assert "files it did not write (meshes/mine.obj, mine/, notes.txt)" in line
    after = sorted(p.relative_to(page) for p in page.rglob("*"))
    assert after == sorted(before + [Path("notes.txt"), Path("mine"), Path("meshes/mine.obj")])


def test_a_folder_of_other_files_is_refused_and_left_alone(tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    assert main(["web", "-o", str(mine)]) == 2
    assert "holds other files" in one_error_line(capsys)
    assert [p.name for p in mine.iterdir()] == ["notes.txt"]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["web", str(SCENES["spots"]), "-o", str(empty)]) == 0
    assert (empty / "index.html").is_file()


@pytest.mark.parametrize("args,expect", [
    (["--target", "glsl330"], "--target glsl330: a browser runs es300 (WebGL2), es100 (WebGL1) pairs"),
    (["--target", "es200"], "unknown target 'es200' (did you mean 'es300'?)"),
    (["--precision", "lowp"], "unknown precision 'lowp'"),
    (["missing.toml"], "scene file not found: missing.toml"),
], ids=["desktop target", "unknown target", "unknown precision", "missing scene"])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, expect):
    out = tmp_path / "out"
    assert main(["web", *args, "-o", str(out)]) == 2
    assert expect in one_error_line(capsys)
    assert not out.exists()


def test_output_that_is_a_file_or_in_a_missing_folder(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["web", "-o", str(f)]) == 2
    assert "is a file: give a folder" in one_error_line(capsys)
    assert main(["web", "-o", str(tmp_path / "no" / "page")]) == 2
    assert "does not exist" in one_error_line(capsys)


def test_a_bad_scene_leaves_nothing(tmp_path, capsys):
    scene = tmp_path / "bad.toml"
    scene.write_text('[[lights]]\nkind = "directional"\n[[objects]]\nmesh = "nothere.obj"\n')
    out = tmp_path / "out"
    assert main(["web", str(scene), "-o", str(out)]) == 2
    assert "mesh file not found" in one_error_line(capsys)
    scene.write_text('[[lights]]\nkind = "directional"\n[[objects]]\n'
                     '[objects.material]\ntexture = "nothere.png"\n')
    assert main(["web", str(scene), "-o", str(out)]) == 2
    assert "texture not found" in one_error_line(capsys)
    scene.write_text('[[lights]]\nkind = "directional"\n')
    assert main(["web", str(scene), "-o", str(out)]) == 2
    assert "no [[objects]]" in one_error_line(capsys)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]


def test_interrupted_while_writing_leaves_the_earlier_page(tmp_path, monkeypatch):
    out = write_page("spots", tmp_path / "page")
    before = (out / "data.js").read_bytes()
    written = []
    real = Path.write_bytes

    def flaky(self, data):
        written.append(self)
        if len(written) == 3:
            raise KeyboardInterrupt
        return real(self, data)

    monkeypatch.setattr(Path, "write_bytes", flaky)
    # Ctrl-C: the CLI's one line and exit status 130
    assert main(["web", str(SCENES["spots"]), "-o", str(out), "--target", "es100"]) == 130
    monkeypatch.undo()
    assert (out / "data.js").read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["page"]
    assert not any(p.name.startswith(TEMP_PREFIX) for p in tmp_path.iterdir())


def test_files_get_the_usual_modes(tmp_path):
    umask = os.umask(0o022)
    try:
        out = write_page("spots", tmp_path / "page")
    finally:
        os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o755
    assert (out / "pairs").stat().st_mode & 0o777 == 0o755
    assert (out / "index.html").stat().st_mode & 0o777 == 0o644


def test_the_runtime_and_the_page_read_the_same_manifest_version():
    import re

    from shadergen.web.page import MANIFEST_VERSION

    found = re.search(r"export const MANIFEST_VERSION = (\d+);", runtime_source())
    assert found and int(found.group(1)) == MANIFEST_VERSION


def test_the_readme_section_and_its_picture():
    root = SCENES["textured"].parents[3]
    text = (root / "docs" / "web.md").read_text(encoding="utf-8")
    assert "# In the browser: `shadergen web`" in text
    assert "(web.png)" in text
    with Image.open(root / "docs" / "web.png") as img:
        assert img.size == (640, 800)


def test_the_placeholders_are_filled_in_one_pass():
    page = index_html("@APP@ and @RUNTIME@ & @TITLE@")
    assert "<title>@APP@ and @RUNTIME@ &amp; @TITLE@ - shadergen</title>" in page
    assert page.count(runtime_source()) == 1
    app = (HERE / "app.js").read_text(encoding="utf-8")
    assert page.count(app) == 1
    assert fill("@A@@B@", {"A": "@B@", "B": "@A@"}) == "@B@@A@"  # never rescanned
    with pytest.raises(AssertionError, match="@C@"):
        fill("@C@", {"A": ""})
