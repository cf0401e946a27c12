"""The point-light limit on mediump: an area light of size 1e-3 (fp16's normal numbers
start at 6.1e-5, so 1e-6 is no size there) is the positional light at its centre, on the
GPU as closely as the positional light itself is held to its float64 reference: within
the positional light's derived mediump tolerance (shadergen.accuracy.tolerance), beyond
the one difference the float64 references themselves have (an emitter of size 1e-3 is not
exactly a point). A rectangle is the point light times its emitter's cosine; a tube is
taken at a = b (a ball: a short tube's projected area depends on the angle to its axis).

The tube's quadrature kinds were 1.1 to 2.6 times that tolerance off until their ball's row
width stopped squaring sin(r / d) (1.6e-7 at r = 1e-3, d = 2.5: an fp16 subnormal with two
bits left); they are now 0.04 to 0.05 of it."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import light, material
from shadergen.accuracy.budget import MEDIUMP
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.reference import reference
from shadergen.accuracy.tolerance import tolerance
from shadergen.registry import DEFAULT_REGISTRY

SIZE = 1e-3
POSITION = np.array([0.2, 0.5, -3.0])
KINDS = [name for name, m in DEFAULT_REGISTRY.lights.items() if getattr(m, "area_shape", "")]


def _params(kind: str) -> dict:
    shape = DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined]
    centre = tuple(f32(POSITION))
    if shape == "tube":
        return {"a": centre, "b": centre, "radius": SIZE}
    if shape == "rect":  # facing +z, towards the fragments
        return {"position": centre, "axis_u": (SIZE, 0.0, 0.0), "axis_v": (0.0, SIZE, 0.0)}
    return {"position": centre, "radius": SIZE}


def _fragments():
    rng = np.random.default_rng(11)
    P = POSITION + rng.normal(size=(64, 3))
    P[:, 2] = np.maximum(P[:, 2], POSITION[2] + 0.5)  # in front of the rectangle
    P = f32(P)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ld = (POSITION - P) / np.linalg.norm(POSITION - P, axis=1, keepdims=True)
    N = Ld + V + 0.5 * rng.normal(size=P.shape)
    return P, N / np.linalg.norm(N, axis=1, keepdims=True), -Ld[:, 2:3]


def _over(cache, kind: str) -> float:
    """The largest (|GPU - point reference| - |area reference - point reference|) over the
    point light's mediump tolerance, under three diffuse BRDFs."""
    P, N, cos_e = _fragments()
    shape = DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined]
    factor = cos_e if shape == "rect" else 1.0
    worst = 0.0
    for mat in (material("lambert", None), material("minnaert", None),
                material("oren_nayar", None)):
        g = Group(P, N, mat, (light(kind, **_params(kind)),))
        point = Group(P, N, mat, (light("positional", position=tuple(f32(POSITION))),))
        ref_point, tol_point = tolerance(point, MEDIUMP)
        ref_point, tol_point = ref_point * factor, tol_point * factor
        gap = np.abs(reference(g, MEDIUMP) - ref_point)
        gpu = cache.evaluate([g], "es300", "mediump")[0]
        assert np.all(np.isfinite(gpu))
        worst = max(worst, float(np.max((np.abs(gpu - ref_point) - gap)
                                        / np.maximum(tol_point, 1e-30))))
    return worst


@pytest.mark.parametrize("kind", KINDS)
def test_small_area_light_on_mediump_is_the_point_light(gl, kind):
    assert _over(ProbeCache(gl), kind) <= 1.0


def test_the_limit_catches_a_dark_emitter(gl, monkeypatch):
    """Sabotage: the sphere light's colour halved fails the check (the same comparison,
    against the point light's reference)."""
    from shadergen.lights import sphere

    original = sphere.Sphere.uniform_values.__func__  # type: ignore[attr-defined]

    def halved(cls, values, view=None):
        out = original(cls, values, view)
        out["Color"] = tuple(0.5 * c for c in out["Color"])
        return out

    monkeypatch.setattr(sphere.Sphere, "uniform_values", classmethod(halved))
    assert _over(ProbeCache(gl), "sphere") > 1.0
