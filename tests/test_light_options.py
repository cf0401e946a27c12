"""Light options like BRDF options: an area light is one kind per shape (sphere, rect,
tube) with an ``approximation`` option. Each choice but the default is a form of the
kind, named by its spelling (``sphere_karis``), which every entry point accepts: the
registry resolves it (Registry.light), and the Python API, scene files and the CLI's
counts go through it. The option picks the snippets, walks the variant matrix as a
BRDF's variants do, and is in the manifest."""

from __future__ import annotations

import itertools
import json
from importlib import resources

import fastjsonschema
import pytest

import shadergen as s
from shadergen import matrix
from shadergen.compose import compose
from shadergen.lights.rect import RECT_LIGHTS
from shadergen.lights.sphere import SPHERE_LIGHTS
from shadergen.lights.tube import TUBE_LIGHTS
from shadergen.modules import Call, LightModule, spelling
from shadergen.registry import DEFAULT_REGISTRY as R
from shadergen.registry import Registry
from shadergen.scene_file import parse

SHAPES = {"sphere": SPHERE_LIGHTS, "rect": RECT_LIGHTS, "tube": TUBE_LIGHTS}
#: today's spellings, as examples, scene files and docs write them
OLD = ["sphere", "sphere_karis", "sphere_quad4", "sphere_quad16", "sphere_quad64", "rect",
       "rect_karis", "rect_quad4", "rect_quad16", "tube", "tube_karis", "tube_quad4",
       "tube_quad16"]


def test_the_area_lights_are_three_kinds_with_an_approximation_option():
    area = [k for k, m in R.lights.items() if getattr(m, "area_shape", "")]
    assert area == ["sphere", "rect", "tube"]
    for kind in area:
        module = R.lights[kind]
        assert list(module.options) == ["approximation"]
        assert module.chosen_options() == module.resolve_options(None)
        # the forms are the other choices, one each, in the option's order
        forms = [f for f in R.forms.values() if f.kind == kind]
        assert [dict(f.chosen_options())["approximation"] for f in forms] == \
            list(module.options["approximation"][1:])
        assert [kind, *(f.name for f in forms)] == [m.name for m in SHAPES[kind]]


@pytest.mark.parametrize("name", OLD)
def test_every_old_kind_name_spells_a_kind_and_its_approximation(name):
    module = R.light(name)
    kind = R.lights[module.kind_name()]
    assert name.startswith(kind.name)
    # the name is the spelling of its kind and options, and the options find it again
    assert spelling(kind.name, module.chosen_options(), kind.chosen_options()) == name
    assert R.light(kind.name, dict(module.chosen_options())) is module
    # the Python API: the spelling or the kind with the option, the same light and pair
    option = dict(module.chosen_options())["approximation"]
    a, b = s.light(name), s.light(kind.name, approximation=option)
    assert a == b and a.kind == name and a.options == (("approximation", option),)
    mat = s.material("lambert", "cook_torrance")
    assert compose(mat, [a]).key == compose(mat, [b]).key == compose(mat, {name: 1}).key


def test_options_over_a_spelling_and_the_refusals():
    assert R.light("sphere_karis", {"approximation": "quad4"}).name == "sphere_quad4"
    assert R.light("rect_quad16", {"approximation": "horizon"}).name == "rect"
    with pytest.raises(s.UserError, match="unknown sphere approximation 'nope'"):
        s.light("sphere", approximation="nope")
    with pytest.raises(s.UserError, match="must be one of"):
        s.light("tube", approximation=4)
    with pytest.raises(s.UserError, match="unknown spot parameter 'approximation'"):
        s.light("spot", approximation="karis")
    with pytest.raises(s.UserError, match="unknown light 'sphere_kariz'.*sphere_karis"):
        R.light("sphere_kariz")


def test_a_scene_file_writes_the_old_name_or_the_kind_and_its_approximation():
    def scene(light: dict) -> s.LightSet:
        data = {"lights": [light], "objects": [{"material": {"diffuse": "lambert"}}]}
        return parse(data).lights

    old = scene({"kind": "rect_karis", "position": [0, 2, 2]})
    new = scene({"kind": "rect", "approximation": "karis", "position": [0, 2, 2]})
    assert old == new and old.counts == (("rect_karis", 1),)


def test_the_option_picks_the_snippets():
    """As a BRDF's variant picks its file: the kind's snippets for an approximation are
    those of the form of that approximation (and so every set snippet_check compiles)."""
    for kind, lights in SHAPES.items():
        module = R.lights[kind]
        for form in lights:
            assert module.snippet_stems(form.chosen_options()) == form.snippet_stems(())
        stems = {tuple(module.snippet_stems(((("approximation", o),))))
                 for o in module.options["approximation"]}
        assert len(stems) == len(lights)


