"""User module declarations that registered and then failed later (a TypeError in
generate, a numpy error in render, an IndexError in list): each is refused at
registration with one line naming the module and the attribute. And a Derived value
whose formula fails or gives a bad value is one line naming the light, not a
ZeroDivisionError from inside the composer."""

from __future__ import annotations

import pytest

import shadergen as s
from shadergen import Call, Derived, Need, Param
from shadergen.errors import UserError

WRAP = """float wrapDiffuse(vec3 N, vec3 L) { return clamp(dot(N, L), 0.0, 1.0); }
"""
NL = frozenset({Need.N, Need.L})


def _brdf(tmp_path, **attrs):
    (tmp_path / "wrap.glsl").write_text(WRAP, encoding="utf-8")
    base = {"snippet_dir": tmp_path, "name": "wrap", "title": "Wrap", "role": "diffuse",
            "function": "wrapDiffuse", "needs": NL}
    return type("Wrap", (s.BrdfModule,), {**base, **attrs})


def _light(tmp_path, **attrs):
    (tmp_path / "h.glsl").write_text("vec3 toL(vec3 P, vec3 pos) { return pos - P; }\n",
                                     encoding="utf-8")
    base = {"snippet_dir": tmp_path, "name": "h", "title": "H", "radiance": "color",
            "to_light": Call("toL", "P", "pos"),
            "params": (Param("pos", "vec3", (0.0, 1.0, 0.0), -1e30, 1e30, "p", kind="point"),
                       Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, 1.0, "c", kind="colour"),
                       Param("a", "float", 1.0, 0.0, 10.0, "a"))}
    return type("H", (s.LightModule,), {**base, **attrs})


BAD = {
    "needs = 5": (_brdf, {"needs": 5}, "needs = 5 must be a frozenset of shadergen.Need"),
    "needs of strings": (_brdf, {"needs": frozenset({"N", "L"})}, "must be a frozenset"),
    "options as a list": (_brdf, {"options": ["a"]}, "options = ['a'] must be a dict"),
    "an empty option tuple": (_brdf, {"options": {"axis": ()}},
                              "options['axis'] = () must be a non-empty tuple"),
    "options as one string": (_brdf, {"options": {"axis": "abc"}},
                              "options['axis'] = 'abc' must be a non-empty tuple"),
    "snippet_dir = 5": (_brdf, {"snippet_dir": 5}, "snippet_dir = 5 must be a path"),
    "view_params = 5": (_brdf, {"view_params": 5}, "view_params = 5 must be a tuple"),
    "a name of 300 characters": (_brdf, {"name": "w" * 300},
                                 "name is 300 characters, more than 64"),
    "a bound of 400 digits": (_brdf, {"params": (Param("k", "float", 0.5, 0.0, 10 ** 400,
                                                       "k"),)},
                              "param k has a bound 1000"),
    "a C1 control in a title": (_brdf, {"title": "Wrap\x9b31m"},
                                "title contains a control character ('\\x9b')"),
    "a line separator in a summary": (_brdf, {"summary": "one\u2028two"},
                                      "summary contains a control character"),
    "a bidi override in a title": (_brdf, {"title": "Wrap\u202e"},
                                   "title contains a control character"),
    "a float of kind direction": (_light, {"params": (
        Param("pos", "vec3", (0.0, 1.0, 0.0), -1e30, 1e30, "p", kind="point"),
        Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, 1.0, "c", kind="colour"),
        Param("sky", "float", 1.0, -1.0, 1.0, "s", kind="direction"))},
        "param sky of kind direction must be a vec3, not a float"),
}


@pytest.mark.parametrize("what", BAD)
def test_a_bad_declaration_is_refused_at_registration(tmp_path, what):
    make, attrs, expect = BAD[what]
    module = make(tmp_path, **attrs)
    with pytest.raises(UserError) as info:
        s.Registry().register(module, check_glsl=False)
    assert expect in str(info.value)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("line", ["uniform vec3 uKd;", "out vec4 fragColor;",
                                  "layout(location = 1) out vec4 extra;", "in vec3 vNormal;"])
def test_a_snippet_declaring_an_interface_variable_is_refused(tmp_path, line):
    """Compiled alone with an empty main it passed; in a pair it redefined what the
    composer declares (uKd, fragColor), and generate wrote pairs that did not compile."""
    module = _brdf(tmp_path)
    (tmp_path / "wrap.glsl").write_text(line + "\n" + WRAP, encoding="utf-8")
    with pytest.raises(UserError, match=r"wrap\.glsl:1: a snippet declares no uniform"):
        s.Registry().register(module)


def test_a_snippet_that_compiles_alone_but_not_composed_is_refused(tmp_path):
    """The declaration's param makes the composer pass three arguments; the snippet's
    function takes two. Compiled alone it passed, and generate wrote pairs (exit 0) that
    glslang then rejected."""
    module = _brdf(tmp_path, params=(Param("wrap", "float", 0.5, 0.0, 1.0, "wrap"),))
    with pytest.raises(UserError, match=r"module wrap: its snippets compile alone, but the "
                       r"pair wrap\+nospecular__directional1__glsl330 does not: ERROR: .*"
                       r"'wrapDiffuse' : no matching overloaded function"):
        s.Registry().register(module)
    fixed = WRAP.replace("vec3 L)", "vec3 L, float wrap)")
    (tmp_path / "wrap.glsl").write_text(fixed, encoding="utf-8")
    s.Registry().register(module)  # the signature that takes the param registers


