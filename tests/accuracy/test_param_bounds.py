"""Every BRDF parameter at the ends of its range (and just inside the low end), in every
formula variant, under each point-light kind, on highp and mediump: forward within its
derived tolerance of the float64 reference at fragments whose normals face every way
(a view below the horizon is what an interpolated normal gives at a silhouette).

The sweep is the registry's (parameters, ranges and variants are read, not listed). It
found two faults the catalogue's cases did not: Minnaert at m = 0 (1,375x its tolerance:
the reference ignored the exponent floor) and Oren-Nayar's trig-free form with N.V < 0
(8,470x: it took L.V for the grazing view's)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from shadergen import light, material
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.tolerance import tolerance
from shadergen.registry import DEFAULT_REGISTRY


def _values(p) -> list[float]:
    """The ends of a float parameter's range, and a millionth of it above the low end."""
    span = p.high - p.low if math.isfinite(p.high - p.low) else 1.0
    out = [v for v in (p.low, p.high, p.low + 1e-6 * span)
           if math.isfinite(v) and not (p.open_low and v == p.low)]
    return sorted(set(out))


def _materials():
    out = []
    for role, table in (("diffuse", DEFAULT_REGISTRY.diffuse),
                        ("specular", DEFAULT_REGISTRY.specular)):
        for name, module in table.items():
            variants = [None] + [{axis: o} for axis, choices in module.options.items()
                                 for o in choices[1:]]
            for p in module.params:
                if p.glsl_type != "float":
                    continue
                for v in _values(p):
                    for options in variants:
                        label = f"{name}-{p.name}={v:g}" + (f"-{options}" if options else "")
                        if role == "diffuse":
                            out.append((label, dict(diffuse=name, specular=None,
                                                    diffuse_params={p.name: v},
                                                    diffuse_options=options)))
                        else:
                            out.append((label, dict(diffuse="lambert", specular=name,
                                                    specular_params={p.name: v},
                                                    specular_options=options)))
    return out


MATERIALS = _materials()
LIGHTS = (("directional", {"direction": (0.3, 0.5, 1.0)}),
          ("positional", {"position": (0.5, 1.0, -2.0)}),
          ("spot", {"position": (0.0, 2.0, -3.0), "direction": (0.0, -1.0, -0.3),
                    "angle_min": 20.0, "angle_max": 40.0}))


@pytest.fixture(scope="module")
def cache(gl):
    return ProbeCache(gl)


@pytest.mark.parametrize("label, mat", MATERIALS, ids=[m[0] for m in MATERIALS])
def test_parameter_bounds_are_within_tolerance(cache, label, mat):
    rng = np.random.default_rng(2)
    P = f32(rng.uniform(-1.0, 1.0, size=(128, 3)) + (0.0, 0.0, -4.0))
    N = rng.normal(size=(128, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    assert np.any(np.einsum("ij,ij->i", N, V) < 0.0)  # views below the horizon are sampled
    m = material(mat["diffuse"], mat["specular"],
                 **{k: v for k, v in mat.items() if k not in ("diffuse", "specular")})
    for kind, params in LIGHTS:
        group = Group(P, N, m, (light(kind, **params),))
        for target, prec in (("glsl330", "highp"), ("es300", "mediump")):
            ref, tol = tolerance(group, precision_of(prec))
            gpu = cache.evaluate([group], target, prec)[0]
            assert np.all(np.isfinite(gpu)), (kind, prec)
            over = float(np.max(np.abs(gpu - ref) / np.maximum(tol, 1e-30)))
            assert over <= 1.0, (kind, prec, over)
