"""Area lights at the edges of what their parameters accept, drawn on the GPU under every
BRDF pair, highp and es300 mediump: no NaN or Inf, no negative colour. Each geometry is
accepted by the parameter checks (the refused ones are in cases.py): emitters 1e30
long or wide, 1e30 away, radius 1e-30 or 1e6, rectangle axes of 2e-15."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import light
from shadergen.accuracy.cases import all_pairs
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache

# full tier: each case compiles a probe program per BRDF pair on two targets (20-60 s a
# case on llvmpipe)
pytestmark = pytest.mark.full

C = (0.0, 0.0, -4.0)
FAR = (0.0, 0.0, -1e30)
SQUARE = {"axis_u": (1.0, 0.0, 0.0), "axis_v": (0.0, 1.0, 0.0)}
CASES = {
    "rect 1e30 wide": ("rect", {"position": C, "axis_u": (1e30, 0, 0), "axis_v": (0, 1e30, 0)}),
    "rect_karis 1e30 wide": ("rect_karis", {"position": C, "axis_u": (1e30, 0, 0),
                                            "axis_v": (0, 1e30, 0)}),
    "rect_quad4 1e30 wide": ("rect_quad4", {"position": C, "axis_u": (1e30, 0, 0),
                                            "axis_v": (0, 1e30, 0)}),
    "rect 2e-15 wide": ("rect", {"position": C, "axis_u": (2e-15, 0, 0), "axis_v": (0, 2e-15, 0)}),
    "rect 1e30 away": ("rect", {"position": FAR, **SQUARE}),
    "rect_quad16 1e30 away": ("rect_quad16", {"position": FAR, **SQUARE}),
    "tube 2e30 long": ("tube", {"a": (-1e30, 0, -4), "b": (1e30, 0, -4), "radius": 0.1}),
    "tube_karis 2e30 long": ("tube_karis", {"a": (-1e30, 0, -4), "b": (1e30, 0, -4),
                                            "radius": 0.1}),
    "tube_quad4 2e30 long": ("tube_quad4", {"a": (-1e30, 0, -4), "b": (1e30, 0, -4),
                                            "radius": 0.1}),
    "tube radius 1e-30": ("tube", {"a": C, "b": (1, 0, -4), "radius": 1e-30}),
    "tube_quad16 radius 1e-30": ("tube_quad16", {"a": C, "b": (1, 0, -4), "radius": 1e-30}),
    "tube radius 1e6": ("tube", {"a": C, "b": (1, 0, -4), "radius": 1e6}),
    "tube_quad16 radius 1e6": ("tube_quad16", {"a": C, "b": (1, 0, -4), "radius": 1e6}),
    "tube 1e30 away": ("tube", {"a": FAR, "b": (1, 0, -1e30), "radius": 1.0}),
    "tube_quad4 1e30 away": ("tube_quad4", {"a": FAR, "b": (1, 0, -1e30), "radius": 1.0}),
    "sphere radius 1e6": ("sphere", {"position": C, "radius": 1e6}),
    "sphere_quad64 radius 1e6": ("sphere_quad64", {"position": C, "radius": 1e6}),
    "sphere 1e30 away": ("sphere", {"position": FAR, "radius": 1.0}),
    "sphere_quad4 1e30 away": ("sphere_quad4", {"position": FAR, "radius": 1.0}),
}


@pytest.mark.parametrize("name", CASES)
def test_extreme_emitter_is_finite(gl, name):
    kind, params = CASES[name]
    rng = np.random.default_rng(3)
    P = f32(np.array(C) + rng.normal(size=(32, 3)))
    N = rng.normal(size=(32, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    groups = [Group(P, N, m, (light(kind, **params),)) for m in all_pairs()]
    cache = ProbeCache(gl)
    for target, prec in (("glsl330", "highp"), ("es300", "mediump")):
        for out in cache.evaluate(groups, target, prec):
            assert np.all(np.isfinite(out)) and np.all(out >= 0.0), (target, prec)
