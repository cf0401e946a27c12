"""Error budgets from GLSL's precision rules: what a shader may be off by.

Every tolerance of the harness is built from the rules below, never fitted to
measurements. ``u`` is the unit roundoff of the precision (half an ULP of 1):
2^-24 for highp (fp32) and 2^-11 for mediump (fp16: the GLSL ES minimum is a
relative precision of 2^-10, i.e. an ULP of 2^-10 at 1). Rules (Vulkan's
precision table for GLSL.std.450, which GL drivers meet or beat):

* ``+ - *`` correctly rounded: u each; ``/`` 2.5 ULP = 5u; ``inversesqrt`` 2 ULP = 4u;
  ``sqrt`` (inherited from 1/inversesqrt) 5u;
* ``exp2``/``log2`` 3 ULP = 6u, ``log2`` absolutely 2^-21 = 8u on [0.5, 2];
  ``pow(x, y) = exp2(y log2 x)`` so its relative error is
  ln2 (8u |y| + u |log2 result|) + 6u: about 3.3e-7 y for fp32 (DESIGN.md);
* ``sin``/``cos`` 2^-11 absolute; ``acos`` (inherited from atan2, 4096 ULP) and
  ``tan`` (sin/cos) inherit: we use 2^-11 absolute per trig call for highp; for
  mediump the argument itself is only known to 2^-11 near pi/2 and each of the
  four trig calls adds that much again: 2^-9.

A composed fragment shader computes unit vectors with ``safeNormalize`` (rescale
by the largest component 5u, dot 2u relative, inversesqrt 4u, product u: 12u)
and then dots and half vectors from them (each another dot: 3 products and 2
sums relative to |a||b| = 1, plus the half vector's or the reflection's own
normalization: 12u more). So each of N, V, L is taken to be off by
``VECTOR = 32u`` of its length: that ball around the exact inputs is what the
harness explores on the float64 reference (see ``tolerance.py``). What a model
adds on top of its inputs' errors (its own divisions, pow, trig, cancellation)
is ``own_error`` below.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from shadergen.materials._reference import dot, half_vector


@dataclass(frozen=True)
class Precision:
    name: str
    #: unit roundoff
    u: float
    #: absolute error of one trig call (sin, cos, tan, acos)
    trig: float
    #: largest finite value (mediump outputs saturate there: Filament's saturateMediump)
    max: float
    #: smallest normal value: GLSL lets a GPU flush anything smaller to 0
    tiny: float

    @property
    def vector(self) -> float:
        """Relative error of a unit vector, a dot product of two of them, and the
        half vector or reflection made from them (module docstring): 32u."""
        return 32.0 * self.u

    def pow_rel(self, y: np.ndarray | float, result: np.ndarray) -> np.ndarray:
        """Relative error of pow(x, y) = exp2(y log2 x) giving ``result``."""
        with np.errstate(divide="ignore"):
            log_result = np.where(result > 0, np.abs(np.log2(np.maximum(result, 1e-300))), 0.0)
        return math.log(2.0) * (8.0 * self.u * np.abs(y) + self.u * log_result) + 6.0 * self.u


HIGHP = Precision("highp", 2.0 ** -24, 2.0 ** -11, 3.4028234663852886e38, 2.0 ** -126)
MEDIUMP = Precision("mediump", 2.0 ** -11, 2.0 ** -9, 65504.0, 2.0 ** -14)


def precision(name: str) -> Precision:
    return HIGHP if name == "highp" else MEDIUMP


def own_error(module: str, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
              V: np.ndarray, params: Mapping[str, float], value: np.ndarray,
              p: Precision) -> np.ndarray:
    """Absolute error a model's own arithmetic adds to ``value`` (its D or S at
    exact inputs), beyond what its inputs' errors cause. One reason per model."""
    u = p.u
    if module == "lambert":
        # clamp(dot(N, L)): the dot's own rounding is inside VECTOR
        return np.zeros_like(value)
    if module == "minnaert":
        # x = N.L * N.V: one product (u, raised to the power m); then pow
        m = params["m"]
        return value * (p.pow_rel(m, value) + m * u)
    if module == "oren_nayar":
        # a and b: a division and two sums each (7u); the ratio's division (5u); the
        # products and the sum (4u): 24u relative on D
        err = 24.0 * u * value
        if options.get("form") == "course":
            # c = sin(alpha) tan(beta) from acos: with trig error T per call,
            # dD <= b gamma T (2 + 2 / max(N.L, N.V))  (N.L tan(beta) <= 1, tan(beta)
            # <= 1/cos(beta) = 1/max(N.L, N.V)); the clamp of beta at 1.5703 changes D
            # only where max(N.L, N.V) < 5e-4, which that bound already covers
            s2 = params["sigma2"]
            b = 0.45 * s2 / (s2 + 0.09)
            nl, nv = dot(N, L), dot(N, V)
            big = np.maximum(np.maximum(nl, nv), 1e-30)
            err = err + np.where(nl > 0, b * p.trig * (2.0 + 2.0 / big), 0.0)
        return err
    if module == "phong":
        return value * p.pow_rel(params["ns"], value)
    if module == "blinn_phong":
        # normalization: approx 2 ops (3u); exact exp2 (6u), 3 sums, 3 products and a
        # division (5u): 14u
        option = options.get("normalization", "none")
        norm = {"none": 0.0, "approx": 3.0, "exact": 14.0}[option]
        from shadergen.materials import BlinnPhong

        factor = BlinnPhong.normalization(np.asarray(float(params["ns"])), option)
        # a pow result below the smallest normal may be flushed to 0 before the
        # normalization multiplies it
        return value * (p.pow_rel(params["ns"], value) + norm * u) + p.tiny * factor
    if module == "cook_torrance":
        # a D (or F Vis) below the smallest normal may be flushed to 0 before it is
        # multiplied by the other, at most pi / (pi alpha^2) x 0.5 / alpha
        from shadergen.materials import CookTorrance

        alpha = max(float(params["roughness"]) ** 2, CookTorrance.alpha_floor(p.name))
        err = value * _cook_torrance_rel(options, N, L, V, params, p) \
            + p.tiny * 0.5 / alpha ** 3
        if options.get("fresnel") == "exact":
            # rs = (c/eta - ct) / (c/eta + ct) cancels (F0 -> 0: ct -> c): rs and rp are
            # off by ~4u absolutely, so F = (rs^2 + rp^2)/2 by 8u sqrt(2F) + 16u^2; S is
            # pi D Vis N.L times that (the reference at F = 1, i.e. F0 = 1)
            unit_f = _unit_fresnel(N, L, V, params, options, p)
            f = np.clip(value / np.maximum(unit_f, 1e-300), 0.0, 1.0)
            err = err + unit_f * (8.0 * u * np.sqrt(2.0 * f) + 16.0 * u * u)
        return err
    raise KeyError(f"no error budget for model '{module}'")


