"""float64 geometry of the rectangle light: its frame, the quadrature nodes of the
reference, and the closed form (Lambert's edge sum) its accurate kind is built on.

A rectangle of centre c and half-axes u, v (perpendicular) emits Le = C / A,
A = 4 |u x v|, from the side u x v points to, and nothing from the other side: far
away and face on it subtends A / d^2 and brings C / d^2, what a point light of colour
C brings (seen at an angle t from its normal, C cos(t) / d^2, a Lambertian emitter).

The reference integrates over the rectangle clipped by the fragment's horizon (a
convex polygon, at most 5 vertices) in polar coordinates about the foot F of the
fragment on the rectangle's plane: at height h, a point at distance rho from F is seen
at theta = atan(rho / h) from the plane's normal, and d(omega) = sin(theta) d(theta)
d(phi). The phi panels end at the polygon's vertices (where the ray from F leaves by
another edge) and where a BRDF's kink cone is tangent to the rays; each ray's theta
interval is cut where it crosses a kink. Gauss-Legendre on each piece (through the
sin^2 warp of lights/_area.py) then converges fast (tests/test_rect_lights.py doubles
the resolution).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shadergen.params import Value
from shadergen.spaces import to_camera_vector

from ._area import Plane, _pieces, _unit_planes, _warped
from ._geometry import rows, to_camera_point

#: largest |cos| between the two half-axes: past it they are no rectangle
MAX_AXES_COSINE = 1.0e-3
#: the reference's nodes per phi panel are its resolution / PHI_SHARE (rect_nodes)
PHI_SHARE = 1


def frame(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(e1, e2, m, area): the unit axis along u, the in-plane axis after it, the unit
    normal of the emitting side (u x v) and the area 4 |u x v|."""
    u, v = np.asarray(u, np.float64), np.asarray(v, np.float64)
    n = np.cross(u, v)
    area = 4.0 * float(np.linalg.norm(n))
    m = n / np.linalg.norm(n)
    e1 = u / np.linalg.norm(u)
    return e1, np.cross(m, e1), m, area


