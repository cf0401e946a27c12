"""The names three.js and glTF users type (``point``, ``ggx``): accepted wherever a name is
read, each the same pair as its built-in's own name (issue 23: ``kind = "point"`` got
"did you mean 'spot'?")."""

from __future__ import annotations

import pytest

import shadergen
from shadergen import scene_file
from shadergen.cli import main
from shadergen.registry import ALIASES, DEFAULT_REGISTRY, Registry, aliases

LIGHTS = list(ALIASES["light"].items())
SPECULAR = list(ALIASES["specular"].items())


def test_the_aliases_are_the_ones_people_type():
    assert ALIASES["light"] == {"point": "positional"}
    assert ALIASES["specular"] == {"ggx": "cook_torrance"}


@pytest.mark.parametrize("alias, name", LIGHTS)
def test_a_light_alias_is_its_light_everywhere(alias, name, tmp_path, capsys):
    r = DEFAULT_REGISTRY
    assert r.light(alias) is r.light(name)
    assert shadergen.light(alias).kind == name
    mat = shadergen.material("lambert")
    by_alias = shadergen.compose(mat, {alias: 2})
    assert by_alias.key == shadergen.compose(mat, {name: 2}).key
    assert shadergen.compose(mat, {alias: 1, name: 1}).key == by_alias.key  # one count
    scene = scene_file.parse({"lights": [{"kind": alias}], "objects": [{}]})
    assert [light.kind for light in scene.lights.lights] == [name]
    assert main(["generate", "--light", f"{alias}=2", "-o", str(tmp_path)]) == 0
    assert f"{name}2" in capsys.readouterr().out


def test_point_with_a_range_is_the_bounded_point_light():
    """``kind = "point"`` with ``range`` is positional_windowed, as ``positional`` is."""
    scene = scene_file.parse({"lights": [{"kind": "point", "range": 4}], "objects": [{}]})
    assert scene.lights.lights[0].kind == "positional_windowed"


@pytest.mark.parametrize("alias, name", SPECULAR)
def test_a_specular_alias_is_its_brdf_everywhere(alias, name, tmp_path, capsys):
    assert DEFAULT_REGISTRY.brdf("specular", alias) is DEFAULT_REGISTRY.brdf("specular", name)
    assert shadergen.material("lambert", alias) == shadergen.material("lambert", name)
    scene = scene_file.parse({"lights": [{"kind": "spot"}],
                              "objects": [{"material": {"specular": alias}}]})
    assert scene.objects[0].material.specular.module.name == name
    assert main(["generate", "--specular", alias, "--light", "spot", "-o",
                 str(tmp_path)]) == 0
    assert f"+{name}__" in capsys.readouterr().out


def test_a_misspelt_alias_is_suggested():
    with pytest.raises(shadergen.UserError, match=r"'pointt' \(did you mean 'point'\?\)"):
        DEFAULT_REGISTRY.light("pointt")
    with pytest.raises(shadergen.UserError, match=r"'gxx' \(did you mean 'ggx'\?\)"):
        DEFAULT_REGISTRY.brdf("specular", "gxx")


def test_a_module_of_the_alias_name_wins():
    """A registry that holds a module named ``point`` means that module."""
    positional = DEFAULT_REGISTRY.light("positional")
    own = type("Point", (positional,), {"name": "point"})
    r = Registry(lights={"positional": positional, "point": own})
    assert r.light("point") is own
    assert aliases("light", r.lights) == {}
    bare = Registry(lights={"spot": DEFAULT_REGISTRY.light("spot")})
    with pytest.raises(shadergen.UserError, match="unknown light 'point'"):
        bare.light("point")  # the alias needs its light


def test_list_shows_every_alias(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    section = out.split("Aliases", 1)[1].split("\n\n", 1)[0]
    for table in ALIASES.values():
        for alias, name in table.items():
            assert f"{alias} " in section and f"= {name} " in section
