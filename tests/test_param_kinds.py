"""One table of parameter kinds (shadergen/params.py PARAM_KINDS): the manifest schema's
``feed.how`` enum and the browser runtime's kinds.js are generated from it and checked
current here; the declaration check, the composer's feeds and the Python runtime read it."""

from __future__ import annotations

import json
import re
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import shadergen as s
from shadergen.params import PARAM_KINDS, Param, feed_hows, kinds_js, schema_text
from shadergen.spaces import to_camera
from shadergen.web import HERE

ROOT = Path(__file__).resolve().parents[1]
REGENERATE = 'python -c "import shadergen.params as p; p.write_generated()"'


def _schema_text() -> str:
    return resources.files("shadergen").joinpath("manifest.schema.json").read_text("utf-8")


def test_the_schema_feed_how_enum_is_generated_from_the_table():
    text = _schema_text()
    assert schema_text(text) == text, f"manifest.schema.json is stale: run {REGENERATE}"
    enum = json.loads(text)["definitions"]["feed"]["properties"]["how"]["enum"]
    assert enum == feed_hows()
    assert {k.how for k in PARAM_KINDS.values()} <= set(enum)


def test_kinds_js_is_generated_from_the_table():
    assert (HERE / "kinds.js").read_text(encoding="utf-8") == kinds_js(), \
        f"shadergen/web/kinds.js is stale: run {REGENERATE}"


def test_a_changed_table_makes_both_checks_fail(monkeypatch):
    """The checks above compare: a kind added to the table (or a transform changed)
    makes the checked-in copies stale."""
    from shadergen import params

    text, js = _schema_text(), (HERE / "kinds.js").read_text(encoding="utf-8")
    extra = params.ParamKind("normal", "normal", "vec3", "scene", "direction", "a normal")
    monkeypatch.setitem(params.PARAM_KINDS, "normal", extra)
    assert schema_text(text) != text and kinds_js() != js
    monkeypatch.delitem(params.PARAM_KINDS, "normal")
    moved = params.ParamKind("colour", "colour", "vec3", "", "vector", "linear RGB")
    monkeypatch.setitem(params.PARAM_KINDS, "colour", moved)
    assert kinds_js() != js


def test_the_runtime_moves_each_kind_by_its_transform():
    view = np.eye(4)
    view[:3, :3] = [[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0]]  # a turn, scaled 2
    view[:3, 3] = [1.0, 2.0, 3.0]
    v = (1.0, 0.0, 0.0)
    want = {"point": (1.0, 4.0, 3.0), "direction": (0.0, 1.0, 0.0),
            "vector": (0.0, 2.0, 0.0), "": v}
    for name, kind in PARAM_KINDS.items():
        assert to_camera(name, view, v) == pytest.approx(want[kind.transform]), name
        assert (kind.space == "scene") == bool(kind.transform), name


def test_every_builtin_feed_and_camera_space_follows_the_table():
    mat = s.material("lambert", "blinn_phong")
    seen = set()
    for mod in s.DEFAULT_REGISTRY.modules():
        if not issubclass(mod, s.LightModule):
            continue
        pair = s.compose(mat, {mod.name: 1}, target="glsl330")
        by_name = {u["name"]: u for u in pair.manifest_for(mat)["uniforms"]}
        for p in mod.params:
            if p.uniform:
                u = by_name[mod.uniform_name(p.name)]
                assert u["feed"]["how"] == PARAM_KINDS[p.kind].how, (mod.name, p.name)
                assert (u.get("space") == "camera") == (PARAM_KINDS[p.kind].space == "scene")
                seen.add(p.kind)
    assert seen >= {"point", "direction", "vector", "colour"}


@pytest.mark.parametrize("kind", sorted(k for k in PARAM_KINDS if k))
def test_the_declaration_check_reads_the_table(tmp_path, kind):
    """Each kind registers with its GLSL type and is refused with another."""
    from shadergen import Call

    (tmp_path / "h.glsl").write_text("vec3 toL(vec3 P, vec3 pos) { return pos - P; }\n",
                                     encoding="utf-8")

    def light(extra):
        return type("H", (s.LightModule,), {
            "snippet_dir": tmp_path, "name": "h", "title": "H", "radiance": "color",
            "to_light": Call("toL", "P", "pos"),
            "params": (Param("pos", "vec3", (0.0, 1.0, 0.0), -1e30, 1e30, "p", kind="point"),
                       Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, 1.0, "c", kind="colour"),
                       extra)})

    glsl = PARAM_KINDS[kind].glsl_type
    s.Registry().register(light(Param("x", glsl, (0.5,) * 3, 0.0, 1.0, "x", kind=kind)),
                          check_glsl=False)
    with pytest.raises(s.UserError, match=f"param x of kind {kind} must be a {glsl}, not a "
                                          "float"):
        s.Registry().register(light(Param("x", "float", 0.5, 0.0, 1.0, "x", kind=kind)),
                              check_glsl=False)
    with pytest.raises(s.UserError, match="has kind 'normal'; choose from: point, direction, "
                                          "vector, colour"):
        s.Registry().register(light(Param("x", "vec3", (0.5,) * 3, 0.0, 1.0, "x",
                                          kind="normal")), check_glsl=False)


#: the kinds' names that, listed together, would be a second copy of the table
_NAMES = "|".join(k for k in PARAM_KINDS if k)
_LISTED = re.compile(rf'"(?:{_NAMES})"\s*,\s*"(?:{_NAMES})"')
_COMPARED = re.compile(rf'\bhow\s*===?\s*"(?:{"|".join(k.how for k in PARAM_KINDS.values())})"')


def _copies(paths, root=ROOT):
    return [f"{p.relative_to(root)}:{n}: {line.strip()}" for p in paths
            for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
            if _LISTED.search(line) or _COMPARED.search(line)]


def test_no_other_file_lists_the_kinds():
    """The table is the only list of the kinds: no Python module lists two of their names
    together (as ``("point", "direction", "vector")`` did in five places), and no runtime
    module compares a feed's ``how`` with a kind's (lights.js and mesh_material.js read
    PARAM_TRANSFORMS)."""
    package = ROOT / "shadergen"
    py = [p for d in (package, ROOT / "lights", ROOT / "materials") for p in d.rglob("*.py")
          if p.name != "params.py" or p.parent != package]
    js = [p for p in (package / "web").glob("*.js") if p.name != "kinds.js"]
    assert len(py) > 50 and len(js) > 8
    assert _copies(py + js) == []


def test_the_copy_check_finds_a_copy(tmp_path):
    planted = tmp_path / "planted.py"
    planted.write_text('moved = ("point", "direction", "vector")\n', encoding="utf-8")
    js = tmp_path / "planted.js"
    js.write_text('if (f.how === "vector") return v;\n', encoding="utf-8")
    assert len(_copies([planted, js], tmp_path)) == 2