def test_a_light_with_samples_true_is_refused(tmp_path):
    """bool is an int: True passed the 0 to 256 check and reached the GLSL as 'True'."""
    with pytest.raises(UserError, match="samples = True must be 0 to 256"):
        s.Registry().register(_light(tmp_path, samples=True), check_glsl=False)


def test_the_helpers_make_a_module_that_registers(tmp_path):
    """The baseline of the table above: without the bad attribute each registers."""
    s.Registry().register(_brdf(tmp_path))  # with the glslang check of its snippet
    s.Registry().register(_light(tmp_path))


FORMULAS = {
    "a division by zero": ("1 / (a - a)", "derived d = 1 / (a - a) gives inf: not finite in "
                                          "float32 (check the parameters it reads: a = 1)"),
    "0 / 0": ("(a - a) / (a - a)", "gives nan: not finite in float32"),
    "sqrt of a negative": ("sqrt(-a)", "derived d = sqrt(-a) gives nan: not finite"),
    "1e39": ("a * 1e39", "gives 1e+39: not finite in float32"),
    "an overflow to inf": ("a * 1e300 * 1e300", "gives inf: not finite in float32"),
    "cos of inf": ("cos(a * 1e400)", "gives nan: not finite in float32"),
}


@pytest.mark.parametrize("what", FORMULAS)
def test_a_derived_value_that_fails_names_the_light(tmp_path, what):
    """A derived uniform is its formula alone: one that gives inf or NaN (as JavaScript's
    arithmetic does, where Python's raised ZeroDivisionError or ValueError) or a value
    past float32 is one line naming the light, the value and the inputs."""
    formula, expect = FORMULAS[what]
    module = _light(tmp_path, derived=(Derived("d", "float", "m", ("a",), (formula,)),))
    registry = s.Registry()
    registry.register(module, check_glsl=False)
    with pytest.raises(UserError) as info:
        s.LightSet((s.light("h", registry=registry),), registry).uniform_values()
    message = str(info.value)
    assert message.startswith("h: derived d") and expect in message, message
    assert "\n" not in message


def _derived(formula, inputs=("a",), glsl_type="float"):
    return {"derived": (Derived("d", glsl_type, "m", inputs, formula),)}


BAD_FORMULAS = {
    "6,000 terms": (_derived(("+".join(["a"] * 6000),)),
                    'expression "a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+a+..." '
                    "is 11999 characters long: a formula has at most 1000"),
    "nested 40 deep": (_derived(("(" * 40 + "a" + ")" * 40,)), "nests deeper than 32 levels"),
    "signs 40 deep": (_derived(("-" * 40 + "a",)), "nests deeper than 32 levels"),
    "a name that is no input": (_derived(("a + b",)), "'b' is not an input (a)"),
    "a function outside the grammar": (_derived(("tan(a)",)),
                                       "'tan' is not one of cos, sin, sqrt, radians, max, min"),
    "max of one argument": (_derived(("max(a)",)), "max takes 2 or more arguments"),
    "a power": (_derived(("a ** 2",)), "unexpected '*'"),
    "a hex literal": (_derived(("0x10",)), "expected the end, found 'x10'"),
    "two formulas for a float": (_derived(("a", "a")), "derived d (float) must give 1 "
                                                        "component expressions"),
    "a vec3 input": (_derived(("pos",), inputs=("pos",)), "derived d reads param 'pos', a "
                                                          "vec3: its formula reads float"),
}


@pytest.mark.parametrize("what", BAD_FORMULAS)
def test_a_bad_formula_is_refused_at_registration(tmp_path, what):
    """Python's ast parser raised RecursionError on 6,000 terms (issue 23); the grammar is
    the browser's, so what the browser refuses (tan, **, 0x10) is refused here too."""
    attrs, expect = BAD_FORMULAS[what]
    with pytest.raises(UserError) as info:
        s.Registry().register(_light(tmp_path, **attrs), check_glsl=False)
    message = str(info.value)
    assert message.startswith("module H: derived d") and expect in message, message
    assert "\n" not in message and len(message) < 300


def test_a_derived_declared_with_a_python_compute_still_registers(tmp_path):
    """The earlier form Derived(name, type, meaning, inputs, compute, components) is
    accepted with a DeprecationWarning; the formula gives the value, not the compute (the
    browser always used the formula)."""
    with pytest.warns(DeprecationWarning, match=r"Derived\('d'\): compute is no longer called"):
        d = Derived("d", "float", "m", ("a",), lambda a: 1 / 0, ("a * 2",))
    registry = s.Registry()
    registry.register(_light(tmp_path, derived=(d,)), check_glsl=False)
    values = s.LightSet((s.light("h", registry=registry, a=3.0),), registry).uniform_values()
    assert values["uHD"] == [6.0]
    with pytest.raises(TypeError, match=r"Derived\('d', \.\.\.\): give the formula"):
        Derived("d", "float", "m", ("a",))
