"""A user's own module: a class and a snippet file outside the package."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

import shadergen as s
from shadergen.errors import UserError
from shadergen.params import Param


def _module(tmp_path: Path, name: str, glsl: str, **attrs):
    folder = tmp_path / name
    folder.mkdir()
    (folder / f"{name}.glsl").write_text(textwrap.dedent(glsl))
    base = attrs.pop("base", s.BrdfModule)
    return type(name.title(), (base,), {"snippet_dir": folder, "name": name,
                                        "title": name.title(), **attrs})


WRAP = """
    // Wrap lighting: light reaches past the terminator by `wrap`.
    float wrapDiffuse(vec3 N, vec3 L, float wrap)
    {
        return clamp((dot(N, L) + wrap) / (1.0 + wrap), 0.0, 1.0);
    }
"""

# a tangent-space term: needs the tangent attribute, which no built-in uses
ANISO = """
    // Anisotropic sheen along the tangent (Kajiya-Kay style).
    float kajiyaKay(vec3 N, vec3 T, vec3 L, vec3 H, float exponent)
    {
        float TdotH = dot(T, H);
        float sinTH = sqrt(max(1.0 - TdotH * TdotH, 0.0));
        return step(0.0, dot(N, L)) * pow(sinTH, max(exponent, MIN_EXPONENT));
    }
