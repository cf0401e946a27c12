"""What a G-buffer format's precision can do to the lit colour: the deferred tolerance.

The lighting programs evaluate the forward fragment at the values the G-buffer
holds, so deferred differs from the float64 reference by the forward tolerance
(``shadergen.accuracy.tolerance``) plus what storing the inputs moves them by:

* the normal: the octahedral round trip. Encoding rounds each coordinate of the
  square by 3u (a sum, a division, a fold), a 16-bit unorm channel by one step
  (2/65535 on the square's side 2: GL leaves the rounding of the conversion to the
  implementation, so a truncating one is allowed). Decoding is Lipschitz with constant 3 sqrt(2):
  the coordinates move n = (p, 1 - |p.x| - |p.y|) by at most sqrt(6) times their
  error, and normalising a vector of length >= 1/sqrt(3) by sqrt(3) times that.
  Normalising adds the forward budget of a unit vector (``Precision.vector``).
* the position: a copy of vPosition in the precise format (no error); rebuilt from
  a 24-bit depth in the compact one: a depth step, 2^-24, moves z by
  2 z^2 / |B| 2^-24 (window depth w = (1 - (A z + B) / z) / 2 for matP's row
  (0, 0, A, B)), and the inverse projection's w row (C ndc + D, summed over a
  cancellation) rounds w = -1/z by 8u (|C| + |D|), that is z by 8u (|C| + |D|) z^2.
* colours and material parameters: exact in 32-bit channels; a half float is off by
  up to one unit in the last place, 2^-10 relative (the conversion's rounding is the
  implementation's: llvmpipe truncates), and stops at 65504.
* the light target: each pass's sum rounds by the target's unit (2^-10 for RGBA16F,
  2^-24 for RGBA32F).

Each input is moved by its radius along each axis, both ways, through the float64
reference, and the largest change of the colour times sqrt(3) is its share of the
tolerance (as ``accuracy.tolerance`` does for the forward inputs).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..accuracy.budget import HIGHP
from ..accuracy.inputs import Group
from ..accuracy.reference import colour, terms
from ..accuracy.tolerance import tolerance as forward_tolerance
from ..lightset import Light
from ..params import PARAM_KINDS

HALF_U = 2.0 ** -10  # one unit in the last place of a half float (10 fraction bits)
HALF_MAX = 65504.0
UNORM16_STEP = 2.0 / 65535.0  # one step of a 16-bit unorm, on the square [-1, 1]
DEPTH24_STEP = 2.0 ** -24
OCT_LIPSCHITZ = 3.0 * math.sqrt(2.0)


def normal_radius(format: str) -> float:
    """|N' - N| after the octahedral round trip in ``format``."""
    u = HIGHP.u
    coordinate = 3.0 * u + (UNORM16_STEP if format == "compact" else 0.0)
    return OCT_LIPSCHITZ * coordinate + HIGHP.vector


def position_radius(format: str, P: np.ndarray, mat_p: np.ndarray) -> np.ndarray:
    """|P' - P| (n,) of positions rebuilt from depth (0 where P is stored)."""
    if format == "precise":
        return np.zeros(len(P))
    u = HIGHP.u
    B = abs(float(mat_p[2, 3]))
    inv = np.linalg.inv(np.asarray(mat_p, dtype=np.float64))
    C, D = abs(float(inv[3, 2])), abs(float(inv[3, 3]))
    z = np.abs(P[:, 2])
    dz = 2.0 * z * z / B * DEPTH24_STEP + 8.0 * u * (C + D) * z * z
    return np.linalg.norm(P, axis=1) * dz / np.maximum(z, 1e-30)


def camera_lights(lights: Sequence[Light], view: np.ndarray) -> tuple[Light, ...]:
    """The lights with their points and directions in camera space (matV)."""
    out = []
    for item in lights:
        changes: dict[str, object] = {}
        for q in item.module.params:
            value = item.params[q.name]
            move = PARAM_KINDS[q.kind].transform
            if move == "point":
                changes[q.name] = tuple(float(x) for x in
                                        view[:3, :3] @ np.asarray(value) + view[:3, 3])
            elif move:  # a direction or a vector (a direction is left unnormalised here)
                changes[q.name] = tuple(float(x) for x in view[:3, :3] @ np.asarray(value))
        out.append(item.with_params(**changes) if changes else item)
    return tuple(out)


def _moved(group: Group, name: str, radius: np.ndarray) -> np.ndarray:
    """The largest change of the colour (n, 3) when ``name`` (P or N) moves by
    ``radius`` along any axis, either way."""
    base = colour(group, terms(group, "highp"), HIGHP)
    worst = np.zeros_like(base)
    for axis in range(3):
        for sign in (1.0, -1.0):
            d = np.zeros((len(group), 3))
            d[:, axis] = sign * radius
            moved = colour(group, terms(group, "highp", **{f"d{name}": d}), HIGHP)
            worst = np.maximum(worst, np.abs(moved - base))
    return worst


def _parameters(group: Group) -> np.ndarray:
    """The largest change of the colour when a material parameter is rounded to half."""
    m = group.material
    base = colour(group, terms(group, "highp"), HIGHP)
    worst = np.zeros_like(base)
    owners = [(t.module, t.params) for t in (m.diffuse, m.specular) if t is not None]
    if m.quantizer is not None:
        owners.append((m.quantizer, m.quantizer_params))
    for module, params in owners:
        for q in module.params:
            if q.glsl_type != "float":
                continue
            value = float(params[q.name])  # type: ignore[arg-type]
            stored = min(value, HALF_MAX)
            for candidate in {stored * (1 + HALF_U), stored * (1 - HALF_U), stored}:
                c = min(max(candidate, q.low), q.high)
                if c == value:
                    continue
                changed = Group(group.positions, group.normals, m.with_params(**{q.name: c}),
                                group.lights, group.model_view)
                worst = np.maximum(worst, np.abs(colour(changed, terms(changed, "highp"),
                                                        HIGHP) - base))
    return worst


def deferred_tolerance(group: Group, format: str, mat_p: np.ndarray, passes: int = 1
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(reference, forward tolerance, deferred tolerance), each (n, 3), for samples of
    ``group`` given in camera space (model_view the identity) drawn through a
    G-buffer of ``format``; ``passes``: the lighting passes summed at a pixel."""
    ref, tol = forward_tolerance(group, HIGHP)
    extra = math.sqrt(3.0) * _moved(group, "N", np.full(len(group), normal_radius(format)))
    r_p = position_radius(format, group.camera_positions(), mat_p)
    if np.any(r_p):
        extra += math.sqrt(3.0) * _moved(group, "P", r_p)
    if format == "compact":
        extra += HALF_U * np.abs(ref)  # Kd, Ks, Ka in half floats: the colour is linear in them
        extra += math.sqrt(3.0) * _parameters(group)
        extra += passes * HALF_U * np.abs(ref)  # the half-float light target's sums
    else:
        extra += passes * HIGHP.u * np.abs(ref)
    return ref, tol, tol + extra
