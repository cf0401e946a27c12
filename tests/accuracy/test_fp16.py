"""The mediump forms emulated in numpy float16: llvmpipe lowers only part of a
mediump shader to fp16, so the fp16-only hazards are also checked here, op by op.

Every intermediate is rounded to float16 as a GPU with fp16 ALUs would; the
tolerance is the same rule the harness uses for mediump (u = 2^-11 per op).
"""

from __future__ import annotations

import numpy as np

from shadergen.compose import GUARDS

h = np.float16
U = 2.0 ** -11


def g(name: str) -> np.float16:
    return h(float(GUARDS[name][1]))


def safe_normalize_fp16(v: np.ndarray) -> np.ndarray:
    """templates/common_mediump.glsl, every operation in float16."""
    v = v.astype(h)
    m = np.maximum(np.max(np.abs(v), axis=1), g("MIN_MAGNITUDE")).astype(h)
    u = (v / m[:, None]).astype(h)
    d = np.sum(u * u, axis=1, dtype=h)
    return (u * (h(1) / np.sqrt(np.maximum(d, h(1)))).astype(h)[:, None]).astype(h)


def test_safe_normalize_fp16_holds_any_length_fp16_can():
    rng = np.random.default_rng(3)
    d = rng.normal(size=(2000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    with np.errstate(over="ignore"):
        for length in (1e-4, 1e-3, 1.0, 300.0, 1e4, 3e4):
            n = safe_normalize_fp16(d * length).astype(np.float64)
            assert np.all(np.isfinite(n))
            # 12 roundings of u each: the harness's unit-vector budget
            assert np.max(np.abs(np.linalg.norm(n, axis=1) - 1.0)) <= 12 * U
            # the form it replaced overflows: dot(v, v) = inf past 256, so v * 0 = 0
            v = (d * length).astype(h)
            old = v * (h(1) / np.sqrt(np.maximum(np.sum(v * v, axis=1, dtype=h),
                                                 h(6.2e-5))))[:, None]
            if length > 256:
                assert np.all(np.linalg.norm(old.astype(np.float64), axis=1) < 0.5)
    assert np.all(safe_normalize_fp16(np.zeros((1, 3))) == 0)


def radiance_fp16(d: np.ndarray, color: float) -> np.ndarray:
    """lights/positional_mediump.glsl's falloff in float16: min((c inv) inv, MAX_VALUE)."""
    inv = (h(1) / np.maximum(d.astype(h), g("MIN_DISTANCE"))).astype(h)
    with np.errstate(over="ignore"):
        r = ((h(color) * inv).astype(h) * inv).astype(h)
    return np.minimum(r, g("MAX_VALUE"))


def test_point_light_falloff_fp16_stays_finite_and_close():
    d = np.geomspace(1e-3, 3e4, 4000)
    for color in (1.0, 1e4):
        r = radiance_fp16(d, color).astype(np.float64)
        assert np.all(np.isfinite(r))
        want = np.minimum(color / np.maximum(d, 0.01) ** 2, float(GUARDS["MAX_VALUE"][1]))
        # relative: the division 5u, two products 2u, and d's own rounding (u) twice;
        # values below fp16's smallest normal may flush
        ok = np.abs(r - want) <= 9 * U * want + 2.0 ** -14
        assert ok.all(), (d[~ok][:3], r[~ok][:3], want[~ok][:3])


def test_exact_blinn_phong_factor_fp16_up_to_max_exponent():
    ns = np.geomspace(1e-4, float(GUARDS["MAX_EXPONENT"][1]), 500).astype(h)
    with np.errstate(over="raise"):
        ratio = ((ns + h(2)) / (np.exp2(h(-0.5) * ns) + ns)).astype(h)
        f = (ratio * (ns + h(4)) * h(0.039788736)).astype(h)
    n = ns.astype(np.float64)
    want = (n + 2) * (n + 4) / (8 * np.pi * (2 ** (-n / 2) + n))
    assert np.all(np.isfinite(f))
    assert np.all(np.abs(f - want) <= 12 * U * want)
