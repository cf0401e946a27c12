"""A user BRDF that needs the tangent (an anisotropic Ward, tests/accuracy/modules/ward.py)
in the accuracy harness: the probe feeds vTangent, the reference gets T, and
``shadergen accuracy --module ward.py`` measures it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shadergen.accuracy import report
from shadergen.accuracy.inputs import Group, tangents_for
from shadergen.accuracy.probe import probe_vertex_source
from shadergen.accuracy.variants import variants
from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.lightset import light
from shadergen.material import material
from shadergen.registry import DEFAULT_REGISTRY, Registry
from shadergen.user_modules import load_file

WARD = Path(__file__).parent / "modules" / "ward.py"


def _lights_and(path: Path) -> Registry:
    """The built-in lights and the module of ``path``: a short table."""
    reg = Registry()
    for module in DEFAULT_REGISTRY.lights.values():
        reg.register(module, check_glsl=False)
    load_file(path, reg)
    return reg


def test_tangents_are_unit_and_perpendicular_to_their_normals():
    rng = np.random.default_rng(1)
    N = np.vstack([rng.normal(size=(500, 3)), np.eye(3), [[0.0, 0.0, 0.0]]])
    T = tangents_for(N)
    assert np.allclose(np.linalg.norm(T, axis=1), 1.0)
    assert np.allclose(np.einsum("ij,ij->i", T[:-1], N[:-1]) / np.linalg.norm(N[:-1], axis=1),
                       0.0, atol=1e-12)
    assert np.array_equal(tangents_for(N[:10]), T[:10])  # a function of the normal alone
    # turned about N: not one fixed direction for nearby normals
    angles = np.arctan2(T[:500, 1], T[:500, 0])
    assert np.ptp(angles) > 5.0


def test_the_probe_feeds_the_tangent():
    reg = _lights_and(WARD)
    pair = compose(material(None, "ward", registry=reg), [light("directional", registry=reg)])
    assert "vTangent" in [v.name for v in pair.varyings]
    source = probe_vertex_source(pair)
    assert "vTangent = unitVector((uMatVM * vec4(aTangent, 0.0)).xyz);" in source


def test_a_stream_the_probe_lacks_is_named_with_what_brings_it():
    pair = compose(material("lambert", kd_source="vertex"), [light("directional")])
    with pytest.raises(UserError, match=r"cannot feed vColor \(vColor: vertex colours "
                       r"\(kd_source = 'vertex' or 'texture_vertex'\)\)"):
        probe_vertex_source(pair)


def test_ward_rows_are_within_their_budget_and_a_turned_tangent_is_not(gl):
    reg = _lights_and(WARD)
    chosen = [v for v in variants(reg) if v.model == "ward"]
    assert [v.precision for v in chosen] == ["highp", "mediump"]
    rows = report.measure(gl, frames=0, n=1024, chosen=chosen, registry=reg).rows
    for row in rows:
        assert row.ok and row.nonfinite == 0 and row.max_abs > 0, row
    # the same GPU code against a reference whose tangent is turned by 90 degrees: the
    # tangent reaches both sides, or this would pass too
    ward = reg.specular["ward"]

    class Turned(ward):  # type: ignore[valid-type, misc]
        snippet_dir = ward.folder()

        @classmethod
        def reference(cls, N, L, V, *, T, **kw):
            return super().reference(N, L, V, T=np.cross(N, T), **kw)

    reg.register(Turned)
    chosen = [v for v in variants(reg) if v.model == "ward"]
    turned = report.measure(gl, frames=0, n=1024, chosen=chosen, registry=reg).rows
    assert all(r.ratio > 10.0 and not r.ok for r in turned), turned


def test_the_reference_and_budget_get_T_only_where_the_module_needs_it():
    """A module without Need.TANGENT is called as before (no T= keyword)."""
    from shadergen.accuracy.budget import HIGHP
    from shadergen.accuracy.tolerance import tolerance

    group = Group([[0.0, 0.0, -3.0]], [[0.0, 0.0, 1.0]], material("lambert", "phong"),
                  (light("directional"),))
    ref, tol = tolerance(group, HIGHP)
    assert np.all(np.isfinite(ref)) and np.all(tol > 0)


def test_accuracy_module_ward_measures_it(capsys, gl, monkeypatch):
    import shadergen.cli
    import shadergen.commands.accuracy
    import shadergen.user_modules

    reg = _lights_and(WARD)  # load_file below loads ward.py into it again: same module
    monkeypatch.setattr(shadergen.user_modules, "load_file",
                        lambda path: load_file(path, reg))
    monkeypatch.setattr(shadergen.commands.accuracy, "DEFAULT_REGISTRY", reg)
    assert shadergen.cli.main(["accuracy", "--module", str(WARD), "--samples", "256",
                               "--frames", "0", "--no-progress"]) == 0
    captured = capsys.readouterr()
    rows = [line for line in captured.out.splitlines() if line.startswith("* ward ")]
    assert [line.split()[2] for line in rows] == ["highp", "mediump"], captured.out
    assert "cannot feed" not in captured.err