"""


def test_user_brdf_composes_without_touching_the_composer(tmp_path, gl):
    wrap = _module(tmp_path, "wrap", WRAP, role="diffuse", function="wrapDiffuse",
                   needs=frozenset({s.Need.N, s.Need.L}),
                   params=(Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),))
    registry = s.Registry()
    registry.register(wrap)
    for light_module in s.DEFAULT_REGISTRY.lights.values():
        registry.register(light_module, check_glsl=False)
    mat = s.material("wrap", registry=registry, diffuse_params={"wrap": 0.25})
    pair = s.compose(mat, {"directional": 1}, registry=registry)
    assert "// --- Wrap diffuse (wrap.glsl)" in pair.fragment
    # one light: main writes the BRDF itself, L standing for the light's direction
    assert "uKd * wrapDiffuse(N, uDirectionalDirection, uWrapWrap)" in pair.fragment
    assert mat.uniform_values()["uWrapWrap"] == 0.25
    program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
    assert "uWrapWrap" in program
    program.release()


def test_tangent_need_brings_the_tangent_attribute(tmp_path, gl):
    aniso = _module(tmp_path, "kajiya", ANISO, role="specular", function="kajiyaKay",
                    needs=frozenset({s.Need.N, s.Need.TANGENT, s.Need.L, s.Need.H}),
                    params=(Param("exponent", "float", 40.0, 0.0, 1e4, "sharpness"),))
    registry = s.Registry()
    registry.register(aniso)
    registry.register(s.DEFAULT_REGISTRY.lights["positional"], check_glsl=False)
    pair = s.compose(s.material(None, "kajiya", registry=registry), {"positional": 1},
                     registry=registry)
    assert [a.name for a in pair.attributes] == ["aPosition", "aNormal", "aTangent"]
    assert "vec3 T = safeNormalize(vTangent);" in pair.fragment
    program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
    assert {"aTangent", "aNormal", "uKajiyaExponent"} <= set(program)
    program.release()


def test_snippet_error_is_reported_at_the_snippets_own_line(tmp_path):
    broken = _module(tmp_path, "broken", """
        // line 2 of the file
        float broken(vec3 N, vec3 L)
        {
            return dot(N, L) + undefinedThing;
        }
    """, role="diffuse", function="broken", needs=frozenset({s.Need.N, s.Need.L}))
    with pytest.raises(UserError, match=r"broken\.glsl:5: 'undefinedThing' : undeclared"):
        s.Registry().register(broken)


def test_a_nul_byte_in_a_snippet_is_refused(tmp_path):
    """glslang stops reading at a NUL: the snippet check passed a snippet cut short,
    and its pairs then failed to link (a fragment shader without main)."""
    cut = _module(tmp_path, "cut", WRAP.replace("{", "{\0", 1), role="diffuse",
                  function="wrapDiffuse", needs=frozenset({s.Need.N, s.Need.L}),
                  params=(Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),))
    with pytest.raises(UserError, match=r"cut\.glsl:\d+: a NUL byte"):
        s.Registry().register(cut)


def test_a_shader_file_holding_a_nul_byte_fails_validation(tmp_path):
    """glslang judged only what came before the NUL, so a main() after it passed."""
    from shadergen.glslang import validate_files

    good = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"
    clean, cut = tmp_path / "clean.frag", tmp_path / "cut.frag"
    clean.write_text(good, encoding="utf-8")
    cut.write_text(good.replace("void main", "\0void main"), encoding="utf-8")
    results = validate_files([clean, cut])
    assert [r.ok for r in results] == [True, False]
    assert "a NUL byte at byte" in results[1].messages


def test_declared_function_must_exist(tmp_path):
    wrong = _module(tmp_path, "wrongname", WRAP, role="diffuse", function="notThere",
                    needs=frozenset({s.Need.N, s.Need.L}))
    with pytest.raises(UserError, match="does not define 'float notThere"):
        s.Registry().register(wrong)


@pytest.mark.parametrize("name", ["a; uniform float x", "main", "gl_Thing", "x__y", "9lives",
                                  "vec3", "with space"])
def test_names_that_become_glsl_identifiers_are_checked(tmp_path, name):
    module = type("Evil", (s.BrdfModule,), {
        "snippet_dir": tmp_path, "name": name, "title": "Evil", "role": "diffuse",
        "function": "evil", "needs": frozenset({s.Need.N, s.Need.L})})
    with pytest.raises(UserError, match="not a valid GLSL identifier"):
        s.Registry().register(module)


def test_missing_snippet_file(tmp_path):
    module = type("Ghost", (s.BrdfModule,), {
        "snippet_dir": tmp_path, "name": "ghost", "title": "Ghost", "role": "diffuse",
        "function": "ghost", "needs": frozenset({s.Need.N, s.Need.L})})
    with pytest.raises(UserError, match="no snippet file ghost.glsl"):
        s.Registry().register(module)


def test_accuracy_harness_names_a_user_module_without_reference(tmp_path):
    from shadergen.accuracy.budget import HIGHP
    from shadergen.accuracy.inputs import Group
    from shadergen.accuracy.reference import reference

    wrap = _module(tmp_path, "wrapref", WRAP.replace("wrapDiffuse", "wrapRef"), role="diffuse",
                   function="wrapRef", needs=frozenset({s.Need.N, s.Need.L}),
                   params=(Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),))
    registry = s.Registry()
    registry.register(wrap)
    for light_module in s.DEFAULT_REGISTRY.lights.values():
        registry.register(light_module, check_glsl=False)
    group = Group([[0, 0, -3]], [[0, 0, 1]], s.material("wrapref", registry=registry),
                  (s.light("directional"),))
    with pytest.raises(UserError, match="'wrapref' has no float64 `reference`"):
        reference(group, HIGHP)


# a term with a light-independent part, declared as a view function
SHEEN = """
    // Sheen at grazing view: (1 - N.V)^k, lit by N.L.
    struct SheenView
    {
        float rim; // (1 - N.V)^k, the same for every light
    };

    SheenView sheenView(vec3 N, vec3 V, float k)
    {
        return SheenView(pow(1.0 - clamp(dot(N, V), 0.0, 1.0), max(k, MIN_EXPONENT)));
    }

    float sheen(vec3 N, vec3 L, vec3 V, SheenView view, float strength)
    {
        return strength * view.rim * clamp(dot(N, L), 0.0, 1.0);
    }
