"""The float64 references against independent statements of the same formulas."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shadergen.materials import BlinnPhong, CookTorrance, Lambert, Minnaert, OrenNayar, Phong, Toon
from shadergen.materials._reference import dot, power

from shadergen.lightset import light

rng = np.random.default_rng(7)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def upper(n):
    v = unit(rng.normal(size=(n, 3)))
    v[:, 2] = np.abs(v[:, 2]) + 1e-3
    return unit(v)


N = np.tile([0.0, 0.0, 1.0], (4000, 1))
L, V = upper(4000), upper(4000)


def test_oren_nayar_reference_is_the_trig_free_identity():
    """The course's acos/sin/tan formula and sin(a) tan(b) gamma = max(0, L.V - NL NV) /
    max(NL, NV) are the same function: both GLSL forms aim at one reference."""
    for s2 in (0.0, 0.3, 1.0):
        a = 1.0 - 0.5 * s2 / (s2 + 0.57)
        b = 0.45 * s2 / (s2 + 0.09)
        nl, nv = dot(N, L), dot(N, V)
        trig_free = a * nl + b * np.maximum(0.0, dot(L, V) - nl * nv) * nl / np.maximum(nl, nv)
        np.testing.assert_allclose(OrenNayar.reference(N, L, V, sigma2=s2), trig_free,
                                   rtol=1e-9, atol=1e-12)


def test_oren_nayar_limits():
    assert np.allclose(OrenNayar.reference(N, L, V, sigma2=0.0), Lambert.reference(N, L, V))
    # V = N: the projection of V vanishes, gamma = 0, D = a N.L
    a = 1.0 - 0.5 * 0.3 / 0.87
    assert np.allclose(OrenNayar.reference(N, L, N, sigma2=0.3), a * dot(N, L))
    # N.V = 0: D = a N.L + b L.V (the exact identity at NV = 0)
    Vg = unit(np.c_[rng.normal(size=(100, 2)), np.zeros(100)])
    b = 0.45 * 0.3 / 0.39
    want = a * dot(N[:100], L[:100]) + b * np.maximum(0.0, dot(L[:100], Vg))
    assert np.allclose(OrenNayar.reference(N[:100], L[:100], Vg, sigma2=0.3), want)


def test_power_convention():
    assert power(np.array([0.0]), 0.0)[0] == 0.0
    assert power(np.array([0.5]), 0.0)[0] == 1.0
    assert power(np.array([0.0]), 3.0)[0] == 0.0


def test_minnaert_and_phong_values():
    assert np.allclose(Minnaert.reference(N, L, V, m=1.0), dot(N, L) * dot(N, V))
    R = 2 * dot(N, L)[:, None] * N - L  # reflect L about N: (Rl.V)^ns = (Rv.L)^ns
    assert np.allclose(Phong.reference(N, L, V, ns=8.0), np.clip(dot(R, V), 0, 1) ** 8)


@pytest.mark.parametrize("ns", [0.0, 1.0, 8.0, 64.0])
def test_exact_blinn_phong_factor_conserves_energy(ns):
    """With the exact factor the lobe seen from V = N reflects exactly the light
    it gets: the integral over the hemisphere of S N.L is 1 (approx is within 8 %)."""
    th = np.linspace(0.0, math.pi / 2, 200001)
    lobe = np.cos(th / 2) ** ns * np.cos(th) * np.sin(th) * 2 * math.pi
    exact = BlinnPhong.normalization(np.array(ns), "exact") * np.trapezoid(lobe, th)
    approx = BlinnPhong.normalization(np.array(ns), "approx") * np.trapezoid(lobe, th)
    assert abs(exact - 1.0) < 1e-6
    assert abs(approx - 1.0) < 0.08


def test_cook_torrance_forms_share_the_reference_and_fresnel_limits():
    plain = CookTorrance.reference(N, L, V, options={"distribution": "plain"})
    filament = CookTorrance.reference(N, L, V, options={"distribution": "filament"})
    assert np.array_equal(plain, filament)
    c = np.linspace(0.0, 1.0, 101)
    for option in ("schlick", "exact"):
        for f0 in (0.02, 0.04, 0.5, 0.9):
            assert CookTorrance.fresnel(np.array([1.0]), np.array([f0]), option)[0] == \
                pytest.approx(f0)
        assert np.allclose(CookTorrance.fresnel(c, np.ones_like(c), option), 1.0)
    assert np.allclose(CookTorrance.fresnel(c[1:], np.zeros(100), "exact"), 0.0)
    # the exact option is the Fresnel equations: Rs and Rp from Snell's law
    for f0 in (0.02, 0.04, 0.5, 0.9):
        eta = (1 + math.sqrt(f0)) / (1 - math.sqrt(f0))
        ct = np.sqrt(1 - (1 - c * c) / eta ** 2)
        rs = (c - eta * ct) / (c + eta * ct)
        rp = (eta * c - ct) / (eta * c + ct)
        np.testing.assert_allclose(CookTorrance.fresnel(c, f0 * np.ones_like(c), "exact"),
                                   0.5 * (rs * rs + rp * rp), rtol=1e-12, atol=1e-15)


def test_cook_torrance_peak_at_the_alpha_floor():
    """Roughness 0 uses the model's floor: at N.H = 1 with L = V = N, D = 1/(pi a^2),
    Vis = 0.5 / (1 + 1), F = F0: S = pi D Vis F."""
    n = np.array([[0.0, 0.0, 1.0]])
    for precision in ("highp", "mediump"):
        a = CookTorrance.alpha_floor(precision)
        want = math.pi / (math.pi * a * a) * 0.25 * 0.04
        got = CookTorrance.reference(n, n, n, roughness=0.0, f0=0.04, precision=precision)
        assert got[0] == pytest.approx(want, rel=1e-12)
    # V = -L: no half vector, no reflection
    Lx = np.array([[0.6, 0.0, 0.8]])
    assert CookTorrance.reference(n, Lx, -Lx)[0] == 0.0
    assert BlinnPhong.reference(n, Lx, -Lx, ns=0.0)[0] == 0.0


def test_light_references():
    P = np.array([[0.0, 0.0, -2.0], [1.0, 0.0, -2.0], [0.0, 2.0, -2.0]])
    pos = light("positional", position=(0.0, 2.0, -2.0), color=(2.0, 2.0, 2.0))
    L, rad = pos.module.reference(P, pos.params)
    d2 = np.sum((np.array([0.0, 2.0, -2.0]) - P) ** 2, axis=1)
    assert np.allclose(rad[:2, 0], 2.0 / d2[:2])
    assert np.allclose(np.linalg.norm(L[:2], axis=1), 1.0)
    # at the fragment: no direction, the 1 cm floor
    assert np.all(L[2] == 0.0) and rad[2, 0] == pytest.approx(2.0e4)
    spot = light("spot", position=(0.0, 0.0, -1.0), direction=(0.0, 0.0, -1.0),
                 angle_min=30.0, angle_max=30.0)
    x = np.array([[2.0 * math.tan(math.radians(a)), 0.0, -3.0] for a in (29.0, 31.0)])
    _, r = spot.module.reference(x, spot.params)
    # inside the 1/1024-wide step: full light, 1/d^2 = cos^2 / 4
    assert r[0, 0] == pytest.approx(math.cos(math.radians(29.0)) ** 2 / 4.0)
    assert r[1, 0] == 0.0


def test_toon_reference_steps_at_the_edge():
    d, s = Toon.reference(np.array([0.5, 0.49999, 0.7]), np.array([0.4, 0.39, 1.0]))
    assert list(d) == pytest.approx([0.4, 0.0, 0.6]) and list(s) == [1.0, 0.0, 1.0]
