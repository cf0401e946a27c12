"""The pixel rectangles of the deferred frame's scissors: what a camera-space sphere
covers on screen (a bounded light's reach, an object's bounds), their union and overlap."""

from __future__ import annotations

import numpy as np

#: a pixel rectangle (x, y, width, height)
Rect = tuple[int, int, int, int]


def screen_bounds(center: np.ndarray, radius: float, mat_p: np.ndarray, near: float,
                  far: float, size: tuple[int, int]) -> Rect | None:
    """The pixel rectangle (x, y, w, h) that a camera-space sphere covers, None when it
    is off screen. The sphere's box is projected; a box that reaches the near plane
    covers the whole screen (conservative: no pixel it lights is left out)."""
    w, h = size
    z = float(center[2])
    if z - radius > -near or z + radius < -far:  # behind the near plane, past the far one
        return None
    if z + radius > -near:
        return (0, 0, w, h)
    corners = np.array([[center[0] + sx * radius, center[1] + sy * radius,
                         z + sz * radius, 1.0]
                        for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    clip = corners @ np.asarray(mat_p, dtype=np.float64).T
    ndc = clip[:, :2] / clip[:, 3:4]
    lo = np.clip(ndc.min(axis=0), -1.0, 1.0)
    hi = np.clip(ndc.max(axis=0), -1.0, 1.0)
    x0, y0 = int(np.floor((lo[0] + 1) * 0.5 * w)), int(np.floor((lo[1] + 1) * 0.5 * h))
    x1, y1 = int(np.ceil((hi[0] + 1) * 0.5 * w)), int(np.ceil((hi[1] + 1) * 0.5 * h))
    if x1 <= x0 or y1 <= y0:
        return None
    return (x0, y0, x1 - x0, y1 - y0)


def union(a: Rect | None, b: Rect | None) -> Rect | None:
    """The smallest rectangle holding both (None: neither)."""
    if a is None or b is None:
        return a or b
    x0, y0 = min(a[0], b[0]), min(a[1], b[1])
    return (x0, y0, max(a[0] + a[2], b[0] + b[2]) - x0, max(a[1] + a[3], b[1] + b[3]) - y0)


def intersect(a: Rect | None, b: Rect | None) -> Rect | None:
    """The pixels both cover (None: none)."""
    if a is None or b is None:
        return None
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    return (x0, y0, x1 - x0, y1 - y0) if x1 > x0 and y1 > y0 else None
