"""Random valid parameter values always give finite GPU output (hypothesis, seeded
profile 'ci': 100 examples, each probing 64 samples on llvmpipe through the
accuracy harness's RGBA32F probe)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import shadergen as s
from shadergen.accuracy.inputs import Group
from shadergen.accuracy.probe import ProbeCache
from shadergen.lights.rect import MIN_AXIS
from shadergen.registry import DEFAULT_REGISTRY as R
from tiers import full

#: HDR values are allowed (colours have no upper bound); 1e4 is the issue's extreme
COLOUR_MAX = 1.0e4
POSITION_MAX = 1.0e3


def _value(draw, p: s.Param):
    hi = min(p.high, COLOUR_MAX if p.low == 0.0 else POSITION_MAX)
    lo = max(p.low, -POSITION_MAX)
    number = st.one_of(st.sampled_from([lo, hi]), st.floats(lo, hi, allow_nan=False))
    if p.open_low:
        number = number.filter(lambda x: x > p.low)
    if p.components == 1:
        return draw(number)
    return tuple(draw(number) for _ in range(p.components))


def _half_axes(u: tuple, v: tuple) -> tuple[tuple, tuple]:
    """``u`` and ``v`` made a rectangle's valid half-axes: ``v`` less its part along ``u``
    (any perpendicular where that leaves nothing or too short an axis), a ``u`` shorter
    than the module's MIN_AXIS the x axis."""
    a = np.asarray(u, np.float64)
    if not np.linalg.norm(a) >= MIN_AXIS:
        a = np.array([1.0, 0.0, 0.0])
    b = np.asarray(v, np.float64)
    b = b - (b @ (a / np.linalg.norm(a))) * (a / np.linalg.norm(a))
    if not np.linalg.norm(b) > max(1e-6 * np.linalg.norm(a), MIN_AXIS):
        b = np.cross(a, [0.0, 0.0, 1.0] if abs(a[2]) < 0.9 * np.linalg.norm(a) else [1.0, 0.0, 0.0])
        b *= max(np.linalg.norm(a), 1.0) / np.linalg.norm(b)
    return tuple(map(float, a)), tuple(map(float, b))


@st.composite
def lit_groups(draw):
    diffuse = draw(st.sampled_from([None, *R.diffuse]))
    specular = draw(st.sampled_from([None, *R.specular]))
    if diffuse is None and specular is None:
        diffuse = "lambert"
    params = {}
    for role, name in (("diffuse", diffuse), ("specular", specular)):
        if name:
            params[role] = {p.name: _value(draw, p) for p in R.brdf(role, name).params}
    # toon steps a float S: never a coloured term (material() refuses it)
    toon = draw(st.booleans()) and not (specular and R.specular[specular].coloured())
    mat = s.material(diffuse, specular, toon=toon,
                     kd=_value(draw, s.Param("kd", "vec3", (0, 0, 0), 0, 1, "")),
                     ks=_value(draw, s.Param("ks", "vec3", (0, 0, 0), 0, 1, "")),
                     diffuse_params=params.get("diffuse"),
                     specular_params=params.get("specular"),
                     toon_params={p.name: _value(draw, p) for p in R.quantizers["toon"].params}
                     if toon else None)
    lights = []
    for kind in draw(st.lists(st.sampled_from(list(R.light_forms())), min_size=1, max_size=3)):
        module = R.light(kind)
        values = {p.name: _value(draw, p) for p in module.params}
        if "angle_min" in values:
            values["angle_min"], values["angle_max"] = sorted(
                (values["angle_min"], values["angle_max"]))
        if "direction" in values and not any(values["direction"]):
            values["direction"] = (0.0, 0.0, 1.0)
        if "axis_u" in values:  # a rectangle's half-axes: non-zero and perpendicular
            values["axis_u"], values["axis_v"] = _half_axes(values["axis_u"], values["axis_v"])
        lights.append(s.light(kind, **values))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    normals = rng.normal(size=(64, 3))
    positions = rng.uniform(-2, 2, size=(64, 3)) + (0, 0, -4)  # in front of the eye
    return Group(positions, normals, mat, tuple(lights))


@pytest.fixture(scope="module")
def probes(gl):
    return ProbeCache(gl)


# the ES cases in the full tier: each compiles a probe per drawn structure (25-120 s)
@pytest.mark.parametrize("target,precision", [("glsl330", "highp"), full("es300", "mediump"),
                                              full("es100", "highp")])
def test_random_valid_values_give_finite_output(probes, target, precision):
    @settings(max_examples=100)
    @given(group=lit_groups())
    def check(group):
        (colour,) = probes.evaluate([group], target, precision)
        assert np.isfinite(colour).all(), group
        assert (colour >= 0).all()
        assert math.isfinite(float(colour.max()))

    check()
