"""float64 geometry of the tube light: the capsule of directions, the reference's
quadrature nodes, and the closed forms its approximations are built on.

The capsule is the segment from A to B (length l) swept by a ball of radius r. It emits
the radiance Le = C / (pi r^2 + pi r l / 2) from its whole surface: pi r^2 + pi r l / 2
is its mean projected area (a quarter of its surface, Cauchy), so that far away,
averaged over orientations, it brings what a point light of colour C brings (C / d^2);
seen along a direction at angle theta to its axis its projection is a stadium of area
pi r^2 + 2 r l sin(theta), so a small tube brings C (pi r^2 + 2 r l sin theta) /
(pi r^2 + pi r l / 2) / d^2. At l = 0 it is the sphere light of radius r exactly.

Frame: e along the axis, u towards the axis from the fragment (at distance h from it),
w = e x u. The plane through the fragment and the axis is a mirror of the capsule, so in
the coordinates L = cos(beta) (cos(alpha) e + sin(alpha) u) + sin(beta) w the capsule
is |beta| <= beta_max(alpha), alpha between its two extremes: the half-width of the
balls at A and B (small circles) and, between the rays that touch the cylinder at its
two ends, the cylinder's tangent planes (great circles), all in closed form. A fragment
inside the capsule sees the hemisphere towards the segment's nearest point, as one
touching it (the sphere light's convention).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.params import Value

from ._area import REFERENCE_RESOLUTION, Plane, _pieces, _unit_planes, _warped, basis
from ._geometry import rows, to_camera_point

__all__ = ["Frame", "frame", "tube_nodes", "capsule_nodes", "mean_area"]


def mean_area(radius: float, length: float) -> float:
    """The capsule's mean projected area pi r^2 + pi r l / 2 (Le = colour / this)."""
    return float(np.pi * radius * radius + 0.5 * np.pi * radius * length)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...j,...j->...", a, b)


