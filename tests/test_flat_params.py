"""A material's values in one shape (issue 26): ``material(...)`` takes the models'
parameters flat, with the names a scene file's [objects.material] and ``--param`` use,
routed by the same function as the scene file; the nested ``diffuse_params=`` etc. stay."""

from __future__ import annotations

import itertools
import math
import re

import pytest

import shadergen as s
from shadergen.errors import MESSAGE_CHARS
from shadergen.material import COLOUR_PARAMS
from shadergen.params import Param
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.scene_file import material_from_table

ROLES = ("diffuse", "specular", "toon")


def _pairs():
    """Every built-in (diffuse, specular, toon) choice, None standing for no term; toon
    never steps a coloured term (it has no float S: material() refuses it)."""
    reg = DEFAULT_REGISTRY
    return [(d, sp, q) for d, sp, q in itertools.product(
                [None, *reg.diffuse], [None, *reg.specular], [False, *reg.quantizers])
            if not (q and sp is not None and reg.specular[sp].coloured())]


def _modules(diffuse, specular, toon):
    reg = DEFAULT_REGISTRY
    return {role: mod for role, mod in (
        ("diffuse", reg.diffuse[diffuse] if diffuse else None),
        ("specular", reg.specular[specular] if specular else None),
        ("toon", reg.quantizers[toon] if toon else None)) if mod is not None}


def _value(p: Param):
    """A value of ``p`` inside its range and unlike its default."""
    high = p.high if math.isfinite(p.high) else p.low + 10.0
    x = p.low + (high - p.low) * 0.3
    default = p.default if isinstance(p.default, float) else p.default[0]
    if x == default:
        x = p.low + (high - p.low) * 0.6
    return x if p.components == 1 else tuple([x] * p.components)


def _with_params():
    """The choices whose models declare a parameter (the others have nothing flat)."""
    return [c for c in _pairs() if any(m.params for m in _modules(*c).values())]


def _ids(choice):
    return "+".join(str(c) for c in choice if c)


def _make(diffuse, specular, toon, **kw):
    return s.material(diffuse, specular, toon=toon if toon != "toon" else True, **kw)


@pytest.mark.parametrize("choice", _with_params(), ids=_ids)
def test_flat_and_nested_give_the_same_uniforms(choice):
    modules = _modules(*choice)
    flat = {p.name: _value(p) for mod in modules.values() for p in mod.params}
    nested = {f"{role}_params": {p.name: _value(p) for p in mod.params}
              for role, mod in modules.items()}
    by_flat = _make(*choice, **flat)
    assert by_flat.uniform_values() == _make(*choice, **nested).uniform_values()
    # the values reached their uniforms (not the defaults)
    assert by_flat.uniform_values() != _make(*choice).uniform_values()
    # a scene file's flat table is routed the same way
    table = {"diffuse": choice[0] or "none", "specular": choice[1] or "none",
             "toon": bool(choice[2]), **flat}
    if choice[2] in (False, "toon"):
        assert material_from_table(table).uniform_values() == by_flat.uniform_values()
    # and Material.with_params takes the same names
    assert _make(*choice).with_params(**flat).uniform_values() == by_flat.uniform_values()


def _shape_parts(modules):
    return [f"{p.name} ({mod.name}: {p.meaning})" for mod in modules.values()
            for p in mod.params]


@pytest.mark.parametrize("choice", _pairs(), ids=_ids)
def test_an_unknown_flat_name_shows_the_shape(choice):
    modules = _modules(*choice)
    with pytest.raises(s.UserError) as info:
        _make(*choice, bogus_name=1.0)
    message = str(info.value)
    assert "no parameter 'bogus_name'" in message
    assert "\n" not in message and len(message) <= MESSAGE_CHARS
    shape = message.split("this material takes ", 1)[1]
    assert shape == ", ".join([", ".join(COLOUR_PARAMS) + " (colours)",
                               *_shape_parts(modules)])
    with pytest.raises(s.UserError) as again:
        _make(*choice).with_params(bogus_name=1.0)
    assert str(again.value).endswith(shape)


def test_the_issue_example_and_a_misspelling():
    mat = s.material("oren_nayar", "blinn_phong", sigma2=0.3, ns=20)
    assert mat.uniform_values()["uOrenNayarSigma2"] == 0.3
    assert mat.uniform_values()["uBlinnPhongNs"] == 20.0
    with pytest.raises(s.UserError, match=re.escape(
            "material('oren_nayar', 'blinn_phong'): no parameter 'sigma' (did you mean "
            "'sigma2'?); this material takes ka, kd, ks (colours), sigma2 (oren_nayar: ")):
        s.material("oren_nayar", "blinn_phong", sigma=0.3)
    with pytest.raises(s.UserError, match=r"no parameter 'ns' \(a parameter of .*blinn_phong"):
        s.material("lambert", ns=20)


@pytest.mark.parametrize("choice", _with_params(), ids=_ids)
def test_a_name_given_flat_and_nested_is_refused(choice):
    for role, mod in _modules(*choice).items():
        for p in mod.params:
            with pytest.raises(s.UserError) as info:
                _make(*choice, **{p.name: _value(p), f"{role}_params": {p.name: _value(p)}})
            message = str(info.value)
            assert f"'{p.name}' is given twice, as {p.name}= and in {role}_params" in message
            assert "this material takes ka, kd, ks (colours)" in message


