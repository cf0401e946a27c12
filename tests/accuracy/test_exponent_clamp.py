"""pow's exponent clamp is part of the model: the shaders raise to clamp(exponent,
MIN_EXPONENT, MAX_EXPONENT), so the float64 references do too, and forward stays within
its derived tolerance at an exponent of 0 (Minnaert's m = 0 was 1,375 times over it,
D = x^1e-4 against the exact x^0 = 1). Past fp16's MAX_EXPONENT (16384) the clamp changes
x^ns only where x is within 1e-4 of 1, which fp16 rounds to 1: nothing to see there."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import light, material
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.tolerance import tolerance
from shadergen.glsl import CONSTANTS_BY_NAME
from shadergen.materials import _reference, blinn_phong, minnaert, phong

#: (diffuse, specular, the parameters, the module whose reference reads the exponent)
CASES = [("minnaert", None, {"diffuse_params": {"m": 0.0}}, minnaert),
         ("lambert", "phong", {"specular_params": {"ns": 0.0}}, phong),
         ("lambert", "blinn_phong", {"specular_params": {"ns": 0.0}}, blinn_phong)]


def _group(diffuse, specular, params) -> Group:
    """Random fragments under a directional light, and eight at the highlight's peak
    (L, V mirrored about N)."""
    rng = np.random.default_rng(5)
    P = rng.uniform(-1.0, 1.0, size=(248, 3)) + (0.0, 0.0, -4.0)
    N = rng.normal(size=(248, 3))
    L = np.array([0.3, 0.5, 1.0]) / np.linalg.norm([0.3, 0.5, 1.0])
    peak = np.array([[0.0, 0.0, -4.0]] * 8)
    V = -peak / np.linalg.norm(peak, axis=1, keepdims=True)
    P, N = np.vstack([P, peak]), np.vstack([N, np.tile(L + V[0], (8, 1))])
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    return Group(f32(P), N, material(diffuse, specular, **params),
                 (light("directional", direction=tuple(L)),))


def _over(cache, group, target, prec) -> float:
    ref, tol = tolerance(group, precision_of(prec))
    gpu = cache.evaluate([group], target, prec)[0]
    return float(np.max(np.abs(gpu - ref) / np.maximum(tol, 1e-30)))


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c[1] or c[0]}")
def test_forward_is_within_its_tolerance_at_a_clamped_exponent(gl, case, monkeypatch):
    diffuse, specular, params, module = case
    cache = ProbeCache(gl)
    group = _group(diffuse, specular, params)
    for target, prec in (("es300", "mediump"), ("glsl330", "highp")):
        assert _over(cache, group, target, prec) <= 1.0, (target, prec)
    # sabotage: a reference of the exact exponent is off by more than the tolerance
    monkeypatch.setattr(module, "exponent",
                        lambda value, n, precision: _reference.column(value, n))
    assert _over(cache, group, "glsl330", "highp") > 1.0


def test_the_clamp_is_the_shaders():
    """The references clamp to the library's values, per precision."""
    for prec in ("highp", "mediump"):
        low = float(CONSTANTS_BY_NAME["MIN_EXPONENT"].value(prec))
        high = float(CONSTANTS_BY_NAME["MAX_EXPONENT"].value(prec))
        got = _reference.exponent(np.array([0.0, 1.0, 1e9]), 3, prec)
        assert list(got) == [low, 1.0, high]