class Frame:
    """Per fragment: the axis frame (e, u, w), h, the axis coordinates xa, xb of A and B,
    the balls' directions (alpha) and half-angles (rho) and the cylinder's tangent."""

    def __init__(self, P: np.ndarray, A: np.ndarray, B: np.ndarray, radius: float) -> None:
        P = np.asarray(P, np.float64)
        n = len(P)
        d = np.asarray(B, np.float64) - np.asarray(A, np.float64)
        self.length = float(np.linalg.norm(d))
        # a = b: any axis, the capsule is the ball
        axis = d / self.length if self.length > 0.0 else np.array([1.0, 0.0, 0.0])
        self.e = np.broadcast_to(axis, (n, 3)).copy()
        rel = P - np.asarray(A, np.float64)
        tp = rel @ axis
        foot = tp[:, None] * axis - rel  # from P to its foot on the axis
        self.h = np.linalg.norm(foot, axis=1)
        spare = basis(self.e)[0]  # P on the axis: any direction at right angles
        safe = np.where(self.h > 0.0, self.h, 1.0)
        self.u = np.where((self.h > 0.0)[:, None], foot / safe[:, None], spare)
        self.w = np.cross(self.e, self.u)
        self.r = float(radius)
        self.xa, self.xb = -tp, self.length - tp
        # the segment's point nearest P, and the fragments inside the capsule
        xs = np.clip(0.0, self.xa, self.xb)
        self.q = np.hypot(self.h, xs)
        self.inside = self.q <= self.r
        self.alpha_a, self.rho_a = self._ball(self.xa)
        self.alpha_b, self.rho_b = self._ball(self.xb)
        a_near, _ = self._ball(xs)
        half = np.full(n, 0.5 * np.pi)
        # inside: the hemisphere towards the nearest point, a ball of half-angle pi / 2
        self.alpha_a = np.where(self.inside, a_near, self.alpha_a)
        self.alpha_b = np.where(self.inside, a_near, self.alpha_b)
        self.rho_a = np.where(self.inside, half, self.rho_a)
        self.rho_b = np.where(self.inside, half, self.rho_b)
        # the cylinder's part of the outline: only seen from outside its infinite tube
        self.cylinder = (~self.inside) & (self.h > self.r) & (self.length > 0.0)
        g2 = np.maximum(self.h * self.h - self.r * self.r, 0.0)
        self.g = np.sqrt(g2)
        # the ray touching the cylinder at axis coordinate x has cot(alpha) = x h / g^2
        self.cyl_lo = np.arctan2(g2, self.xb * self.h)
        self.cyl_hi = np.arctan2(g2, self.xa * self.h)
        self.lo = np.minimum(self.alpha_a - self.rho_a, self.alpha_b - self.rho_b)
        self.hi = np.maximum(self.alpha_a + self.rho_a, self.alpha_b + self.rho_b)
        self.lit = self.q > 0.0  # a fragment on the segment has no direction: unlit

    def _ball(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dist = np.hypot(self.h, x)
        s = np.where(dist > 0.0, self.r / np.where(dist > 0.0, dist, 1.0), 1.0)
        return np.arctan2(self.h, x), np.arcsin(np.clip(s, 0.0, 1.0))

    @staticmethod
    def _ball_beta(alpha: np.ndarray, centre: np.ndarray, rho: np.ndarray) -> np.ndarray:
        """The half-width in beta of a ball's cone on the meridian alpha (0 outside)."""
        delta = np.abs(alpha - centre)
        sr, sd = np.sin(rho), np.sin(np.minimum(delta, 0.5 * np.pi))
        width = np.arctan2(np.sqrt(np.maximum((sr - sd) * (sr + sd), 0.0)), np.cos(rho))
        return np.where(delta < rho, width, 0.0)

    def beta_max(self, alpha: np.ndarray) -> np.ndarray:
        """The capsule's half-width in beta on the meridians ``alpha`` (n, ...)."""
        def col(x: np.ndarray) -> np.ndarray:
            return x.reshape(x.shape + (1,) * (alpha.ndim - 1))

        ba = self._ball_beta(alpha, col(self.alpha_a), col(self.rho_a))
        bb = self._ball_beta(alpha, col(self.alpha_b), col(self.rho_b))
        on = col(self.cylinder) & (alpha >= col(self.cyl_lo)) & (alpha <= col(self.cyl_hi))
        bc = np.where(on, np.arctan2(self.r * np.sin(alpha), col(self.g)), 0.0)
        return np.maximum(np.maximum(ba, bb), bc)

    def direction(self, alpha: np.ndarray, beta: np.ndarray) -> np.ndarray:
        """L (n, ..., 3) at (alpha, beta) of the same leading shape."""
        def col(v: np.ndarray) -> np.ndarray:
            return v.reshape((v.shape[0],) + (1,) * (alpha.ndim - 1) + (3,))

        cb = np.cos(beta)[..., None]
        return (cb * (np.cos(alpha)[..., None] * col(self.e)
                      + np.sin(alpha)[..., None] * col(self.u))
                + np.sin(beta)[..., None] * col(self.w))

    def angles(self, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(alpha in [lo, lo + 2 pi), beta) of unit rows L (n, m, 3)."""
        alpha = np.arctan2(_dot(L, self.u[:, None]), _dot(L, self.e[:, None]))
        beta = np.arcsin(np.clip(_dot(L, self.w[:, None]), -1.0, 1.0))
        return self.wrap(alpha), beta

    def wrap(self, alpha: np.ndarray) -> np.ndarray:
        lo = self.lo.reshape(self.lo.shape + (1,) * (alpha.ndim - 1))
        return lo + np.mod(alpha - lo, 2.0 * np.pi)


def frame(P: np.ndarray, A: np.ndarray, B: np.ndarray, radius: float) -> Frame:
    return Frame(P, A, B, radius)


def _meet(p: np.ndarray, s: np.ndarray, c: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The two unit vectors L with p.L = s and c.L = v (p, c unit rows (n, 3)), (n, 2, 3);
    NaN rows where the circles do not meet."""
    g = _dot(p, c)
    den = 1.0 - g * g
    ok = den > 1e-14
    safe = np.where(ok, den, 1.0)
    x, y = (s - v * g) / safe, (v - s * g) / safe
    base = x[:, None] * p + y[:, None] * c
    z2 = (1.0 - _dot(base, base)) / safe
    ok &= z2 >= 0.0
    z = np.sqrt(np.where(ok, z2, 0.0))
    k = np.cross(p, c)
    out = np.stack([base + z[:, None] * k, base - z[:, None] * k], axis=1)
    return np.where(ok[:, None, None], out, np.nan)


def _alpha_cuts(f: Frame, planes: list[tuple[np.ndarray, np.ndarray]]) -> list[np.ndarray]:
    """Meridians where the beta integral is not smooth in alpha: the outline's joints,
    where each plane's level set crosses the outline or touches a meridian."""
    n = len(f.h)
    cuts = [f.lo, f.hi]
    # the cylinder's joints with the balls (outside the cylinder's tube: where the two
    # balls' widths cross)
    cuts += [np.where(f.cylinder, f.cyl_lo, f.lo), np.where(f.cylinder, f.cyl_hi, f.lo)]
    ca, cb = np.cos(f.rho_a), np.cos(f.rho_b)
    x = ca * np.cos(f.alpha_b) - cb * np.cos(f.alpha_a)
    y = ca * np.sin(f.alpha_b) - cb * np.sin(f.alpha_a)
    cross = np.arctan2(-x, y)
    for root in (cross, cross + np.pi):
        cuts.append(np.where(~f.cylinder & ~f.inside, f.wrap(root), f.lo))
    # outline pieces: (normal, level, which piece must be the widest there)
    dirs_a = np.cos(f.alpha_a)[:, None] * f.e + np.sin(f.alpha_a)[:, None] * f.u
    dirs_b = np.cos(f.alpha_b)[:, None] * f.e + np.sin(f.alpha_b)[:, None] * f.u
    safe_h = np.where(f.h > 0.0, f.h, 1.0)
    m_plus = (-f.r * f.u + f.g[:, None] * f.w) / safe_h[:, None]
    m_minus = (f.r * f.u + f.g[:, None] * f.w) / safe_h[:, None]
    pieces = [(dirs_a, ca, "a"), (dirs_b, cb, "b"), (m_plus, np.zeros(n), "c"),
              (m_minus, np.zeros(n), "c")]
    for c, v in planes:
        for p, s, which in pieces:
            L = _meet(p, s, c, v)
            alpha, beta = f.angles(np.nan_to_num(L))
            widest = f.beta_max(alpha)
            if which == "c":
                on = f.cylinder[:, None] & (alpha >= f.cyl_lo[:, None]) \
                    & (alpha <= f.cyl_hi[:, None])
            else:
                centre, rho = (f.alpha_a, f.rho_a) if which == "a" else (f.alpha_b, f.rho_b)
                own = Frame._ball_beta(alpha, centre[:, None], rho[:, None])
                on = own >= widest - 1e-12
            on &= np.isfinite(L[..., 0])
            cuts += list(np.where(on, alpha, f.lo[:, None]).T)
        # meridians tangent to the level set: (c.u(alpha))^2 = v^2 - (c.w)^2
        c1, c2, cw = _dot(c, f.e), _dot(c, f.u), _dot(c, f.w)
        rc = np.hypot(c1, c2)
        k = np.sqrt(np.maximum(v * v - cw * cw, 0.0)) / np.where(rc > 0.0, rc, 1.0)
        has = (v * v >= cw * cw) & (rc > 0.0) & (k <= 1.0)
        centre = np.arctan2(c2, c1)
        for sign in (1.0, -1.0):
            for gap in (np.arccos(np.clip(sign * k, -1.0, 1.0)),):
                for root in (centre + gap, centre - gap):
                    alpha = f.wrap(root)
                    beta_t = np.arctan2(cw, rc * np.cos(root - centre))
                    inside = np.abs(beta_t) <= f.beta_max(alpha)
                    cuts.append(np.where(has & inside, alpha, f.lo))
        # no meridian touches a level set that passes between the poles +-w (v^2 < (c.w)^2,
        # a great circle unless it holds them): on meridian alpha it lies where
        # c.u(alpha) cos(beta) + (c.w) sin(beta) = v, near a pole except within about
        # |c.w| / |c.u| of the meridians where c.u(alpha) = 0, across which it sweeps from
        # one pole to the other. Cut there, so the sweep lies at panel ends (a fragment
        # inside the capsule, whose hemisphere holds a pole, with N 3 degrees from a
        # right angle to w changed by 1.4e-6 on doubling the nodes, with the cuts by 2e-8)
        sweeps = (v * v < cw * cw) & (rc > 0.0)
        for root in (centre + 0.5 * np.pi, centre - 0.5 * np.pi):
            cuts.append(np.where(sweeps, f.wrap(root), f.lo))
    return [np.clip(cut, f.lo, f.hi) for cut in cuts]


def capsule_nodes(P: np.ndarray, N: np.ndarray, A: np.ndarray, B: np.ndarray, radius: float,
                  resolution: int = REFERENCE_RESOLUTION, planes: list[Plane] | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Directions (n, k, 3) over the capsule seen from each fragment, above the horizon
    of N, and weights (n, k) such that colour x sum_k w_k f(L_k) is Le x the integral of
    f over the capsule.

    Gauss-Legendre through lights/_area.py's sin^2 warp, twice ``resolution`` nodes per
    panel in alpha (the long direction, across a lobe's rings) and ``resolution`` per
    piece in beta: the alpha panels end at the outline's joints and
    wherever the horizon or a BRDF's plane (its ``kinks``) crosses the outline, touches
    a meridian or, passing between the poles, sweeps across the meridians; on each
    meridian the beta interval is cut at the horizon and at the planes. Inside each the integrand is smooth, so the rule converges fast
    (tests/test_tube_lights.py doubles it)."""
    f = Frame(P, A, B, radius)
    n = len(f.h)
    N = np.asarray(N, np.float64)
    unit = _unit_planes([(N, np.zeros(n)), *(planes or [])])
    lo, hi = _pieces(np.stack(_alpha_cuts(f, unit), axis=1))
    t, wt = _warped(2 * resolution)
    alpha = (lo[:, :, None] + (hi - lo)[:, :, None] * t).reshape(n, -1)
    dalpha = ((hi - lo)[:, :, None] * wt).reshape(n, -1)
    bmax = f.beta_max(alpha)
    # the part of [-beta_max, beta_max] above the horizon: N.L = R cos(beta - beta0)
    ah = np.cos(alpha) * _dot(N, f.e)[:, None] + np.sin(alpha) * _dot(N, f.u)[:, None]
    bh = np.broadcast_to(_dot(N, f.w)[:, None], ah.shape)
    beta0 = np.arctan2(bh, ah)
    up = np.hypot(ah, bh) > 0.0  # a zero normal sees no light
    blo = np.where(up, np.maximum(-bmax, beta0 - 0.5 * np.pi), 0.0)
    bhi = np.where(up, np.maximum(np.minimum(bmax, beta0 + 0.5 * np.pi), blo), 0.0)
    cuts = [blo, bhi]
    for c, v in unit[1:]:
        a1 = np.cos(alpha) * _dot(c, f.e)[:, None] + np.sin(alpha) * _dot(c, f.u)[:, None]
        b1 = np.broadcast_to(_dot(c, f.w)[:, None], a1.shape)
        rr = np.hypot(a1, b1)
        ratio = v[:, None] / np.where(rr > 0.0, rr, 1.0)
        crosses = (np.abs(ratio) < 1.0) & (rr > 0.0)
        gap = np.arccos(np.clip(ratio, -1.0, 1.0))
        mid = np.arctan2(b1, a1)
        for root in (mid + gap, mid - gap):
            root = np.mod(root + np.pi, 2.0 * np.pi) - np.pi
            cuts.append(np.where(crosses, np.clip(root, blo, bhi), blo))
    plo, phi = _pieces(np.stack(cuts, axis=2))
    v_, wv = _warped(resolution)
    beta = plo[..., None] + (phi - plo)[..., None] * v_
    wbeta = (phi - plo)[..., None] * wv
    m = beta.shape[2] * beta.shape[3]
    beta = beta.reshape(n, -1, m)
    w = dalpha[:, :, None] * wbeta.reshape(n, -1, m) * np.cos(beta)
    L = f.direction(np.broadcast_to(alpha[:, :, None], beta.shape), beta)
    scale = np.where(f.lit, 1.0 / mean_area(f.r, f.length), 0.0)
    return L.reshape(n, -1, 3), (w * scale[:, None, None]).reshape(n, -1)


def tube_nodes(P: np.ndarray, N: np.ndarray, values: Mapping[str, Value],
               view: np.ndarray | None = None, resolution: int = REFERENCE_RESOLUTION,
               planes: list[Plane] | None = None
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The tube light's reference: (directions (n, k, 3), weights (n, k), colour rows
    (n, 3)); the colour at P is colour x sum_k w_k (Kd D(L_k) + Ks S(L_k))."""
    A = np.asarray(to_camera_point(view, values["a"]))  # type: ignore[arg-type]
    B = np.asarray(to_camera_point(view, values["b"]))  # type: ignore[arg-type]
    L, w = capsule_nodes(P, N, A, B, float(values["radius"]),  # type: ignore[arg-type]
                         resolution, planes)
    return L, w, np.array(rows(values["color"], len(P)))  # type: ignore[arg-type]
