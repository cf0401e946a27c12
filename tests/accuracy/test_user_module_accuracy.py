"""A user BRDF in the accuracy harness: its own float64 reference, error budget and
stiff case, from a registry of its own, in the API's table, the catalogue and the CLI."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from shadergen.accuracy import report
from shadergen.accuracy.budget import HIGHP
from shadergen.accuracy.cases import VIEWS, Z, Case, brdf_case, catalogue, pair_material
from shadergen.accuracy.check import Catalogue
from shadergen.accuracy.inputs import Group
from shadergen.accuracy.tolerance import tolerance
from shadergen.accuracy.variants import variants
from shadergen.errors import UserError
from shadergen.lightset import light
from shadergen.material import material
from shadergen.materials._reference import column, dot
from shadergen.modules import BrdfModule, Need
from shadergen.params import Param
from shadergen.registry import DEFAULT_REGISTRY, Registry

WRAP_GLSL = """\
// Wrap diffuse: light reaches past the terminator by `wrap`, D = saturate((N.L + w) / (1 + w)).
float wrapDiffuse(vec3 N, vec3 L, float wrap)
{
    return saturate((dot(N, L) + wrap) / (1.0 + wrap));
}
"""

#: light directions at the wrap's terminator (N.L = -w, D = 0), at the horizon
#: (D = w / (1 + w)) and straight above N = +z (D = 1), for the default w = 0.5
TERMINATOR = [(np.sqrt(0.75), 0.0, -0.5), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)]


class WrapBase(BrdfModule):
    """A wrap diffuse with a reference but no error budget (and no snippet folder yet)."""

    name = "wrap"
    title = "Wrap"
    summary = "D = saturate((N.L + w) / (1 + w))"
    role = "diffuse"
    function = "wrapDiffuse"
    needs = frozenset({Need.N, Need.L})
    params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps past N.L = 0"),)

    @classmethod
    def reference(cls, N, L, V, *, options=None, precision="highp", wrap=0.5):
        """float64 reference: D = clamp((N.L + w) / (1 + w), 0, 1)."""
        w = column(wrap, len(N))
        return np.clip((dot(N, L) + w) / (1.0 + w), 0.0, 1.0)


class Wrap(WrapBase):
    @classmethod
    def error_budget(cls, options, N, L, V, params, value, p):
        """What (N.L + w) / (1 + w) adds, from budget.py's rules."""
        u = p.u
        w = float(params["wrap"])
        # N.L's own rounding is inside VECTOR (the harness explores it on the reference).
        # The sum N.L + w rounds by u of itself: u relative on D, which is proportional
        # to it; 1 + w by u; the division 2.5 ULP = 5u: 7u relative. The uniform w is
        # rounded by u w, and |dD/dw| = (1 - N.L) / (1 + w)^2 <= 2 / (1 + w)^2: at most
        # 2 u w / (1 + w)^2 <= u / 2 absolutely. The clamp is exact.
        return 7.0 * u * value + 2.0 * u * w / (1.0 + w) ** 2

    @classmethod
    def stiff_cases(cls):
        return (Case("wrap-terminator", "N.L = -w (the wrapped terminator), 0 and 1, 3 views",
                     "D = 0, w / (1 + w) and 1", "derived",
                     brdf_case(lambda r: [pair_material(cls.name, None, None, None, r)], Z,
                               VIEWS[:3], TERMINATOR)),)


class Sabotaged(Wrap):
    """The same GPU code, against a reference off by 1e-3."""

    @classmethod
    def reference(cls, N, L, V, **kw):
        return super().reference(N, L, V, **kw) + 1e-3


def _registry(tmp_path, module):
    (tmp_path / "wrap.glsl").write_text(WRAP_GLSL)
    module = type(module.__name__, (module,), {"snippet_dir": tmp_path})
    reg = DEFAULT_REGISTRY.copy()
    reg.register(module)
    return reg


def _wrap_rows(gl, reg):
    chosen = [v for v in variants(reg) if v.model == "wrap"]
    assert [v.precision for v in chosen] == ["highp", "mediump"]
    return report.measure(gl, frames=0, n=512, chosen=chosen, registry=reg)


def test_user_brdf_row_is_within_its_own_budget(tmp_path, gl):
    rep = _wrap_rows(gl, _registry(tmp_path, Wrap))
    assert len(rep.rows) == 2
    for row in rep.rows:
        assert row.nonfinite == 0 and row.ratio <= 1.0 and row.ok, row
        assert row.max_abs > 0  # compared, not skipped
    assert "* wrap" in report.table(rep)


def test_a_sabotaged_reference_fails_the_check(tmp_path, gl):
    rows = {r.precision: r for r in _wrap_rows(gl, _registry(tmp_path, Sabotaged)).rows}
    # 1e-3 is ~1000 times the highp tolerance (mediump's is near 1e-2: it may hide there)
    assert rows["highp"].ratio > 1.0 and not rows["highp"].ok


def test_a_reference_without_an_error_budget_is_a_clear_error(tmp_path):
    reg = _registry(tmp_path, WrapBase)
    group = Group([[0.0, 0.0, -3.0]], [[0.0, 0.0, 1.0]], material("wrap", registry=reg),
                  (light("directional", registry=reg),))
    with pytest.raises(UserError, match=r"module 'wrap' declares no error budget: declare "
                       r"error_budget\(cls, options, N, L, V, params, value, p\)"):
        tolerance(group, HIGHP)


