"""float64 geometry of the sphere light: its cap of directions, the quadrature nodes of
the reference, and the closed forms its approximations are built on.

A sphere of radius r and colour C at distance d emits the radiance Le = C / (pi r^2)
from its whole surface, so that far away it brings what a point light of colour C
brings (C / d^2): the solid angle of the sphere is pi r^2 / d^2 there. The distance is
dist = max(d, r) (floored at highp's MIN_EMITTER_DISTANCE, 1e-9, for a radius that rounds
to 0), and the cap's half-angle sigma has sin(sigma) = r / dist (a fragment inside the
sphere sees the hemisphere towards its centre, as one touching it). No 1 cm floor: with a
radius the irradiance is finite at every distance (colour / r^2 on the surface).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.glsl import CONSTANTS_BY_NAME
from shadergen.params import Value

from ._geometry import rows, to_camera_point, unit_or_zero

#: the distance floor where a size sets none (the GLSL's MIN_EMITTER_DISTANCE at highp)
MIN_EMITTER_DISTANCE = float(CONSTANTS_BY_NAME["MIN_EMITTER_DISTANCE"].highp)
#: Gauss-Legendre nodes per panel and direction of the reference (see :func:`cap_nodes`)
REFERENCE_RESOLUTION = 40


def basis(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit rows orthogonal to the unit rows ``a`` and to each other (Duff et al.
    2017, the branchless frame; a zero row gets the x and y axes)."""
    x, y, z = a[:, 0], a[:, 1], a[:, 2]
    s = np.where(z >= 0.0, 1.0, -1.0)
    k = -1.0 / (s + z)
    m = x * y * k
    t = np.stack([1.0 + s * x * x * k, s * m, -s * x], axis=1)
    b = np.stack([m, s + y * y * k, -y], axis=1)
    return t, b