"""
SHEEN_ATTRS = dict(role="specular", function="sheen", view_function="sheenView",
                   view_type="SheenView", view_params=("k",),
                   needs=frozenset({s.Need.N, s.Need.L, s.Need.V}),
                   params=(Param("k", "float", 4.0, 0.0, 64.0, "rim exponent"),
                           Param("strength", "float", 1.0, 0.0, 10.0, "rim strength")))


def test_view_function_is_hoisted_out_of_a_light_loop(tmp_path, gl):
    registry = s.Registry()
    registry.register(_module(tmp_path, "sheen", SHEEN, **SHEEN_ATTRS))
    registry.register(s.DEFAULT_REGISTRY.lights["positional"], check_glsl=False)
    mat = s.material(None, "sheen", registry=registry)
    unrolled = s.compose(mat, {"positional": 2}, registry=registry)
    looped = s.compose(mat, {"positional": 2}, registry=registry, light_loops=True)
    # unrolled: shade() calls the view function, the compiler merges the two lights' calls
    assert "uKs * sheen(N, L, V, sheenView(N, V, uSheenK), uSheenStrength)" in unrolled.fragment
    # loop: main computes it once, before the loop, and shade() takes it
    main = looped.fragment[looped.fragment.index("void main()"):]
    assert main.index("SheenView viewSheen = sheenView(N, V, uSheenK);") < main.index("for (")
    assert "sheen(N, L, V, viewSheen, uSheenStrength)" in looped.fragment
    for pair in (unrolled, looped):
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        assert {"uSheenK", "uSheenStrength"} <= set(program)
        program.release()


def test_view_function_needs_n_and_v_and_its_own_params(tmp_path):
    bad_needs = _module(tmp_path, "sheen", SHEEN, **{**SHEEN_ATTRS,
                        "needs": frozenset({s.Need.N, s.Need.L})})
    with pytest.raises(UserError, match="view_function 'sheenView' takes N and V, but needs "
                                        "lacks V"):
        s.Registry().register(bad_needs)
    bad_param = _module(tmp_path, "sheen2", SHEEN.replace("sheen", "sheen2"),
                        **{**SHEEN_ATTRS, "function": "sheen2", "view_function": "sheen2View",
                           "view_params": ("q",)})
    with pytest.raises(UserError, match="view_params names unknown param 'q'"):
        s.Registry().register(bad_param)


def test_view_function_must_be_defined_by_the_snippet(tmp_path):
    missing = _module(tmp_path, "sheen", SHEEN.replace("SheenView sheenView(", "SheenView other("),
                      **SHEEN_ATTRS)
    with pytest.raises(UserError, match="does not define 'SheenView sheenView"):
        s.Registry().register(missing)


def test_same_named_modules_of_two_registries_get_two_keys(tmp_path, gl):
    """The structure names a module; the key must also tell two registries' modules of
    that name apart, or the runtime would draw one with the other's program."""
    from shadergen.runtime.resources import Resources

    pairs = []
    for folder, glsl in (("a", WRAP), ("b", WRAP.replace("(1.0 + wrap)", "(2.0 + wrap)")),
                         ("c", WRAP)):
        (tmp_path / folder).mkdir()
        wrap = _module(tmp_path / folder, "wrap", glsl, role="diffuse", function="wrapDiffuse",
                       needs=frozenset({s.Need.N, s.Need.L}),
                       params=(Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),))
        registry = s.Registry()
        registry.register(wrap, check_glsl=False)
        registry.register(s.DEFAULT_REGISTRY.lights["directional"], check_glsl=False)
        pairs.append(s.compose(s.material("wrap", registry=registry), {"directional": 1},
                               registry=registry))
    a, b, c = pairs
    assert a.fragment != b.fragment and a.key != b.key
    # the digest is of the class's name and files, not of the object: equal modules agree
    assert a.key == c.key and a.fragment.replace(a.key, "") == c.fragment.replace(c.key, "")
    resources = Resources(gl)
    try:
        assert resources.program(a) is not resources.program(b)
        assert resources.compilations == 2
    finally:
        resources.release()
    # the built-ins alone keep their keys, in any registry
    builtin = s.Registry()
    builtin.register(s.DEFAULT_REGISTRY.diffuse["lambert"], check_glsl=False)
    builtin.register(s.DEFAULT_REGISTRY.lights["directional"], check_glsl=False)
    assert (s.compose(s.material("lambert", registry=builtin), {"directional": 1},
                      registry=builtin).key
            == s.compose(s.material("lambert"), {"directional": 1}).key)


