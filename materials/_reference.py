"""float64 helpers shared by the BRDF references (vectors are rows of (n, 3) arrays).

The references compute each model's exact formula; where the formula has no
value (0/0, pow(0, 0), normalize(0)), they state the limit they use, once, here
or in the model's ``reference`` docstring.
"""

from __future__ import annotations

import numpy as np

from shadergen.glsl import CONSTANTS_BY_NAME


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", np.asarray(a, np.float64), np.asarray(b, np.float64))


def unit_or_zero(v: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length; a zero row stays zero (no direction, so no light)."""
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def exponent(value: np.ndarray | float, n: int, precision: str) -> np.ndarray:
    """A pow exponent (n,) as the shaders take it: clamped to [MIN_EXPONENT, MAX_EXPONENT]
    of ``precision`` (shadergen.glsl: pow(x, 0) is undefined at x = 0, fp16 holds no larger
    exponent). The clamp is part of the model, listed in the manifest, so the reference
    takes it too, as Cook-Torrance's takes its alpha floor."""
    low, high = (float(CONSTANTS_BY_NAME[name].value(precision))
                 for name in ("MIN_EXPONENT", "MAX_EXPONENT"))
    return np.clip(column(value, n), low, high)


def half_vector(L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """normalize(L + V); 0 when V = -L (no half vector: no reflection towards V)."""
    return unit_or_zero(np.asarray(L, np.float64) + np.asarray(V, np.float64))


def power(x: np.ndarray, y: np.ndarray | float) -> np.ndarray:
    """x^y for x in [0, 1]: the exact power where x > 0, and 0 where x = 0 (the
    limit x -> 0 for y > 0; at y = 0 the edge of the lobe stays dark too)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.broadcast_to(np.asarray(y, dtype=np.float64), x.shape)
    out = np.zeros_like(x)
    pos = x > 0
    out[pos] = np.power(x[pos], y[pos])
    return out


def column(value: np.ndarray | float, n: int) -> np.ndarray:
    """A parameter (scalar or one value per sample) as n float64 values."""
    return np.broadcast_to(np.asarray(value, dtype=np.float64), (n,))


def lobe_planes(N: np.ndarray, V: np.ndarray, width: np.ndarray | float
                ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Where an integral of a peaked lobe over L is cut (a BRDF's ``kinks``): the rings
    around the mirror direction R = 2 N (N.V) - V at 1 and 3 lobe widths (radians),
    so that the peak lies inside panels of its own size."""
    N, V = np.asarray(N, np.float64), np.asarray(V, np.float64)
    R = 2.0 * N * dot(N, V)[:, None] - V
    w = column(width, len(N))
    return [(R, np.cos(np.minimum(k * w, np.pi))) for k in (1.0, 3.0)]


def half_vector_planes(N: np.ndarray, V: np.ndarray, width: np.ndarray | float
                       ) -> list[tuple[np.ndarray, np.ndarray]]:
    """:func:`lobe_planes` for a lobe in H = normalize(L + V), with the cuts its shape in L
    asks for. L = 2 (V.H) H - V turns H's cone of ``width`` into an ellipse about R:
    ``width`` along the plane of incidence but (V.H) x ``width`` across it (V.H is N.V at
    the peak), eight times narrower at a grazing N.V = 0.12. So the integral is also cut
    along the ellipse's long axis, the plane of incidence (N x V).L = 0, which puts the
    peak at the end of the pieces on either side, where the rule's nodes crowd, and by a
    ring at its narrow width N.V x ``width`` (where N.V < 2/3), so that its core lies in
    panels of its own size. Without these cuts a Cook-Torrance peak at N.V = 0.12 on a
    large emitter changed by 2e-3 (sphere), 4e-4 (tube), 2e-2 (rectangle) on doubling the
    nodes; with the plane alone by up to 2e-5 (sphere) and 4e-6 (rectangle)."""
    N, V = np.asarray(N, np.float64), np.asarray(V, np.float64)
    nv = np.clip(dot(N, V), 0.0, 1.0)
    # a ring close to the lobe's own first ring would only cost nodes: no ring there (a
    # zero normal is no plane)
    R = np.where((nv < 2.0 / 3.0)[:, None], 2.0 * N * nv[:, None] - V, 0.0)
    ring = (R, np.cos(np.minimum(nv * column(width, len(N)), np.pi)))
    incidence = unit_or_zero(np.cross(N, V))
    return [*lobe_planes(N, V, width), ring, (incidence, np.zeros(len(N)))]