def test_the_matrix_walks_the_approximations_as_brdf_variants():
    """with_variants: every approximation (each a light of its own, alone and with one of
    every other kind); without: the default one, as term_choices walks a BRDF."""
    def extended(subsets):
        return [ls[0][0] for ls in subsets
                if len(ls) == 1 and getattr(R.light(ls[0][0]), "area_shape", "")]

    every = matrix.light_subsets(R, (1,))
    default = matrix.light_subsets(R, (1,), with_variants=False)
    assert extended(every) == [k for k in R.light_forms() if k in OLD]
    assert extended(default) == ["sphere", "rect", "tube"]
    options = sum(len(list(itertools.product(*R.lights[k].options.values())))
                  for k in ("sphere", "rect", "tube"))
    # each extended light comes alone and with one of every other kind
    assert len(every) - len(default) == 2 * (options - 3)
    assert matrix.light_choices(R) == list(R.light_forms())
    assert matrix.light_choices(R, False) == list(R.lights)


def test_the_manifest_tells_the_approximation():
    pair = compose(s.material("lambert", "cook_torrance"),
                   {"sphere_quad16": 1, "rect": 2, "spot": 1})
    kinds = pair.manifest["light_kinds"]
    assert list(kinds) == list(pair.manifest["lights"])
    assert kinds["sphere_quad16"] == {"kind": "sphere", "options": {"approximation": "quad16"},
                                      "default_options": {"approximation": "horizon"}}
    assert kinds["rect"]["options"] == {"approximation": "horizon"}
    assert kinds["spot"] == {"kind": "spot", "options": {}, "default_options": {}}
    schema = json.loads(resources.files("shadergen").joinpath("manifest.schema.json")
                        .read_text(encoding="utf-8"))
    validate = fastjsonschema.compile(schema)
    validate(json.loads(pair.manifest_json()))
    for broken in ({k: v for k, v in pair.manifest.items() if k != "light_kinds"},
                   {**pair.manifest, "light_kinds": {"rect": {"kind": "rect"}}}):
        with pytest.raises(fastjsonschema.JsonSchemaException):
            validate(json.loads(json.dumps(broken)))


def test_list_shows_the_approximation_as_a_variant(capsys):
    from shadergen.cli import main

    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert "variant approximation: horizon | karis | quad4 | quad16 | quad64 " \
           "(default horizon)" in out
    assert "  sphere_karis " not in out  # a form is an option of its kind, not a kind


def _form(**body: object) -> type[LightModule]:
    base = R.lights["sphere"]
    attrs = {"name": "sphere_karis", "kind": "sphere",
             "form_options": (("approximation", "karis"),),
             "to_light": Call("sphereL", "P", "position"), "__module__": base.__module__}
    return type("Form", (base,), {**attrs, **body})


def test_a_form_is_named_by_its_spelling():
    registry = Registry()
    registry.register(R.lights["sphere"], check_glsl=False)
    registry.register(_form(), check_glsl=False)
    assert registry.light("sphere", {"approximation": "karis"}).name == "sphere_karis"
    with pytest.raises(s.UserError, match="is named 'sphere_karis', not 'sphere_close'"):
        registry.register(_form(name="sphere_close"), check_glsl=False)
    with pytest.raises(s.UserError, match="are the defaults of sphere"):
        registry.register(_form(name="sphere_horizon",
                                form_options=(("approximation", "horizon"),)),
                          check_glsl=False)
    with pytest.raises(s.UserError, match="unknown sphere_karis approximation 'fast'"):
        registry.register(_form(form_options=(("approximation", "fast"),)), check_glsl=False)
    with pytest.raises(s.UserError, match="form_options without kind"):
        registry.register(_form(kind=""), check_glsl=False)
    # a form the registry lacks is refused by name
    with pytest.raises(s.UserError, match="has no form approximation=quad4"):
        registry.light("sphere", {"approximation": "quad4"})


def test_light_order_puts_a_kinds_forms_after_it():
    order = sorted(OLD + ["spot", "ambient"], key=R.light_order)
    assert order == ["ambient", "spot", *OLD]
    assert s.LightSet((s.light("tube"), s.light("sphere_quad4"), s.light("sphere"))).counts \
        == (("sphere", 1), ("sphere_quad4", 1), ("tube", 1))