def test_registration_runs_the_validation_layer_s_check(tmp_path, monkeypatch):
    """The registry imports neither glslang nor the composer: the GLSL check that
    Registry.register runs (snippets alone, then one composed pair) is the one
    shadergen.module_check installs; without it a checked registration is refused
    rather than silently unchecked."""
    from shadergen import module_check, registry

    assert registry.GLSL_CHECK == [module_check.check_glsl]
    seen = []
    monkeypatch.setattr(registry, "GLSL_CHECK", [seen.append])
    wrap = _module(tmp_path, "wrap", WRAP, role="diffuse", function="wrapDiffuse",
                   needs=frozenset({s.Need.N, s.Need.L}),
                   params=(Param("wrap", "float", 0.5, 0.0, 1.0, "wrap"),))
    s.Registry().register(wrap)
    assert seen == [wrap]
    s.Registry().register(wrap, check_glsl=False)
    assert seen == [wrap]
    monkeypatch.setattr(registry, "GLSL_CHECK", [])
    with pytest.raises(RuntimeError, match="no GLSL check is installed"):
        s.Registry().register(wrap)


def test_need_T_is_the_tangent_and_a_wrong_name_lists_the_members():
    """The docs' arguments are N, T, L, V, H; the member was Need.TANGENT alone, and
    Need.T a bare AttributeError: T."""
    assert s.Need.T is s.Need.TANGENT and s.Need.P is s.Need.POSITION
    assert list(s.Need) == [s.Need.N, s.Need.L, s.Need.V, s.Need.H, s.Need.POSITION,
                            s.Need.TEXCOORD, s.Need.TANGENT]  # aliases are no new members
    with pytest.raises(AttributeError, match=r"Need has no member 'TEX'; the members are "
                       r"Need\.N, Need\.L, .*Need\.TANGENT, Need\.T, Need\.P"):
        s.Need.TEX  # noqa: B018


def test_a_module_that_needs_need_T_composes_with_the_tangent(tmp_path):
    module = _module(tmp_path, "aniso", """
        float aniso(vec3 N, vec3 T, vec3 L)
        {
            return saturate(dot(N, L)) * (0.5 + 0.5 * dot(T, L));
        }
    """, role="diffuse", function="aniso", needs=frozenset({s.Need.N, s.Need.T, s.Need.L}))
    reg = s.DEFAULT_REGISTRY.copy()
    reg.register(module)
    pair = s.compose(s.material("aniso", registry=reg), [s.light("directional", registry=reg)])
    assert "aTangent" in [a.name for a in pair.attributes]


def test_the_snippet_is_found_from_name_and_the_error_says_so(tmp_path):
    """Renaming a module to lambert looks for lambert.glsl: the error says which file,
    why, and the stem that reads the file that is there."""
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "wrap.glsl").write_text(textwrap.dedent(WRAP))
    (folder / "wrap.py").write_text(textwrap.dedent('''
        from shadergen import BrdfModule, Need, Param, register

        @register
        class Wrap(BrdfModule):
            name = "lambert"; title = "Wrap"; role = "diffuse"; function = "wrapDiffuse"
            needs = frozenset({Need.N, Need.L})
            params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)
    '''))
    with pytest.raises(UserError, match=r"no snippet file lambert\.glsl in .*mine \(a snippet "
                       r"is named after the module's name = 'lambert', or its stem, not after "
                       r"the Python file; wrap\.glsl is there: declare stem = 'wrap'\)"):
        s.load_modules(folder / "wrap.py", s.DEFAULT_REGISTRY.copy())
    text = (folder / "wrap.py").read_text().replace('name = "lambert";',
                                                    'name = "lambert"; stem = "wrap";')
    (folder / "wrap.py").write_text(text)
    reg = s.DEFAULT_REGISTRY.copy()
    s.load_modules(folder / "wrap.py", reg)
    assert reg.diffuse["lambert"].function == "wrapDiffuse"