def _clashing_registry(tmp_path):
    """A user diffuse declaring ``ns``, as blinn_phong does (no built-in pair clashes)."""
    (tmp_path / "shiny.glsl").write_text("float shiny(vec3 N, vec3 L, float ns) "
                                         "{ return max(dot(N, L), 0.0); }\n")
    module = type("Shiny", (s.BrdfModule,), {
        "snippet_dir": tmp_path, "name": "shiny", "title": "Shiny", "role": "diffuse",
        "function": "shiny", "needs": frozenset({s.Need.N, s.Need.L}),
        "params": (Param("ns", "float", 8.0, 0.0, 100.0, "a clashing exponent"),)})
    registry = DEFAULT_REGISTRY.copy()
    registry.register(module, check_glsl=False)
    return registry


def test_a_name_in_two_terms_is_refused_flat(tmp_path):
    for choice in _pairs():  # no built-in pair has one, so a user module makes it
        names = [p.name for mod in _modules(*choice).values() for p in mod.params]
        assert len(names) == len(set(names)), choice
    registry = _clashing_registry(tmp_path)
    with pytest.raises(s.UserError, match=re.escape(
            "material('shiny', 'blinn_phong'): 'ns' is a parameter of both shiny and "
            "blinn_phong") + ".*diffuse_params=.*specular_params="):
        s.material("shiny", "blinn_phong", ns=5, registry=registry)
    mat = s.material("shiny", "blinn_phong", registry=registry,
                     diffuse_params={"ns": 5}, specular_params={"ns": 50})
    values = mat.uniform_values()
    assert (values["uShinyNs"], values["uBlinnPhongNs"]) == (5.0, 50.0)
    with pytest.raises(s.UserError, match="'ns' is a parameter of both shiny and blinn_phong"):
        mat.with_params(ns=6)


def test_a_scene_gives_a_name_in_two_terms_to_one_by_its_table(tmp_path):
    """A scene file has no keyword arguments: a flat name that two chosen terms declare was
    given to the diffuse. It is refused, naming both tables; ``diffuse_params`` and
    ``specular_params`` (Python's words) give it to one term each."""
    registry = _clashing_registry(tmp_path)
    where = "scene.toml: objects[0].material"
    with pytest.raises(s.UserError) as info:
        material_from_table({"diffuse": "shiny", "specular": "blinn_phong", "ns": 5}, where,
                            registry)
    said = str(info.value)
    assert said.startswith(f"{where}: 'ns' is a parameter of both shiny and blinn_phong")
    assert "diffuse_params or specular_params" in said and "specular_params = { ns = ... }" in said
    mat = material_from_table({"diffuse": "shiny", "specular": "blinn_phong",
                               "diffuse_params": {"ns": 5}, "specular_params": {"ns": 50}},
                              where, registry)
    values = mat.uniform_values()
    assert (values["uShinyNs"], values["uBlinnPhongNs"]) == (5.0, 50.0)


@pytest.mark.parametrize("table, said", [
    ({"specular_params": {"ns": 5}}, "material.specular_params: no specular term is chosen"),
    ({"diffuse": "oren_nayar", "diffuse_params": 0.3},
     "material.diffuse_params = 0.3 must be a table of the diffuse term's (oren_nayar) values"),
    ({"diffuse": "oren_nayar", "diffuse_params": {"sigma": 0.3}},
     "material.diffuse_params.sigma: oren_nayar has no parameter 'sigma'; it takes sigma2"),
    ({"diffuse": "oren_nayar", "sigma2": 0.2, "diffuse_params": {"sigma2": 0.3}},
     "material: 'sigma2' is given twice, flat and in diffuse_params"),
    ({"diffuse": "oren_nayar", "diffuse_params": {"sigma2": 2.0}}, "sigma2 = 2 is outside"),
])
def test_a_role_table_is_checked(table, said):
    with pytest.raises(s.UserError) as info:
        material_from_table(table)
    assert said in str(info.value) and "\n" not in str(info.value)


def test_param_takes_a_role_table(tmp_path):
    """``--param specular_params.ns=50`` is a scene's ``specular_params = { ns = 50 }``."""
    import json

    from shadergen.cli import main

    assert main(["generate", "--specular", "blinn_phong", "--light", "directional",
                 "--param", "specular_params.ns=50", "-o", str(tmp_path)]) == 0
    manifest = json.loads(next(tmp_path.glob("*.json")).read_text())
    ns = next(u for u in manifest["uniforms"] if u["name"] == "uBlinnPhongNs")
    assert ns["value"] == 50.0


@pytest.mark.parametrize("value, said", [
    (float("nan"), "oren_nayar.sigma2 = nan must be finite"),
    (1e39, "oren_nayar.sigma2 = 1e+39 is outside [0, 1]"),
    ([0.1, 0.2], "oren_nayar.sigma2 = [0.1, 0.2] must be a number"),
])
def test_bad_flat_values_are_one_line(value, said):
    with pytest.raises(s.UserError) as info:
        s.material("oren_nayar", "blinn_phong", sigma2=value)
    assert said in str(info.value) and "\n" not in str(info.value)