def cap(P: np.ndarray, centre: np.ndarray, radius: float
        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(a, d, dist, s): the unit direction to the centre (0 at the centre), the distance,
    the floored distance max(d, r, MIN_EMITTER_DISTANCE) and s = sin(sigma) = r / dist,
    per fragment."""
    to_centre = np.asarray(centre, np.float64) - np.asarray(P, np.float64)
    d = np.linalg.norm(to_centre, axis=1)
    dist = np.maximum(d, max(float(radius), MIN_EMITTER_DISTANCE))
    return unit_or_zero(to_centre), d, dist, float(radius) / dist


def _gauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


#: a plane c.L = value across which an integrand is not smooth: (c (n, 3), value (n,))
Plane = tuple[np.ndarray, np.ndarray]


def _warped(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre on [0, 1] run through t = sin^2(pi v / 2): nodes t and weights dt.
    An integrand with a square-root edge at either end (a ring that touches a plane, an
    arc that ends on it) becomes smooth in v, so the rule keeps converging fast."""
    v, w = _gauss(n)
    return np.sin(0.5 * np.pi * v) ** 2, w * 0.5 * np.pi * np.sin(np.pi * v)


def _unit_planes(planes: list[Plane]) -> list[tuple[np.ndarray, np.ndarray]]:
    out = []
    for c, value in planes:
        length = np.linalg.norm(c, axis=1)
        safe = np.where(length > 0.0, length, 1.0)
        # a zero c is no plane: a level no unit vector reaches
        out.append((c / safe[:, None], np.where(length > 0.0, value / safe, 2.0)))
    return out


def _pieces(cuts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pieces between sorted cut points along the last axis (the first and last
    cuts are the ends), as (starts, ends): empty pieces last, and only as many pieces
    as some row has that are not empty (the rest cost nodes and weigh nothing)."""
    cuts = np.sort(cuts, axis=-1)
    lo, hi = cuts[..., :-1], cuts[..., 1:]
    order = np.argsort(hi - lo <= 0.0, axis=-1, kind="stable")
    lo, hi = np.take_along_axis(lo, order, -1), np.take_along_axis(hi, order, -1)
    keep = max(1, int(np.max(np.count_nonzero(hi - lo > 0.0, axis=-1), initial=1)))
    return lo[..., :keep], hi[..., :keep]


def cap_nodes(P: np.ndarray, N: np.ndarray, centre: np.ndarray, radius: float,
              resolution: int = REFERENCE_RESOLUTION, planes: list[Plane] | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """Directions (n, k, 3) over the sphere's cap seen from each fragment, above the
    horizon of N, and weights (n, k) such that colour x sum_k w_k f(L_k) is
    Le x the integral of f over the cap (zero weights at the centre: unlit, as a
    point light at the fragment).

    The cap is cut where the integrand is not smooth: the horizon N.L = 0 and the
    ``planes`` a BRDF declares (its ``kinks``). In theta (the angle from the centre)
    the panels end at every ring that touches a plane; on each ring, the arc above
    the horizon is cut where the ring crosses a plane. Each panel and sub-arc runs
    Gauss-Legendre through :func:`_warped` (``resolution`` nodes in theta, twice that
    around): the integrand is smooth inside each, so the rule converges fast
    (tests/test_area_lights.py doubles it)."""
    a, d, dist, s = cap(P, centre, radius)
    n = len(a)
    sigma = np.arcsin(np.clip(s, 0.0, 1.0))
    t, b = basis(a)
    cut = _unit_planes([(np.asarray(N, np.float64), np.zeros(n)), *(planes or [])])
    # theta panels: the rings where a plane's level set touches the ring
    edges = [np.zeros(n), sigma]
    for c, value in cut:
        beta = np.arccos(np.clip(np.einsum("ij,ij->i", c, a), -1.0, 1.0))
        psi = np.arccos(np.clip(value, -1.0, 1.0))
        for theta in (beta - psi, beta + psi, psi - beta, 2.0 * np.pi - psi - beta):
            edges.append(np.clip(theta, 0.0, sigma))
    lo, hi = _pieces(np.stack(edges, axis=1))
    u, wu = _warped(resolution)
    theta = (lo[:, :, None] + (hi - lo)[:, :, None] * u).reshape(n, -1)
    dtheta = ((hi - lo)[:, :, None] * wu).reshape(n, -1)
    cos_t, sin_t = np.cos(theta), np.sin(theta)

    def level(c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """c.L(phi) = A + B cos(phi - phi0) on every ring."""
        ca, ct, cb = (np.einsum("ij,ij->i", c, v) for v in (a, t, b))
        return cos_t * ca[:, None], sin_t * np.hypot(ct, cb)[:, None], \
            np.broadcast_to(np.arctan2(cb, ct)[:, None], cos_t.shape)

    A, B, phi0 = level(cut[0][0])
    safe_b = np.where(B > 0.0, B, 1.0)
    ratio = np.where(B > 0.0, -A / safe_b, np.where(A > 0.0, -2.0, 2.0))
    half = np.arccos(np.clip(ratio, -1.0, 1.0))  # 0: none above, pi: all of the ring
    start, span = phi0 - half, 2.0 * half
    # the arc [start, start + span] cut where it crosses each other plane
    cuts = [np.zeros_like(span), span]
    for c, value in cut[1:]:
        Aj, Bj, phij = level(c)
        safe = np.where(Bj > 0.0, Bj, 1.0)
        x = np.where(Bj > 0.0, (value[:, None] - Aj) / safe, 2.0)
        gap = np.arccos(np.clip(x, -1.0, 1.0))
        crosses = np.abs(x) < 1.0
        for root in (phij - gap, phij + gap):
            delta = np.mod(root - start, 2.0 * np.pi)
            cuts.append(np.where(crosses & (delta < span), delta, span))
    alo, ahi = _pieces(np.stack(cuts, axis=2))
    v, wv = _warped(2 * resolution)
    phi = (start[..., None, None] + alo[..., None] + (ahi - alo)[..., None] * v)
    wphi = (ahi - alo)[..., None] * wv
    m = phi.shape[2] * phi.shape[3]
    phi = phi.reshape(n, -1, m)
    w = (sin_t * dtheta)[:, :, None] * wphi.reshape(n, -1, m)
    cp, sp = np.cos(phi), np.sin(phi)
    L = (cos_t[:, :, None, None] * a[:, None, None, :]
         + sin_t[:, :, None, None] * (cp[..., None] * t[:, None, None, :]
                                      + sp[..., None] * b[:, None, None, :]))
    # Le d(omega) = C / (pi r^2) d(omega) and r = s dist: C / (pi dist^2 s^2) d(omega)
    safe_s = np.where(s > 0.0, s, 1.0)
    scale = np.where((s > 0.0) & (d > 0.0), 1.0 / (np.pi * dist * dist * safe_s * safe_s), 0.0)
    return L.reshape(n, -1, 3), (w * scale[:, None, None]).reshape(n, -1)


def sphere_nodes(P: np.ndarray, N: np.ndarray, values: Mapping[str, Value],
                 view: np.ndarray | None = None, resolution: int = REFERENCE_RESOLUTION,
                 planes: list[Plane] | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An extended light's reference: (directions (n, k, 3), weights (n, k), colour
    rows (n, 3)); the colour at P is colour x sum_k w_k (Kd D(L_k) + Ks S(L_k))."""
    centre = to_camera_point(view, values["position"])  # type: ignore[arg-type]
    L, w = cap_nodes(P, N, np.asarray(centre), float(values["radius"]),  # type: ignore[arg-type]
                     resolution, planes)
    return L, w, np.array(rows(values["color"], len(P)))  # type: ignore[arg-type]


def form_factor(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The sphere's irradiance over the point light's, E / (C / dist^2), for the cosine
    c = N.a of its centre and s = sin(sigma): c above the horizon (c >= s), the clipped
    cap's (Lagarde and de Rousiers 2014, "Moving Frostbite to PBR", eq. 18, Snyder's
    sphere form factor) across it, 0 below (c <= -s). float64, written as the formula."""
    c = np.asarray(c, np.float64)
    s = np.broadcast_to(np.asarray(s, np.float64), c.shape)
    out = np.maximum(c, 0.0)
    band = (c * c < s * s) & (s > 0.0)
    cb, sb = c[band], s[band]
    sin_t = np.sqrt(1.0 - cb * cb)
    x = np.sqrt(np.maximum(1.0 / (sb * sb) - 1.0, 0.0))
    y = np.clip(-x * cb / sin_t, -1.0, 1.0)
    q = sin_t * np.sqrt(1.0 - y * y)
    illuminance = (cb * np.arccos(y) - x * q) * sb * sb + np.arctan2(q, x)
    out[band] = np.maximum(illuminance, 0.0) / (np.pi * sb * sb)
    return out