def test_help_shows_the_default_registry_by_name_not_its_whole_repr():
    import pydoc

    for obj in (s.material, s.LightSet, s.light):
        text = pydoc.render_doc(obj, renderer=pydoc.plaintext)
        assert "registry: 'Registry' = DEFAULT_REGISTRY" in text, text[:400]
        assert "<class 'shadergen" not in text  # the dataclass's repr named every module
    assert repr(s.Registry()) == "Registry(lights=0, diffuse=0, specular=0, quantizers=0)"


def test_a_light_set_iterates_over_its_lights():
    lights = s.LightSet((s.light("ambient"), s.light("spot"), s.light("directional")))
    assert [light.kind for light in lights] == ["ambient", "spot", "directional"]
    assert list(lights) == list(lights.lights)
    assert s.compose(s.material(), list(lights)).key == s.compose(s.material(), lights).key


def test_every_field_of_the_precision_object_is_documented():
    """error_budget's p (shadergen/precision.py) was documented nowhere."""
    from dataclasses import fields

    from shadergen.precision import Precision

    guide = (Path(__file__).resolve().parents[1] / "docs" / "modules.md").read_text()
    for name in [f.name for f in fields(Precision)] + ["vector", "pow_rel"]:
        assert f"| `p.{name}" in guide, name


def test_an_undeclared_vector_says_which_need_brings_it(tmp_path):
    """glslang's "'V' : undeclared identifier" alone left a newcomer guessing: the message
    says to declare Need.V (and the parameter order); a name that is no vector gets none."""
    uses_v = _module(tmp_path, "usesv", """
        float usesv(vec3 N, vec3 L)
        {
            return max(dot(N, L), 0.0) * max(dot(N, V), 0.0);
        }
    """, role="diffuse", function="usesv", needs=frozenset({s.Need.N, s.Need.L}))
    with pytest.raises(UserError, match=r"usesv\.glsl:4: 'V' : undeclared identifier: V is a "
                       r"parameter the module gets by declaring Need\.V in needs \(then "
                       r"usesv\(\) takes it, in the order N, T, L, V, H\)"):
        s.Registry().register(uses_v)
    other = _module(tmp_path, "usesq", """
        float usesq(vec3 N, vec3 L)
        {
            return dot(N, L) + Q;
        }
    """, role="diffuse", function="usesq", needs=frozenset({s.Need.N, s.Need.L}))
    with pytest.raises(UserError) as info:
        s.Registry().register(other)
    assert str(info.value).endswith("'Q' : undeclared identifier")


def test_a_brdf_with_a_derived_uniform_gets_it_by_name(tmp_path, gl):
    """A BRDF's Derived uniform was passed to its function as u<Prefix> (the derived
    uniform has no parameter name), which no pair declares: the call names the uniform
    the pair declares, and the pair draws."""
    from shadergen.params import Derived

    mod = _module(tmp_path, "wrapd", """
        float wrapd(vec3 N, vec3 L, float wrap, float scale)
        {
            return max((dot(N, L) + wrap) * scale, 0.0);
        }
    """, role="diffuse", function="wrapd", needs=frozenset({s.Need.N, s.Need.L}),
        params=(Param("wrap", "float", 0.5, 0.0, 1.0, "wrap"),),
        derived=(Derived("scale", "float", "1 / (1 + wrap)", ("wrap",), ("1 / (1 + wrap)",)),))
    registry = s.DEFAULT_REGISTRY.copy()
    registry.register(mod)
    pair = s.compose(s.material("wrapd", registry=registry), {"directional": 1})
    assert "uniform float uWrapdScale;" in pair.fragment
    assert "uWrapdWrap, uWrapdScale)" in pair.fragment
    gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
