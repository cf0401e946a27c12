"""An extended light's float64 reference goes over the fragments in runs of about
NODES_AT_ONCE quadrature nodes (accuracy/reference.py: _integrated), so that its memory
is bounded by the run, not by fragments x nodes: a doubled rule over 64 fragments once
held 13 GiB and took a CI worker down. The runs change no colour beyond the rounding of
a reordered sum."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from shadergen import material
from shadergen.accuracy import area
from shadergen.accuracy import reference as ref_module
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.reference import reference
from shadergen.lights import _area

#: fragments of the group: enough for several runs at the small budget below
FRAGMENTS = 16
#: a coarse rule keeps the test fast; the runs do not depend on the resolution
RESOLUTION = 12


@pytest.fixture
def group():
    mat = material("oren_nayar", "cook_torrance")
    old = _area.REFERENCE_RESOLUTION
    _area.REFERENCE_RESOLUTION = RESOLUTION
    try:
        yield next(iter(area.groups(mat, "rect", FRAGMENTS, grid=False, radii=area.RADII[:1])))
    finally:
        _area.REFERENCE_RESOLUTION = old


def _nodes_per_fragment(g) -> int:
    light = g.lights[0]
    P = g.camera_positions()
    N = g.camera_normals() / np.linalg.norm(g.camera_normals(), axis=1, keepdims=True)
    return int(light.module.reference(P, light.params, N=N)[1].shape[1])


def _peak(g, budget: int, monkeypatch) -> tuple[np.ndarray, int]:
    monkeypatch.setattr(ref_module, "NODES_AT_ONCE", budget)
    tracemalloc.start()
    try:
        colour = reference(g, precision_of("highp"))
        return colour, tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_runs_keep_the_colour_and_bound_the_memory(group, monkeypatch):
    k = _nodes_per_fragment(group)
    per_run = 2  # fragments per run: FRAGMENTS / 2 runs
    whole, whole_peak = _peak(group, 1 << 62, monkeypatch)
    runs, runs_peak = _peak(group, per_run * k, monkeypatch)
    # the same non-negative terms (weights >= 0, BRDF values >= 0) summed in another
    # order, or padded with zero-weight nodes: recursive summation's bound, (k - 1) u of
    # the sum, u = 2^-53 (float64), for each of the (at most) 3 terms of a colour
    assert np.all(np.isfinite(runs)) and np.max(whole) > 0.0
    assert np.all(np.abs(runs - whole) <= 3 * k * 2.0 ** -53 * whole)
    # the peak scales with the run: FRAGMENTS / per_run times fewer nodes at once; half
    # of that ratio leaves room for what does not scale (the group, the outputs)
    assert runs_peak < whole_peak / (FRAGMENTS / per_run / 2)
