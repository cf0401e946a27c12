"""The area lights' float64 reference converges (the issue: doubling the resolution changes
the result by less than 1e-6): every area shape x every BRDF with a reference, at the
accuracy table's smallest and largest emitters, on the table's own fragments where a
lobe about R is hardest to integrate (one per group: see _fragments), measured as the
table's `ref change` column is (area.reference_change); and the check fails without
the cuts across a lobe of H that made it converge."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen.accuracy import area
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.inputs import Group
from shadergen.materials import cook_torrance
from shadergen.materials._reference import lobe_planes
from shadergen.registry import DEFAULT_REGISTRY

# full tier: the float64 references' self-convergence at doubled resolution (minutes in all)
pytestmark = pytest.mark.full

#: the issue's promise: doubling the nodes changes the colour by less than this,
#: relative (area.reference_change's measure, |ref| floored at 1e-3)
CONVERGED = 1e-6
#: the table's extremes: a near point light and an emitter as large as its distance
SIZES = (area.RADII[0], area.RADII[-1])
#: fragments per table group, the hardest (the check's cost is the tube's reference)
PER_GROUP = 1
#: the table's fragment count (area.measure's default n), so the groups are its own
N_TABLE = area.measure.__kwdefaults__["n"]  # type: ignore[index]


def _shapes() -> list[str]:
    """One kind per emitter shape (a shape's kinds share one reference)."""
    out: dict[str, str] = {}
    for kind in area.area_kinds(DEFAULT_REGISTRY):
        out.setdefault(DEFAULT_REGISTRY.light(kind).area_shape, kind)  # type: ignore[attr-defined]
    return list(out.values())


def _brdfs() -> list[str]:
    return [name for name, mat in area.brdf_materials(DEFAULT_REGISTRY)
            if any(getattr(t.module, "reference", None) for t in (mat.diffuse, mat.specular)
                   if t is not None)]


def _fragments(kind: str, brdf: str) -> list[Group]:
    """The table's groups (area.measure's samples) at SIZES, each cut down to its
    PER_GROUP hardest fragments for a lobe about R: the smallest N.V + the angle from R
    to the nearest of the emitter's nodes (at a coarse resolution). A lobe of H is N.V
    times its width across the plane of incidence, so the narrowest peak falling on the
    emitter ranks first (the samples turn N towards L + V at grazing views: R then points
    at the emitter's centre)."""
    mat = dict(area.brdf_materials(DEFAULT_REGISTRY))[brdf]
    # the far set only: its groups come radius by radius (the near-emitter groups after
    # them, whose reference change the table reports in its own column)
    gs = area.groups(mat, kind, N_TABLE, near=False)
    sets = len(gs) // len(area.RADII)
    out = []
    for size in SIZES:
        start = area.RADII.index(size) * sets
        for g in gs[start:start + sets]:
            P = g.camera_positions().astype(np.float64)
            V = -P / np.linalg.norm(P, axis=1, keepdims=True)
            N = g.camera_normals().astype(np.float64)
            N = N / np.linalg.norm(N, axis=1, keepdims=True)
            nv = np.einsum("ij,ij->i", N, V)
            R = 2.0 * N * nv[:, None] - V
            light = g.lights[0]
            L, w, _ = light.module.reference(P, light.params, N=N, resolution=4)
            # the nearest node above the horizon (none: -1, R as far as it gets)
            near = np.max(np.where(w > 0.0, np.einsum("nkj,nj->nk", L, R), -1.0), axis=1)
            pick = np.argsort(nv + np.arccos(np.clip(near, -1.0, 1.0)))[:PER_GROUP]
            out.append(Group(g.positions[pick], g.normals[pick], g.material, g.lights,
                             g.model_view))
    return out


def test_every_shape_and_brdf_of_the_table_is_checked() -> None:
    """The matrix below is the table's: one kind of each area shape, and every BRDF of
    its rows (each has a reference, so none is left out)."""
    def shape(kind: str) -> str:
        return DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined, no-any-return]

    assert sorted(map(shape, _shapes())) == sorted({shape(k) for k in area.area_kinds()})
    assert _brdfs() == [name for name, _ in area.brdf_materials()]
    assert _shapes() and _brdfs()


@pytest.mark.parametrize("brdf", _brdfs())
@pytest.mark.parametrize("kind", _shapes())
def test_doubling_changes_less_than_1e6(kind: str, brdf: str) -> None:
    change = area.reference_change(_fragments(kind, brdf), precision_of("highp"), PER_GROUP)
    assert change < CONVERGED, (kind, brdf, change)


@pytest.mark.parametrize("kind", _shapes())
def test_without_the_cuts_across_the_lobe_it_does_not_converge(kind: str,
                                                              monkeypatch) -> None:
    """Sabotage: Cook-Torrance cut at its isotropic lobe rings only (1 and 3 widths about
    R, without the plane of incidence and the ring at the lobe's narrow width): the same
    check on the largest emitter fails."""
    monkeypatch.setattr(cook_torrance, "half_vector_planes", lobe_planes)
    gs = _fragments(kind, "cook_torrance")
    largest = gs[len(gs) // len(SIZES) * (len(SIZES) - 1):]  # SIZES[-1]'s groups
    change = area.reference_change(largest, precision_of("highp"), PER_GROUP)
    assert change > CONVERGED, (kind, change)


#: the README's tables: `shadergen accuracy --cases area --samples 256`
README_SAMPLES = 256


def _diffuse() -> list[str]:
    return [name for name in _brdfs() if name in DEFAULT_REGISTRY.diffuse]


@pytest.mark.parametrize("kind", _shapes())
def test_diffuse_rows_of_the_table_converge(kind: str) -> None:
    """The README table's own `ref change` (area.reference_change on the first 16
    fragments of every group: every size and parameter) under the diffuse BRDFs, whose hard fragments
    are not the lobe's: a foot near the horizon's line (N almost in a rectangle's plane)
    puts a pole near a phi panel of the rectangle's reference."""
    for brdf in _diffuse():
        mat = dict(area.brdf_materials(DEFAULT_REGISTRY))[brdf]
        change = area.reference_change(area.groups(mat, kind, README_SAMPLES, near=False),
                                       precision_of("highp"))
        assert change < CONVERGED, (kind, brdf, change)


def test_half_the_phi_nodes_of_a_rectangle_do_not_converge(monkeypatch) -> None:
    """Sabotage: the rectangle's reference with resolution / 2 nodes per phi panel (as it
    was) fails the check above (Minnaert at m = 1/4, a rectangle of 0.5: 1.2e-6)."""
    from shadergen.lights import _rect

    monkeypatch.setattr(_rect, "PHI_SHARE", 2)
    mat = dict(area.brdf_materials(DEFAULT_REGISTRY))["minnaert"]
    change = area.reference_change(area.groups(mat, "rect", README_SAMPLES, near=False),
                                   precision_of("highp"))
    assert change > CONVERGED, change
