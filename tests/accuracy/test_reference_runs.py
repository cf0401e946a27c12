"""An extended light's float64 reference asks the light for each fragment's quadrature
nodes alone and integrates the BRDF over batches of about NODES_AT_ONCE of them
(accuracy/reference.py: _integrated), so that its memory is bounded by the batch, not by
fragments x the worst fragment's nodes: a doubled rule over 64 fragments once held
13 GiB and took a CI worker down. The colour is the one the whole group's nodes give at
once, within the rounding of a reordered sum."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from shadergen import material
from shadergen.accuracy import area
from shadergen.accuracy import reference as ref_module
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.reference import base_colour, kinks, reference, reference_of, tangent
from shadergen.lights import _area
from shadergen.materials._reference import unit_or_zero

#: fragments of the group: enough for several batches at the small budget below
FRAGMENTS = 16
#: a coarse rule keeps the test fast; the batches do not depend on the resolution
RESOLUTION = 12
#: float64's unit roundoff
U = 2.0 ** -53


@pytest.fixture
def group():
    mat = material("oren_nayar", "cook_torrance")
    old = _area.REFERENCE_RESOLUTION
    _area.REFERENCE_RESOLUTION = RESOLUTION
    try:
        yield next(iter(area.groups(mat, "rect", FRAGMENTS, grid=False, radii=area.RADII[:1])))
    finally:
        _area.REFERENCE_RESOLUTION = old


def _at_once(g) -> tuple[np.ndarray, int]:
    """The colour from every fragment's nodes in one (n, k) array, padded to the
    fragment with the most (as the reference was written first), and that k."""
    m, light = g.material, g.lights[0]
    P = g.camera_positions()
    N, V, T = unit_or_zero(g.camera_normals()), -unit_or_zero(P), unit_or_zero(
        g.camera_tangents())
    Lk, w, radiance = light.module.reference(P, light.params, N=N, planes=kinks(m, N, V))
    n, k = w.shape
    kd = np.asarray(m.colours["kd"], np.float64)
    ks = np.asarray(m.colours["ks"], np.float64)
    shade = np.zeros((n, 3))
    for term, colour in ((m.diffuse, kd), (m.specular, ks)):
        value = reference_of(term.module)(
            np.repeat(N, k, axis=0), Lk.reshape(-1, 3), np.repeat(V, k, axis=0),
            options=dict(term.options), precision="highp",
            **tangent(term.module, np.repeat(T, k, axis=0)),
            **base_colour(term.module, kd, n * k), **term.params)
        shade += colour * np.einsum("nk,nk->n", w, np.asarray(value).reshape(n, k))[:, None]
    return radiance * shade, k


def _traced(g, budget: int, monkeypatch) -> tuple[np.ndarray, int]:
    """The reference's colour with NODES_AT_ONCE = budget, and its traced peak (bytes)."""
    monkeypatch.setattr(ref_module, "NODES_AT_ONCE", budget)
    tracemalloc.start()
    try:
        colour = reference(g, precision_of("highp"))
        return colour, tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_batches_keep_the_colour_and_bound_the_memory(group, monkeypatch):
    expected, k = _at_once(group)
    one, one_peak = _traced(group, 1, monkeypatch)  # a batch per fragment
    whole, whole_peak = _traced(group, 1 << 62, monkeypatch)  # one batch
    # the same non-negative terms (weights >= 0, BRDF values >= 0) summed in another
    # order, less the padding's zero weights: recursive summation's bound, (k - 1) u of
    # the sum, for each of the 2 terms of the colour and the product after it
    assert np.max(expected) > 0.0 and np.all(np.isfinite(one))
    for got in (one, whole):
        assert np.all(np.abs(got - expected) <= 3 * k * U * expected)
    # FRAGMENTS times fewer nodes at once; a quarter of that ratio leaves room for what
    # does not scale with the batch (the group, the light's own rule, the outputs)
    assert one_peak < whole_peak / (FRAGMENTS / 4)


def test_the_comparison_sees_a_lost_node(group, monkeypatch):
    """Sabotage: a batch that drops each fragment's last node is not the integral."""
    expected, k = _at_once(group)
    real = ref_module._integrated_batch

    def lossy(m, batch, *rest):
        cut = [(i, (L[:, :-1], w[:, :-1], c)) for i, (L, w, c) in batch]
        return real(m, cut, *rest)
    monkeypatch.setattr(ref_module, "_integrated_batch", lossy)
    got, _ = _traced(group, 1, monkeypatch)
    assert not np.all(np.abs(got - expected) <= 3 * k * U * expected)
