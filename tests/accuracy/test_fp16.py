"""What mediump pairs compute, emulated in numpy float16: llvmpipe lowers only part of a
mediump shader to fp16, so the fp16-only hazards are also checked here, op by op.

Every intermediate is rounded to float16 as a GPU with fp16 ALUs would, in the order
the GLSL writes it; the tolerance is the same rule the harness uses for mediump
(u = 2^-11 per op). Each emulation names the file whose code it follows.
"""

from __future__ import annotations

import numpy as np
import pytest

from shadergen.glsl import CONSTANTS_BY_NAME

h = np.float16
U = 2.0 ** -11
FP16_MAX = float(np.finfo(np.float16).max)


def g(name: str) -> np.float16:
    return h(float(CONSTANTS_BY_NAME[name].value("mediump")))


def dot16(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """dot(a, b) of rows, each product and sum rounded."""
    p = (a * b).astype(h)
    return ((p[:, 0] + p[:, 1]).astype(h) + p[:, 2]).astype(h)


def cross16(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    def c(i: int, j: int) -> np.ndarray:
        return ((a[:, i] * b[:, j]).astype(h) - (a[:, j] * b[:, i]).astype(h)).astype(h)

    return np.stack([c(1, 2), c(2, 0), c(0, 1)], axis=1)


def saturate(x: np.ndarray) -> np.ndarray:
    return np.clip(x, h(0), h(1)).astype(h)


def safe_normalize_fp16(v: np.ndarray) -> np.ndarray:
    """templates/library/safe_normalize_mediump.glsl, every operation in float16."""
    v = v.astype(h)
    m = np.maximum(np.max(np.abs(v), axis=1), g("MIN_MAGNITUDE")).astype(h)
    u = (v / m[:, None]).astype(h)
    d = dot16(u, u)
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
        want = np.minimum(color / np.maximum(d, 0.01) ** 2, float(g("MAX_VALUE")))
        # relative: the division 5u, two products 2u, and d's own rounding (u) twice;
        # values below fp16's smallest normal may flush
        ok = np.abs(r - want) <= 9 * U * want + 2.0 ** -14
        assert ok.all(), (d[~ok][:3], r[~ok][:3], want[~ok][:3])


def pow16(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """GLSL's pow(x, y) = exp2(y log2 x), each step in float16."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return np.exp2((y * np.log2(x.astype(h)).astype(h)).astype(h)).astype(h)


def exponent_fp16(ns: np.ndarray) -> np.ndarray:
    """materials/phong.glsl and blinn_phong.glsl: clamp(ns, MIN_EXPONENT, MAX_EXPONENT)."""
    with np.errstate(over="ignore"):
        return np.clip(ns.astype(h), g("MIN_EXPONENT"), g("MAX_EXPONENT")).astype(h)


def test_shininess_fp16_stays_finite_over_the_parameter_range():
    """ns is a float32 uniform up to 1e6, which is inf in fp16: pow(1, inf) and
    pow(0, inf) would be 0 * inf = NaN inside exp2. The clamp keeps both defined."""
    from shadergen.materials import Phong

    high = Phong.params_by_name()["ns"].high
    ns = np.array([0.0, 1e-6, 1.0, 32.0, 1e4, 6e4, high])
    x = np.array([0.0, 2.0 ** -20, 0.5, 1.0 - 2.0 ** -11, 1.0])
    e = exponent_fp16(ns)
    assert np.all(np.isfinite(e)) and np.all(e > 0)
    for xi in x:
        s = pow16(np.full(len(e), xi), e).astype(np.float64)
        assert np.all(np.isfinite(s)) and np.all((0 <= s) & (s <= 1)), (xi, s)
    with np.errstate(over="ignore"):
        assert np.isnan(pow16(np.array([1.0]), np.array([high], dtype=h)))[0]


def blinn_phong_exact_norm_fp16(ns: np.ndarray) -> np.ndarray:
    """materials/blinn_phong_exact.glsl's factor:
    (ns + 2) / (exp2(-0.5 ns) + ns) * (ns + 4) * (INV_PI / 8)."""
    ns = ns.astype(h)
    c = (g("INV_PI") / h(8)).astype(h)
    ratio = ((ns + h(2)).astype(h) / (np.exp2((h(-0.5) * ns).astype(h)).astype(h) + ns)
             .astype(h)).astype(h)
    return ((ratio * (ns + h(4)).astype(h)).astype(h) * c).astype(h)


def test_exact_blinn_phong_factor_fp16_up_to_max_exponent():
    ns = np.geomspace(1e-4, float(g("MAX_EXPONENT")), 500).astype(h)
    with np.errstate(over="raise"):
        f = blinn_phong_exact_norm_fp16(ns).astype(np.float64)
    n = ns.astype(np.float64)
    want = (n + 2) * (n + 4) / (8 * np.pi * (2 ** (-n / 2) + n))
    assert np.all(np.isfinite(f))
    # 8 roundings and the exp2 (6u), INV_PI's own rounding (u)
    assert np.all(np.abs(f - want) <= 15 * U * want)
    with np.errstate(over="ignore"):
        # the product it avoids: (ns + 2)(ns + 4) overflows fp16 past ns = 252
        assert np.isinf(((ns[-1] + h(2)) * (ns[-1] + h(4))).astype(h))


def ggx_pi_d_fp16(N: np.ndarray, H: np.ndarray, alpha: np.ndarray, form: str) -> np.ndarray:
    """materials/cook_torrance_filament.glsl or cook_torrance_plain.glsl's pi D."""
    if form == "filament":
        nxh = cross16(N, H)
        a = (dot16(N, H) * alpha).astype(h)
        s = (dot16(nxh, nxh) + (a * a).astype(h)).astype(h)
        k = (alpha / np.maximum(s, (alpha * alpha).astype(h))).astype(h)
    else:
        noh = dot16(N, H)
        a2 = (alpha * alpha).astype(h)
        d = (((noh * noh).astype(h) * (a2 - h(1)).astype(h)).astype(h) + h(1)).astype(h)
        k = (alpha / np.maximum(d, a2)).astype(h)
    return (k * k).astype(h)


def schlick_fp16(voh: np.ndarray, f0: np.float16) -> np.ndarray:
    """materials/cook_torrance_schlick.glsl."""
    x = (h(1) - voh).astype(h)
    x2 = (x * x).astype(h)
    p = ((((h(1) - f0).astype(h) * x2).astype(h) * x2).astype(h) * x).astype(h)
    return (f0 + p).astype(h)


def cook_torrance_fp16(N: np.ndarray, L: np.ndarray, V: np.ndarray, roughness: float,
                       f0: float, form: str) -> np.ndarray:
    """materials/cook_torrance.glsl (and cook_torrance_view.glsl's GGX view terms and
    smithVisNoL) with Schlick's Fresnel, op by op in float16."""
    N, L, V = N.astype(h), L.astype(h), V.astype(h)
    H = safe_normalize_fp16((L + V).astype(h))
    r = h(roughness)
    # cookTorranceView
    alpha = np.maximum((r * r).astype(h), g("MIN_GGX_ALPHA")).astype(h)
    a2 = (alpha * alpha).astype(h)
    nov = saturate(dot16(N, V))
    smith_v = np.sqrt((((nov - (a2 * nov).astype(h)).astype(h) * nov).astype(h) + a2)
                      .astype(h)).astype(h)
    # cookTorrance (smithVisNoL of cook_torrance_view.glsl for vis_nol)
    nol = saturate(dot16(N, L))
    noh = dot16(N, H)
    voh = dot16(V, H)
    lambda_l = (nov * np.sqrt((((nol - (a2 * nol).astype(h)).astype(h) * nol).astype(h) + a2)
                              .astype(h)).astype(h)).astype(h)
    total = ((nol * smith_v).astype(h) + lambda_l).astype(h)
    vis_nol = ((h(0.5) * nol).astype(h) / np.maximum(total, g("MIN_DIVISOR"))).astype(h)
    with np.errstate(over="ignore"):
        s = ((schlick_fp16(saturate(voh), h(f0)) * vis_nol).astype(h)
             * ggx_pi_d_fp16(N, H, alpha, form)).astype(h)
    s = np.minimum(s, g("MAX_VALUE"))
    return np.where(np.minimum(noh, voh) > 0, s, h(0))


def _stiff_directions() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """N = +z; V and L from along N to past the horizon, the mirror direction, V = -L."""
    theta = np.radians([0.0, 1e-3, 30.0, 60.0, 85.0, 89.9, 89.99, 90.0, 90.01, 120.0])
    phi = np.radians([0.0, 90.0, 180.0])
    dirs = np.array([[np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)]
                     for t in theta for p in phi])
    i, j = np.meshgrid(np.arange(len(dirs)), np.arange(len(dirs)))
    V, L = dirs[i.ravel()], dirs[j.ravel()]
    mirror = V * np.array([-1.0, -1.0, 1.0])
    V, L = np.concatenate([V, V, V]), np.concatenate([L, mirror, -V])
    return np.tile([0.0, 0.0, 1.0], (len(V), 1)), L, V


@pytest.mark.parametrize("form", ["filament", "plain"])
def test_cook_torrance_fp16_is_finite_at_every_stiff_input(form):
    """A grazing view of a smooth mirror takes F Vis N.L pi D past 65504; F Vis first
    (both bounded) leaves no factor 0 when the product overflows, and min() stops it."""
    N, L, V = _stiff_directions()
    for roughness in (0.0, 0.01, 0.089, 0.3, 1.0):
        for f0 in (0.0, 0.04, 1.0):
            s = cook_torrance_fp16(N, L, V, roughness, f0, form).astype(np.float64)
            assert np.all(np.isfinite(s)), (roughness, f0)
            assert np.all((0 <= s) & (s <= FP16_MAX)), (roughness, f0)


@pytest.mark.parametrize("form", ["filament", "plain"])
def test_ggx_pi_d_fp16_peak_fits(form):
    """pi D is at most 1 / alpha^2 (15938 at fp16's alpha floor); the plain form as
    (alpha / d)^2: alpha^2 / d^2 would underflow d^2 to 0 at the peak."""
    alpha = g("MIN_GGX_ALPHA")
    N = np.array([[0.0, 0.0, 1.0]])
    d = ggx_pi_d_fp16(N, N, alpha, form).astype(np.float64)
    assert np.isfinite(d).all()
    assert abs(d[0] - 1.0 / float(alpha) ** 2) <= 8 * U * d[0]
    a2 = (alpha * alpha).astype(h)
    with np.errstate(divide="ignore"):
        assert np.isinf((a2 / (a2 * a2).astype(h)).astype(h))


def cook_torrance_same_inputs(N: np.ndarray, L: np.ndarray, V: np.ndarray,
                              roughness: float, f0: float, form: str) -> np.ndarray:
    """cook_torrance_fp16's formula in float64 on the same fp16 inputs (N, L, V and the
    fp16 half vector): what the fp16 arithmetic alone changes."""
    N, L, V = (x.astype(h).astype(np.float64) for x in (N, L, V))
    H = safe_normalize_fp16((L + V).astype(h)).astype(np.float64)
    alpha = max(float(h(roughness)) ** 2, float(g("MIN_GGX_ALPHA")))
    a2 = alpha * alpha
    dot = lambda a, b: np.einsum("ij,ij->i", a, b)  # noqa: E731
    nov, nol = np.clip(dot(N, V), 0, 1), np.clip(dot(N, L), 0, 1)
    noh, voh = dot(N, H), dot(V, H)
    total = nol * np.sqrt((nov - a2 * nov) * nov + a2) + nov * np.sqrt((nol - a2 * nol) * nol + a2)
    vis_nol = 0.5 * nol / np.maximum(total, 1e-300)
    x = 1.0 - np.clip(voh, 0, 1)
    F = f0 + (1.0 - f0) * x ** 5
    if form == "filament":
        nxh = np.cross(N, H)
        k = alpha / (dot(nxh, nxh) + (noh * alpha) ** 2)
    else:
        k = alpha / np.maximum(noh * noh * (a2 - 1.0) + 1.0, a2)
    return np.where((noh > 0) & (voh > 0), F * vis_nol * k * k, 0.0)


@pytest.mark.parametrize("form", ["filament", "plain"])
def test_cook_torrance_fp16_arithmetic_is_close(form):
    """Lit, well-conditioned samples (N.L, N.V >= 0.2, rough enough that the lobe is
    not sharper than fp16 resolves): the fp16 arithmetic against the same formula in
    float64 on the same inputs, within the harness's per-op rule."""
    rng = np.random.default_rng(7)
    n = 4000
    N = np.tile([0.0, 0.0, 1.0], (n, 1))

    def hemisphere(size: int) -> np.ndarray:
        v = rng.normal(size=(size, 3))
        v[:, 2] = np.abs(v[:, 2])
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        return v

    L, V = hemisphere(n), hemisphere(n)
    keep = (L[:, 2] >= 0.2) & (V[:, 2] >= 0.2)
    N, L, V = N[keep], L[keep], V[keep]
    for roughness in (0.5, 0.7, 1.0):
        alpha = roughness ** 2
        got = cook_torrance_fp16(N, L, V, roughness, 0.04, form).astype(np.float64)
        want = cook_torrance_same_inputs(N, L, V, roughness, 0.04, form)
        # Vis 20u, Schlick 6u, pi D 23u (budget.py); |N x H|^2 rounds absolutely by 2u
        # |N x H|, at most u / alpha of its sum, twice in k^2; the plain form's d cancels:
        # d = NoH^2 (alpha^2 - 1) + 1 is off by 4u absolutely, k^2 by 8u / d
        # relative on pi D (d >= alpha^2); values below fp16's smallest normal may flush
        rel = 49 * U + (2 * U / alpha if form == "filament" else 8 * U / alpha ** 2)
        err = np.abs(got - want)
        ok = err <= rel * want + 2.0 ** -14 * 0.5 / alpha ** 3
        assert ok.all(), (roughness, (err / np.maximum(want, 1e-30))[~ok][:5])


#: the GLSL each emulation above follows, statement by statement: when a file changes,
#: its emulation has to change with it
EMULATED = {
    "templates/library/safe_normalize_mediump.glsl": (
        "vec3 u = v / max(max(max(a.x, a.y), a.z), MIN_MAGNITUDE);",
        "return u * inversesqrt(max(dot(u, u), 1.0));"),
    "lights/positional_mediump.glsl": (
        "float inv = 1.0 / max(dot(safeNormalize(toLight), toLight), MIN_DISTANCE);",
        "return min(color * inv * inv, MAX_VALUE);"),
    "materials/phong.glsl": ("clamp(ns, MIN_EXPONENT, MAX_EXPONENT)",),
    "materials/blinn_phong.glsl": ("clamp(ns, MIN_EXPONENT, MAX_EXPONENT)",),
    "materials/blinn_phong_exact.glsl": (
        "float norm = (ns + 2.0) / (exp2(-0.5 * ns) + ns) * (ns + 4.0) * (INV_PI / 8.0);",),
    "materials/cook_torrance_view.glsl": (
        "float alpha = max(roughness * roughness, MIN_GGX_ALPHA);",
        "float a2 = alpha * alpha;",
        "float NoV = saturate(dot(N, V));",
        "return CookTorranceView(alpha, a2, NoV, sqrt((NoV - a2 * NoV) * NoV + a2));",
        "float lambdaL = view.NoV * sqrt((NoL - view.a2 * NoL) * NoL + view.a2);",
        "return 0.5 * NoL / max(NoL * view.smithV + lambdaL, MIN_DIVISOR);"),
    "materials/cook_torrance.glsl": (
        "float visNoL = smithVisNoL(saturate(dot(N, L)), view);",
        "float S = min(fresnel(saturate(VoH), f0) * visNoL * ggxPiD(N, H, view.alpha), "
        "MAX_VALUE);",
        "return min(NoH, VoH) > 0.0 ? S : 0.0;"),
    "materials/cook_torrance_filament.glsl": (
        "vec3 NxH = cross(N, H);",
        "float a = dot(N, H) * alpha;",
        "float k = alpha / max(dot(NxH, NxH) + a * a, alpha * alpha);",
        "return k * k;"),
    "materials/cook_torrance_plain.glsl": (
        "float k = alpha / max(NoH * NoH * (a2 - 1.0) + 1.0, a2);",
        "return k * k;"),
    "materials/cook_torrance_schlick.glsl": (
        "float x = 1.0 - VoH;",
        "return f0 + (1.0 - f0) * (x * x) * (x * x) * x;"),
}


@pytest.mark.parametrize("path", sorted(EMULATED))
def test_the_emulated_glsl_is_the_current_glsl(path):
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    source = " ".join((root / path).read_text(encoding="utf-8").split())
    for statement in EMULATED[path]:
        assert statement in source, f"{path} no longer has `{statement}`: update its emulation"