def _unit_fresnel(N: np.ndarray, L: np.ndarray, V: np.ndarray, params: Mapping[str, float],
                  options: Mapping[str, str], p: Precision) -> np.ndarray:
    """pi D Vis N.L: Cook-Torrance's S with F = 1 (F0 = 1 gives F = 1 in both forms)."""
    from shadergen.materials import CookTorrance

    return CookTorrance.reference(N, L, V, options=options, precision=p.name,
                                  **{**params, "f0": 1.0})


def _cook_torrance_rel(options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                       V: np.ndarray, params: Mapping[str, float], p: Precision) -> np.ndarray:
    u = p.u
    from shadergen.materials import CookTorrance

    alpha = max(params["roughness"] ** 2, CookTorrance.alpha_floor(p.name))
    # Vis: two sqrt (5u), 8 products and sums, a division (5u): 20u. Fresnel:
    # Schlick 6 ops (6u); the exact equations two sqrt, three divisions, ~12 ops: 40u
    # (and an absolute part, see own_error)
    rel = 20.0 * u + (40.0 if options.get("fresnel") == "exact" else 6.0) * u
    if options.get("distribution") == "plain":
        # d = NoH^2 (a^2 - 1) + 1 cancels: NoH is off by VECTOR (lengths of N and H
        # included), so d is off by 2 VECTOR + 3u absolutely while d >= a^2 near the
        # peak: D = a^2 / (pi d^2) is off by 2 (2 VECTOR + 3u) / d relatively
        H = half_vector(L, V)
        noh = np.clip(dot(N, H), 0.0, 1.0)
        a2 = alpha * alpha
        d = noh * noh * (a2 - 1.0) + 1.0
        rel = rel + 2.0 * (2.0 * p.vector + 3.0 * u) / d + 8.0 * u
    else:
        # |N x H|^2 + (NoH a)^2: a sum of two positive terms (no cancellation, and
        # homogeneous in |N|, |H|): 6u; the division 5u, squared: 2 (11u) + u
        rel = rel + 23.0 * u
    return np.asarray(rel, dtype=np.float64)


def light_own_error(kind: str, params: Mapping[str, object], P: np.ndarray,
                    radiance: np.ndarray, p: Precision) -> np.ndarray:
    """Absolute error (n, 3) a light's own arithmetic adds to its radiance."""
    u = p.u
    if kind in ("ambient", "directional"):
        # the colour is a uniform: its float32 rounding is in the composite's budget
        return np.zeros_like(radiance)
    # point lights: toLight = position - P rounds by u (|position| + |P|), relative to
    # d that is the subtraction's condition number; d = m |toLight / m| (a division
    # 5u, dot 2u, sqrt 5u: 12u); 1 / max(d, 1 cm) 5u; (colour inv) inv 2u:
    # 2 (12u + 5u + cond u) + 2u relative on colour / d^2
    rel = 36.0 * u + 2.0 * u * subtraction_condition(params, P)
    err = np.abs(radiance) * rel[:, None]
    if kind == "spot":
        from shadergen.lights.positional import point_light
        from shadergen.lights.spot import cone_scale_offset

        _, unfactored = point_light(P, params["position"], params["color"])  # type: ignore[arg-type]
        scale, _ = cone_scale_offset(params["angle_min"], params["angle_max"])  # type: ignore[arg-type]
        # t = x scale + offset: the two roundings and those of the float32 uniforms
        # scale and offset: 4u scale (|x| <= 1, |offset| <= scale); smoothstep's slope
        # is at most 1.5, its own 4 operations 4u
        err = err + np.abs(unfactored) * (6.0 * u * scale + 4.0 * u)
    return err


def subtraction_condition(params: Mapping[str, object], P: np.ndarray) -> np.ndarray:
    """(|light position| + |P|) / d: how much toLight = position - P amplifies rounding."""
    lp = np.asarray(params["position"], dtype=np.float64)
    d = np.linalg.norm(lp - P, axis=1)
    size = np.linalg.norm(lp) + np.linalg.norm(P, axis=1)
    return np.where(d > 0, size / np.maximum(d, 1e-300), 0.0)
