"""A user module's accuracy hooks (reference, error_budget) are the user's code: what they
raise or give wrong is one line naming the module, the hook and the user's line (it was a
traceback from deep inside the harness: numpy's broadcasting error, the user's own
AttributeError). shadergen's own modules are not wrapped: their failures stay bugs."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen.accuracy import contract
from shadergen.cli import main
from shadergen.errors import UserError

from test_user_module_accuracy import WRAP_GLSL, WRAP_PY

#: the user module of test_user_module_accuracy, whose hooks' bodies each case replaces
REFERENCE = '        return np.clip((np.einsum("ij,ij->i", N, L) + wrap) / (1.0 + wrap), 0.0, 1.0)'
BUDGET = ('        w = params["wrap"]  # as in test_user_module_accuracy.Wrap\n'
          '        return 7.0 * p.u * value + 2.0 * p.u * w / (1.0 + w) ** 2')
assert REFERENCE in WRAP_PY and BUDGET in WRAP_PY


def _module(tmp_path, reference=None, budget=None, extra=""):
    """wrap.py with the hooks' bodies replaced; the line of each new body, for messages."""
    source = WRAP_PY
    if reference is not None:
        source = source.replace(REFERENCE, f"        {reference}")
    if budget is not None:
        source = source.replace(BUDGET, f"        {budget}")
    source += extra
    (tmp_path / "wrap.glsl").write_text(WRAP_GLSL)
    (tmp_path / "wrap.py").write_text(source)
    lines = source.splitlines()
    return {what: next(i for i, line in enumerate(lines, 1) if line.strip() == body.strip())
            for what, body in (("reference", reference), ("budget", budget)) if body}


def _accuracy(tmp_path, capsys, reference=None, budget=None):
    at = _module(tmp_path, reference, budget)
    status = main(["accuracy", "--module", str(tmp_path / "wrap.py"), "--samples", "64",
                   "--frames", "0", "--no-progress"])
    _, err = capsys.readouterr()
    return status, err.strip().splitlines(), at


@pytest.mark.parametrize("reference, budget, expect", [
    ('raise ValueError("oops")', None,
     "module 'wrap': its reference raised ValueError: oops (wrap.py:{reference})"),
    ("return np.zeros(3)", None,
     "module 'wrap': its reference gave shape (3,) for 64 samples; it must give numbers of "
     "shape (64,)"),
    ("return np.full(len(N), np.nan)", None,
     "module 'wrap': its reference gave NaN or inf at 64 of 64 samples"),
    (None, "return 4 * p.epsilon",
     "module 'wrap': its error_budget raised AttributeError: 'Precision' object has no "
     "attribute 'epsilon' (wrap.py:{budget})"),
    (None, 'return "small"', "its error_budget gave 'small' for 64 samples"),
    (None, "return -np.ones(len(N))",
     "its error_budget gave NaN, inf or a negative error at 64 of 64 samples"),
], ids=["raises", "wrong shape", "nan", "user bug in the budget", "not numbers", "negative"])
def test_a_bad_hook_is_one_line_naming_it(tmp_path, capsys, reference, budget, expect):
    status, err, at = _accuracy(tmp_path, capsys, reference, budget)
    assert status == 2
    assert len(err) == 1 and expect.format(**at) in err[0], err


@pytest.mark.parametrize("body, expect", [
    ("return 1 / 0", "its stiff_cases raised ZeroDivisionError: division by zero (wrap.py:"),
    ('return ["x"]', "its stiff_cases gave ['x']; it must give a tuple of"),
], ids=["raises", "not cases"])
def test_bad_stiff_cases_are_one_line(tmp_path, capsys, body, expect):
    _module(tmp_path, extra=f"\n    @classmethod\n    def stiff_cases(cls):\n        {body}\n")
    status = main(["accuracy", "--cases", "stiff", "--module", str(tmp_path / "wrap.py"),
                   "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2
    assert len(err) == 1 and expect in err[0], err


def test_shadergen_own_modules_are_not_wrapped():
    from shadergen.materials.lambert import Lambert

    def broken(*args):
        raise ZeroDivisionError

    with pytest.raises(ZeroDivisionError):
        contract.call(Lambert, "reference", broken)
    # and their values are passed on as they are
    assert contract.values(Lambert, "reference", np.array([np.nan]), 1).shape == (1,)
    with pytest.raises(UserError):  # a user module's NaN is refused
        contract.values(type("Mine", (), {"name": "mine"}), "reference", [np.nan], 1)


# -- the hooks' lookup (accuracy/hooks.py, cases.stiff_cases) --------------------------


def test_a_built_in_s_stiff_cases_are_found_by_class_and_inherited():
    """The built-ins' own cases live in accuracy/own_cases.py (the declarations import
    nothing of the harness); a subclass of a built-in inherits them, named by its own
    name, as it inherited the classmethod; one that declares its own gets those."""
    import shadergen as s
    from shadergen.accuracy.cases import Case, stiff_cases

    spot = s.DEFAULT_REGISTRY.lights["spot"]
    assert "stiff_cases" not in vars(spot)  # not the declaration's: the harness's
    assert [c.name for c in stiff_cases(spot)()] == ["spot-equal-angles", "spot-90",
                                                     "spot-cone-edges"]
    windowed = s.DEFAULT_REGISTRY.lights["spot_windowed"]  # a Spot subclass with its own
    assert [c.name for c in stiff_cases(windowed)()][0] == "spot_windowed-at-range"
    mine = type("MySpot", (spot,), {"name": "my_spot"})
    assert all(isinstance(c, Case) for c in stiff_cases(mine)())
    own = type("Own", (spot,), {"name": "own", "stiff_cases": classmethod(lambda cls: ())})
    assert stiff_cases(own)() == ()
    assert stiff_cases(s.DEFAULT_REGISTRY.diffuse["lambert"])() == ()  # none by default


def test_a_missing_hook_names_the_signature_to_declare():
    import shadergen as s
    from shadergen.accuracy import hooks

    bare = type("Bare", (s.LightModule,), {"name": "bare", "radiance": s.Call("f", "P")})
    with pytest.raises(UserError, match=r"module 'bare' has no float64 `reference` \(it "
                       r"declares none\); declare reference\(cls, P, values, view=None\)"):
        hooks.reference(bare)
    with pytest.raises(UserError, match="light 'bare' computes its radiance but declares no "
                       "error budget"):
        hooks.light_error_budget(bare)
    flat = type("Flat", (s.LightModule,), {"name": "flat", "radiance": "color"})
    radiance = np.ones((2, 3))
    assert not hooks.light_error_budget(flat)({}, np.zeros((2, 3)), radiance, None).any()
