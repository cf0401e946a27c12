"""The whole stiff catalogue on llvmpipe: every case, target and precision finite
and within the tolerance written beside it."""

from __future__ import annotations

import pytest

from shadergen.accuracy.cases import catalogue
from shadergen.accuracy.check import TARGET_PRECISIONS

CASES = catalogue()


@pytest.mark.parametrize("target, precision", TARGET_PRECISIONS,
                         ids=[f"{t}-{p}" for t, p in TARGET_PRECISIONS])
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_stiff_case(catalogue, case, target, precision):
    result = catalogue.run(case, target, precision)
    assert result.limit_gap == 0.0, (
        f"{case.name}: the reference misses the case's own limit ({case.limit}) by "
        f"{result.limit_gap:g}")
    for model, c in result.by_material.items():
        assert c.nonfinite == 0, f"{case.name} {model}: {c.nonfinite} NaN/Inf\n{c.worst()}"
        assert c.ok, (f"{case.name} {model}: outside the tolerance ({case.tolerance}), "
                      f"worst err/tol {c.ratio:.3g}\n{c.worst()}")


def test_catalogue_names_are_unique_and_described():
    names = [c.name for c in CASES]
    assert len(names) == len(set(names))
    for c in CASES:
        assert c.inputs and c.limit and c.tolerance, c.name


def test_the_issue_s_stiff_cases_are_all_there():
    names = {c.name for c in CASES}
    for needed in ("grazing-light", "grazing-light-rounded", "grazing-view",
                   "view-along-normal", "view-opposite-light", "highlight-peak-ns-1e4",
                   "shininess-zero", "minnaert-m0", "oren-nayar-sigma", "dot-above-one",
                   "ggx-roughness-0-1", "fresnel-f0-0-1", "point-light-at-fragment",
                   "point-light-far", "spot-equal-angles", "spot-90", "spot-cone-edges",
                   "normal-zero", "normal-unnormalised", "hdr-intensity-1e4", "toon-edges",
                   "model-scale"):
        assert needed in names
