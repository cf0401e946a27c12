"""Seeded well-conditioned samples of every model, formula variant, light kind and
precision within the tolerance derived from GLSL's precision rules."""

from __future__ import annotations

import pytest

from shadergen.accuracy import samples
from shadergen.accuracy.check import compare, merge
from shadergen.accuracy.variants import variants

VARIANTS = variants()
#: enough to cover every parameter value of each grid several times, and fast
N = 512


@pytest.mark.parametrize("variant", VARIANTS, ids=[v.name for v in VARIANTS])
def test_random_samples_within_tolerance(probes, variant):
    groups = samples.groups(variant.material, variant.light_kind, N)
    c = merge(compare(probes, groups, variant.target, variant.precision))
    assert c.nonfinite == 0, f"{variant.name}: {c.nonfinite} NaN/Inf\n{c.worst()}"
    assert c.ok, f"{variant.name}: worst err/tol {c.ratio:.3g}\n{c.worst()}"


def test_every_module_and_option_has_a_row():
    from shadergen.registry import DEFAULT_REGISTRY

    labels = {v.label for v in VARIANTS}
    for table in (DEFAULT_REGISTRY.diffuse, DEFAULT_REGISTRY.specular):
        for name, module in table.items():
            for axis, options in module.options.items():
                for option in options:
                    assert any(lbl.startswith(name) and f"{axis}={option}" in lbl
                               for lbl in labels), (name, axis, option)
    from shadergen.accuracy.area import area_kinds

    # an area light's rows are `shadergen accuracy --cases area` (tests/test_area_lights.py)
    extended = set(area_kinds(DEFAULT_REGISTRY))
    assert extended, "no area light kind: the exception below would hide nothing"
    for kind in DEFAULT_REGISTRY.lights:
        if kind not in extended:
            assert f"{kind} light (lambert)" in labels
    assert {v.precision for v in VARIANTS} == {"highp", "mediump"}


def test_samples_are_seeded():
    from shadergen.material import material

    a = samples.groups(material("lambert"), "spot", 64)
    b = samples.groups(material("lambert"), "spot", 64)
    assert all((x.positions == y.positions).all() and (x.normals == y.normals).all()
               for x, y in zip(a, b))