def corners(centre: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The four corners (4, 3), counter-clockwise seen from the emitting side."""
    c, u, v = (np.asarray(x, np.float64) for x in (centre, u, v))
    return np.array([c - u - v, c + u - v, c + u + v, c - u + v])


def _cross2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _wrap(x: np.ndarray) -> np.ndarray:
    return np.mod(x + np.pi, 2.0 * np.pi) - np.pi


def clipped_polygon(P: np.ndarray, N: np.ndarray, centre: np.ndarray, u: np.ndarray,
                    v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rectangle clipped by each fragment's horizon N.(X - P) >= 0, as candidate
    vertices (n, 8, 3) relative to P, in order around the polygon, and which of them
    are vertices (n, 8): corner k, then where edge k crosses the horizon."""
    p = corners(centre, u, v)[None, :, :] - np.asarray(P, np.float64)[:, None, :]
    g = np.einsum("nkj,nj->nk", p, np.asarray(N, np.float64))
    q, gq = np.roll(p, -1, axis=1), np.roll(g, -1, axis=1)
    crosses = g * gq < 0.0
    t = np.where(crosses, g / np.where(crosses, g - gq, 1.0), 0.0)
    cut = p + t[..., None] * (q - p)
    verts = np.stack([p, cut], axis=2).reshape(len(p), 8, 3)
    keep = np.stack([g >= 0.0, crosses], axis=2).reshape(len(p), 8)
    return verts, keep


def form_factor(P: np.ndarray, N: np.ndarray, centre: np.ndarray, u: np.ndarray,
                v: np.ndarray) -> np.ndarray:
    """The integral of N.L over the rectangle above the horizon, seen from its emitting
    side (n,): Lambert's edge sum, 1/2 sum_i angle(p_i, p_i+1) N.unit(p_i x p_i+1) over
    the clipped polygon's vertices p_i (Heitz et al. 2016, the cosine case of linearly
    transformed cosines). 0 behind the rectangle (one-sided). float64, as the formula."""
    _, _, m, _ = frame(u, v)
    h = np.einsum("nj,j->n", np.asarray(P, np.float64) - np.asarray(centre, np.float64), m)
    verts, keep = clipped_polygon(P, N, centre, u, v)
    out = np.zeros(len(verts))
    for i in range(len(verts)):
        poly = verts[i][keep[i]]
        if h[i] <= 0.0 or len(poly) < 3:
            continue
        a = poly / np.linalg.norm(poly, axis=1, keepdims=True)
        b = np.roll(a, -1, axis=0)
        c = np.cross(a, b)
        s = np.linalg.norm(c, axis=1)
        angle = np.arctan2(s, np.einsum("ij,ij->i", a, b))
        # counter-clockwise seen from the front is clockwise seen from P: minus
        out[i] = -0.5 * np.sum(angle / np.where(s > 0, s, 1.0) * (c @ N[i]))
    return np.maximum(out, 0.0)


def _line_roots(c: np.ndarray, value: np.ndarray, A: np.ndarray, D: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """Where the line A + s D (relative to P, rows) meets the cone c.X = value |X|: the
    two roots s (n, 2) of (c.A + s c.D)^2 = value^2 |A + s D|^2 and which are on the cone
    itself (not its mirror, c.X of the sign of value)."""
    ca, cd = np.einsum("nj,nj->n", c, A), np.einsum("nj,nj->n", c, D)
    v2 = value * value
    qa = cd * cd - v2 * np.einsum("nj,nj->n", D, D)
    half_b = ca * cd - v2 * np.einsum("nj,nj->n", A, D)
    # the discriminant b^2 / 4 - a c without its cancellation: v^2 (|cd A - ca D|^2 -
    # v^2 |A x D|^2); a plane through P (value 0) meets the line once, a double root
    # that b^2 / 4 - a c would round to either sign
    k = cd[:, None] * A - ca[:, None] * D
    disc = v2 * (np.einsum("nj,nj->n", k, k) - v2 * np.sum(np.cross(A, D) ** 2, axis=1))
    ok = (disc >= 0.0) & (qa != 0.0)
    root = np.sqrt(np.maximum(disc, 0.0))
    safe = np.where(qa != 0.0, qa, 1.0)
    s = np.stack([(-half_b - root) / safe, (-half_b + root) / safe], axis=1)
    side = (ca[:, None] + s * cd[:, None]) * value[:, None] >= 0.0
    return s, ok[:, None] & side


def _cone_crossings(P: np.ndarray, N: np.ndarray, centre: np.ndarray, u: np.ndarray,
                    v: np.ndarray, m: np.ndarray, h: np.ndarray, c: np.ndarray,
                    value: np.ndarray) -> list[np.ndarray]:
    """Points (relative to P, rows; the foot F where there is none) where the cone
    c.L = value crosses the rectangle's edges and its plane's horizon line inside it."""
    n = len(P)
    p = corners(centre, u, v)[None, :, :] - P[:, None, :]
    foot = -h[:, None] * m
    out = []
    for k in range(4):
        A, D = p[:, k], np.broadcast_to(p[0, (k + 1) % 4] - p[0, k], (n, 3))
        s, ok = _line_roots(c, value, A, D)
        ok &= (s >= 0.0) & (s <= 1.0)
        out += [np.where(ok[:, i:i + 1], A + s[:, i:i + 1] * D, foot) for i in range(2)]
    # the horizon's line in the plane: X.m = -h, X.N = 0
    mn = N @ m
    span = 1.0 - mn * mn
    ok_line = span > 1e-12
    safe = np.where(ok_line, span, 1.0)
    A = (-h / safe)[:, None] * m + (h * mn / safe)[:, None] * N
    D = np.cross(m, N)
    s, ok = _line_roots(c, value, A, D)
    e = np.stack([p[:, (k + 1) % 4] - p[:, k] for k in range(4)], axis=1)
    for i in range(2):
        X = A + s[:, i:i + 1] * D
        inside = np.all(np.cross(e, X[:, None, :] - p) @ m >= 0.0,
                        axis=1)
        out.append(np.where((ok[:, i] & ok_line & inside)[:, None], X, foot))
    return out


def rect_nodes(P: np.ndarray, N: np.ndarray, centre: np.ndarray, u: np.ndarray, v: np.ndarray,
               resolution: int, planes: list[Plane] | None = None
               ) -> tuple[np.ndarray, np.ndarray]:
    """Directions (n, k, 3) over the rectangle above the horizon of N, seen from its
    emitting side, and weights (n, k) such that colour x sum_k w_k f(L_k) is Le x the
    integral of f over it (zero weights behind it and in its plane)."""
    P, N = np.asarray(P, np.float64), np.asarray(N, np.float64)
    n = len(P)
    e1, e2, m, area = frame(u, v)
    h = (P - np.asarray(centre, np.float64)) @ m
    verts, keep = clipped_polygon(P, N, centre, u, v)
    # in the plane, about the foot F = P - h m: (e1, e2) coordinates
    xy = np.stack([verts @ e1, verts @ e2], axis=2)
    lit = (h > 0.0) & np.any(keep, axis=1)
    # half-planes a.x >= b bounding the clipped polygon: the 4 edges and the horizon
    p2 = xy[:, 0::2]  # the corners
    d2 = np.roll(p2, -1, axis=1) - p2
    normals = np.stack([-d2[..., 1], d2[..., 0]], axis=2)  # left of each edge
    bounds = np.einsum("nkj,nkj->nk", normals, p2)
    horizon = np.stack([N @ e1, N @ e2], axis=1)[:, None, :]
    normals = np.concatenate([normals, horizon], axis=1)
    bounds = np.concatenate([bounds, (h * (N @ m))[:, None]], axis=1)
    # phi about the direction of the vertices' mean (inside the polygon)
    count = np.maximum(np.count_nonzero(keep, axis=1), 1)
    mean = np.einsum("nkj,nk->nj", xy, keep) / count[:, None]
    base = np.arctan2(mean[:, 1], mean[:, 0])
    beta = _wrap(np.arctan2(xy[..., 1], xy[..., 0]) - base[:, None])
    inside = np.all(bounds <= 0.0, axis=1)  # F in every half-plane: all around it
    lo = np.where(inside, -np.pi, np.min(np.where(keep, beta, np.inf), axis=1))
    hi = np.where(inside, np.pi, np.max(np.where(keep, beta, -np.inf), axis=1))
    lo, hi = np.where(lit, lo, 0.0), np.where(lit, hi, 0.0)
    edges = [lo, hi, *np.clip(np.where(keep, beta, lo[:, None]), lo[:, None], hi[:, None]).T]
    cut = _unit_planes(planes or [])
    for c, value in cut:
        # the cone c.L = value is tangent to the ray at phi where |c.w(phi)| = sqrt(v^2 - A^2)
        A = -(c @ m)
        b1, b2 = c @ e1, c @ e2
        bm = np.hypot(b1, b2)
        reach = np.sqrt(np.maximum(value * value - A * A, 0.0)) / np.where(bm > 0, bm, 1.0)
        for sign in (1.0, -1.0):
            gap = np.arccos(np.clip(sign * reach, -1.0, 1.0))
            for root in (gap, -gap):
                beta_c = _wrap(np.arctan2(b2, b1) + root - base)
                edges.append(np.clip(beta_c, lo, hi))
    # and where a kink cone crosses an edge of the clipped polygon (the rays' pieces
    # change there)
    for c, value in cut:
        for X in _cone_crossings(P, N, centre, u, v, m, h, c, value):
            edges.append(np.clip(_wrap(np.arctan2(X @ e2, X @ e1) - base), lo, hi))
    plo, phi_hi = _pieces(np.stack(edges, axis=1))
    # resolution nodes per phi panel and per piece of a ray. Along the rays: a
    # Cook-Torrance peak at N.V = 0.12 changed by 2e-6 on doubling with resolution / 2
    # there, by 6e-9 with resolution. Across them: a foot F 0.03 from the horizon's line
    # (N almost in the rectangle's plane) makes a ray's exit ~ 1 / sin(phi - phi_line),
    # a pole near the panel, and Minnaert (m = 1/4) changed by 1.2e-6 with resolution / 2
    # in phi, by 5e-9 with resolution (the Cook-Torrance reference takes 2x longer)
    t, wt = _warped(max(2, resolution // PHI_SHARE))
    beta_k = (plo[:, :, None] + (phi_hi - plo)[:, :, None] * t).reshape(n, -1)
    wphi = ((phi_hi - plo)[:, :, None] * wt).reshape(n, -1)
    phi = beta_k + base[:, None]
    w = np.stack([np.cos(phi), np.sin(phi)], axis=2)  # the ray's direction in the plane
    # rho's interval on each ray: a.(rho w) >= b for every half-plane
    s = np.einsum("nkj,nqj->nqk", normals, w)
    bq = np.broadcast_to(bounds[:, None, :], s.shape)
    safe = np.where(s != 0.0, s, 1.0)
    lower = np.where(s > 0.0, bq / safe, np.where((s == 0.0) & (bq > 0.0), np.inf, -np.inf))
    upper = np.where(s < 0.0, bq / safe, np.inf)
    rho_in = np.maximum(np.max(lower, axis=2), 0.0)
    rho_out = np.min(upper, axis=2)
    hh = np.where(h > 0.0, h, 1.0)[:, None]
    t_in = np.arctan2(rho_in, hh)
    t_out = np.where(np.isfinite(rho_out), np.arctan2(np.maximum(rho_out, rho_in), hh), t_in)
    t_out = np.where(lit[:, None], np.maximum(t_out, t_in), t_in)
    # each ray's theta interval cut where it crosses a kink: A cos(theta) + B sin(theta)
    tcuts = [t_in, t_out]
    W = w[..., 0:1] * e1 + w[..., 1:2] * e2  # (n, q, 3)
    for c, value in cut:
        A = -(c @ m)[:, None]
        B = np.einsum("nqj,nj->nq", W, c)
        R = np.hypot(A, B)
        x = np.where(R > 0.0, value[:, None] / np.where(R > 0.0, R, 1.0), 2.0)
        gap = np.arccos(np.clip(x, -1.0, 1.0))
        crosses = np.abs(x) < 1.0
        for root in (np.arctan2(B, A) - gap, np.arctan2(B, A) + gap):
            tcuts.append(np.where(crosses, np.clip(np.mod(root, 2.0 * np.pi), t_in, t_out),
                                  t_out))
    tlo, thi = _pieces(np.stack(tcuts, axis=2))
    v_, wv = _warped(max(2, resolution))
    theta = tlo[..., None] + (thi - tlo)[..., None] * v_  # (n, q, pieces, r)
    wtheta = (thi - tlo)[..., None] * wv
    q = theta.shape[1]
    theta = theta.reshape(n, q, -1)
    wtheta = wtheta.reshape(n, q, -1)
    L = (np.cos(theta)[..., None] * -m
         + np.sin(theta)[..., None] * W[:, :, None, :])
    weight = wtheta * np.sin(theta) * wphi[:, :, None] / area
    weight = np.where(lit[:, None, None], weight, 0.0)
    return L.reshape(n, -1, 3), weight.reshape(n, -1)


def rect_values(values: Mapping[str, Value], view: np.ndarray | None
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The emitter's centre and half-axes in camera space."""
    centre = to_camera_point(view, values["position"])  # type: ignore[arg-type]
    u = to_camera_vector(view, values["axis_u"])
    v = to_camera_vector(view, values["axis_v"])
    return np.asarray(centre), np.asarray(u), np.asarray(v)


def rect_reference(P: np.ndarray, N: np.ndarray, values: Mapping[str, Value],
                   view: np.ndarray | None, resolution: int, planes: list[Plane] | None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An extended light's reference: (directions (n, k, 3), weights (n, k), colour
    rows (n, 3)); the colour at P is colour x sum_k w_k (Kd D(L_k) + Ks S(L_k))."""
    centre, u, v = rect_values(values, view)
    L, w = rect_nodes(P, N, centre, u, v, resolution, planes)
    return L, w, np.array(rows(values["color"], len(P)))  # type: ignore[arg-type]