def test_no_reference_is_a_clear_error_too(tmp_path):
    reg = _registry(tmp_path, type("Bare", (BrdfModule,), {
        k: getattr(WrapBase, k) for k in ("name", "title", "role", "function", "needs",
                                          "params")}))
    group = Group([[0.0, 0.0, -3.0]], [[0.0, 0.0, 1.0]], material("wrap", registry=reg),
                  (light("directional", registry=reg),))
    with pytest.raises(UserError, match="module 'wrap' has no float64 `reference`"):
        tolerance(group, HIGHP)


def test_the_catalogue_gathers_the_user_module(tmp_path, probes):
    reg = _registry(tmp_path, Wrap)
    cases = {c.name: c for c in catalogue(reg)}
    assert "wrap-terminator" in cases and "wrap-terminator" not in {
        c.name for c in catalogue()}
    runner = Catalogue(probes)
    own = runner.run(cases["wrap-terminator"], "glsl330", "highp")
    assert list(own.by_material) == ["wrap"] and own.ok, own.by_material["wrap"].worst()
    # the shared cases pair every BRDF of the registry: the wrap is in one of them
    shared = runner.run(cases["grazing-view"], "glsl330", "highp")
    assert "wrap+cook_torrance" in shared.by_material and shared.ok


WRAP_PY = '''
import numpy as np
from shadergen import BrdfModule, Need, Param, register


@register
class Wrap(BrdfModule):
    name = "wrap"; title = "Wrap"; role = "diffuse"; function = "wrapDiffuse"
    needs = frozenset({Need.N, Need.L})
    params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)

    @classmethod
    def reference(cls, N, L, V, *, options=None, precision="highp", wrap=0.5):
        return np.clip((np.einsum("ij,ij->i", N, L) + wrap) / (1.0 + wrap), 0.0, 1.0)

    @classmethod
    def error_budget(cls, options, N, L, V, params, value, p):
        w = params["wrap"]  # as in test_user_module_accuracy.Wrap
        return 7.0 * p.u * value + 2.0 * p.u * w / (1.0 + w) ** 2
'''


def test_the_command_line_table_lists_a_module_file(tmp_path, capsys, gl, monkeypatch):
    import shadergen.cli
    import shadergen.commands.accuracy
    import shadergen.user_modules
    from shadergen.user_modules import load_file

    (tmp_path / "wrap.py").write_text(textwrap.dedent(WRAP_PY))
    (tmp_path / "wrap.glsl").write_text(WRAP_GLSL)
    # a registry of the wrap and the built-in lights: a short table, and the default
    # registry left as it was
    reg = Registry()
    for module in DEFAULT_REGISTRY.lights.values():
        reg.register(module, check_glsl=False)
    monkeypatch.setattr(shadergen.user_modules, "load_file", lambda path: load_file(path, reg))
    monkeypatch.setattr(shadergen.commands.accuracy, "DEFAULT_REGISTRY", reg)
    assert shadergen.cli.main(["accuracy", "--module", str(tmp_path / "wrap.py"), "--samples",
                               "64", "--frames", "0", "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "* wrap " in text and "spot light (wrap)" in text and "lambert" not in text


def test_a_module_without_a_reference_is_listed_and_the_rest_measured(tmp_path, capsys, gl,
                                                                       monkeypatch):
    """docs/design.md: a module with no float64 reference is absent from the table; the
    command listed nothing and refused the whole run ('has no float64 `reference`')."""
    import shadergen.cli
    import shadergen.commands.accuracy
    import shadergen.user_modules
    from shadergen.accuracy.case_parts import pairs
    from shadergen.accuracy.variants import no_reference
    from shadergen.user_modules import load_file

    bare = "\n".join(line for line in textwrap.dedent(WRAP_PY).splitlines()
                     if "error_budget" not in line)
    bare = bare.split("    @classmethod")[0]  # the declaration alone: no hooks
    (tmp_path / "wrap.py").write_text(bare)
    (tmp_path / "wrap.glsl").write_text(WRAP_GLSL)
    reg = Registry()
    for module in (*DEFAULT_REGISTRY.lights.values(), DEFAULT_REGISTRY.diffuse["lambert"]):
        reg.register(module, check_glsl=False)
    load_file(tmp_path / "wrap.py", reg)
    assert no_reference(reg) == [("diffuse", "wrap")]
    assert "wrap" not in {v.model for v in variants(reg)}
    assert all("wrap" not in pair for pair in pairs(reg))  # the shared stiff cases too
    monkeypatch.setattr(shadergen.user_modules, "load_file", lambda path: load_file(path, reg))
    monkeypatch.setattr(shadergen.commands.accuracy, "DEFAULT_REGISTRY", reg)
    assert shadergen.cli.main(["accuracy", "--module", str(tmp_path / "wrap.py"), "--samples",
                               "64", "--frames", "0", "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "* lambert " in out and "spot light (lambert)" in out  # the rest, measured
    assert "  wrap (diffuse): no reference, not measured" in out
