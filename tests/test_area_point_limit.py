"""The point-light limit of every area kind under every BRDF, on highp and mediump: an
emitter of size 1e-6 on highp, 1e-3 on mediump (fp16's normal numbers start at 6.1e-5, so
1e-6 is no size there), is the positional light at its centre, on the GPU as closely as the
positional light itself is held to its float64 reference: within the positional light's
derived tolerance (shadergen.accuracy.tolerance), beyond the one difference the float64
references themselves have (an emitter is not exactly a point). A rectangle is the point
light times its emitter's cosine; a tube is taken at a = b (a ball: a short tube's projected
area depends on the angle to its axis). Each BRDF alone, in its default variant (a pair's
colour is the sum of its two terms).

The tube's quadrature kinds were 1.1 to 2.6 times the mediump tolerance off under the
diffuse BRDFs until their ball's row width stopped squaring sin(r / d) (1.6e-7 at r = 1e-3,
d = 2.5: an fp16 subnormal with two bits left); they are now 0.04 to 0.06 of it."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import light
from shadergen.accuracy.area import brdf_materials
from shadergen.accuracy.budget import HIGHP, MEDIUMP, Precision
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.reference import reference
from shadergen.accuracy.tolerance import tolerance
from shadergen.registry import DEFAULT_REGISTRY
from tiers import full

#: target, precision and the emitter's size: the smallest the precision can hold as a size
PRECISIONS = {"highp": ("glsl330", HIGHP, 1e-6), "mediump": ("es300", MEDIUMP, 1e-3)}
POSITION = np.array([0.2, 0.5, -3.0])
KINDS = [name for name, m in DEFAULT_REGISTRY.light_forms().items()
         if getattr(m, "area_shape", "")]
#: the positional light's derived tolerance is wide on mediump (7 to 12 % of a diffuse
#: result, more than its value for a glossy one), so there the diffuse BRDFs are also held
#: to the positional light's own GPU result, within Precision.vector (32u: a unit vector L
#: and its dot product with N, where the two programs differ) of the group's largest
#: reference. Not on highp: its derived tolerance is tight already, and at r = 1e-6 the
#: quadrature's and the nearest point's own first-order term, r / d, is 32u's size
#: (shape, BRDF, precision) -> the float64 area reference's distance to the point light's,
#: with the point light's reference and tolerance: the kinds of a shape share one emitter
_REFERENCES: dict[tuple[str, str, str], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _params(kind: str, size: float) -> dict:
    shape = DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined]
    centre = tuple(f32(POSITION))
    if shape == "tube":
        return {"a": centre, "b": centre, "radius": size}
    if shape == "rect":  # facing +z, towards the fragments
        return {"position": centre, "axis_u": (size, 0.0, 0.0), "axis_v": (0.0, size, 0.0)}
    return {"position": centre, "radius": size}


def _fragments():
    rng = np.random.default_rng(11)
    P = POSITION + rng.normal(size=(64, 3))
    P[:, 2] = np.maximum(P[:, 2], POSITION[2] + 0.5)  # in front of the rectangle
    P = f32(P)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ld = (POSITION - P) / np.linalg.norm(POSITION - P, axis=1, keepdims=True)
    N = Ld + V + 0.5 * rng.normal(size=P.shape)
    return P, N / np.linalg.norm(N, axis=1, keepdims=True), -Ld[:, 2:3]


def _point(kind: str, name: str, prec: str, g: Group, cos_e: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(point reference, its tolerance, |area reference - point reference|) of ``g``."""
    shape = DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined]
    key = (shape, name, prec)
    if key not in _REFERENCES:
        p = PRECISIONS[prec][1]
        factor = cos_e if shape == "rect" else 1.0
        point = Group(g.positions, g.normals, g.material,
                      (light("positional", position=tuple(f32(POSITION))),))
        ref_point, tol_point = tolerance(point, p)
        ref_point, tol_point = ref_point * factor, tol_point * factor
        _REFERENCES[key] = (ref_point, tol_point, np.abs(reference(g, p) - ref_point))
    return _REFERENCES[key]


def _over(cache, kind: str, prec: str = "mediump") -> tuple[float, float]:
    """(the largest (|GPU - point reference| - |area reference - point reference|) over the
    point light's tolerance at ``prec``, under every BRDF alone; the largest (|GPU - the
    positional light's GPU result| - the same difference) over SHARP of the largest
    reference, over Precision.vector, under the diffuse BRDFs on mediump)."""
    target, p, size = PRECISIONS[prec]
    P, N, cos_e = _fragments()
    shape = DEFAULT_REGISTRY.light(kind).area_shape  # type: ignore[attr-defined]
    factor = cos_e if shape == "rect" else 1.0
    worst = sharp = 0.0
    for name, mat in brdf_materials(DEFAULT_REGISTRY):
        g = Group(P, N, mat, (light(kind, **_params(kind, size)),))
        point = Group(P, N, mat, (light("positional", position=tuple(f32(POSITION))),))
        ref_point, tol_point, gap = _point(kind, name, prec, g, cos_e)
        gpu, gpu_point = cache.evaluate([g, point], target, prec)
        assert np.all(np.isfinite(gpu))
        worst = max(worst, float(np.max((np.abs(gpu - ref_point) - gap)
                                        / np.maximum(tol_point, 1e-30))))
        if mat.specular is None and prec == "mediump":
            apart = np.abs(gpu - gpu_point * factor) - gap
            sharp = max(sharp, float(np.max(apart)) / (p.vector * np.max(np.abs(ref_point))))
    return worst, sharp


# mediump (es300) in the full tier: its unrolled quadratures take llvmpipe 5-50 s a kind to compile
@pytest.mark.parametrize("prec", ["highp", full("mediump")])
@pytest.mark.parametrize("kind", KINDS)
def test_small_area_light_is_the_point_light(gl, kind, prec):
    worst, sharp = _over(ProbeCache(gl), kind, prec)
    assert worst <= 1.0 and sharp <= 1.0, (worst, sharp)


@pytest.mark.parametrize("prec, scale", [("highp", 1.0 + 1e-5), ("mediump", 1.03)])
def test_the_limit_catches_a_slightly_bright_emitter(gl, monkeypatch, prec, scale):
    """Sabotage: the sphere light's colour 1e-5 too bright on highp, 3 % on mediump (the old
    tube quadrature was up to 21 % off) fails the check (the same comparisons)."""
    from shadergen.lights import sphere

    original = sphere.Sphere.uniform_values.__func__  # type: ignore[attr-defined]

    def brighter(cls, values, view=None):
        out = original(cls, values, view)
        out["Color"] = tuple(scale * c for c in out["Color"])
        return out

    monkeypatch.setattr(sphere.Sphere, "uniform_values", classmethod(brighter))
    assert max(_over(ProbeCache(gl), "sphere", prec)) > 1.0
