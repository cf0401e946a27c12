"""The tolerance of every sample, derived from the precision rules in ``budget.py``.

tol = (what the inputs' rounding can do to the exact result)
    + (what each model's own arithmetic adds) + (the final sums and products).

The first part is measured on the float64 reference itself: the exact
normal, view, light and tangent vectors and the position are moved by their error
budget along each axis, both ways, and the largest change of the colour,
times sqrt(3) (the largest axis step of a gradient is at least |gradient| / sqrt(3)),
bounds what a rounding of that size can do. Where an input sits on a
discontinuity (a grazing light and a step(0, N.L), a toon edge), that change is
the jump itself: the GPU may land on either side, and the tolerance says so.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from shadergen.modules import Need

from . import budget, hooks
from .budget import Precision
from .inputs import Group
from .reference import Terms, colour, quantize, reflects_ambient, terms

if TYPE_CHECKING:
    from shadergen.lightset import Light
    from shadergen.material import Term


def _lengths(v: np.ndarray) -> np.ndarray:
    return np.linalg.norm(v, axis=1)


def _points(light: Light) -> list[str]:
    """The light's point parameters (a position): toLight = position - P rounds."""
    return [q.name for q in light.module.params if q.kind == "point"]


def _radii(group: Group, base: Terms, p: Precision) -> dict[str, np.ndarray]:
    u = p.u
    n = len(group)
    mv = group.model_view
    # matVM (p, 1): three products and three sums per row
    r_p = 3.0 * u * (np.linalg.norm(mv[:3, :3], 2) * _lengths(group.positions)
                     + np.linalg.norm(mv[:3, 3]))
    r_l = np.zeros(n)
    for light in group.lights:
        if light.module.ambient:
            continue
        r = np.full(n, p.vector)
        for name in _points(light):
            r = r + u * budget.subtraction_condition(light.params, base.P, name)
        r_l = np.maximum(r_l, r)
    radii = {"N": p.vector * _lengths(base.N), "V": p.vector * _lengths(base.V), "L": r_l}
    m = group.material
    if any(t is not None and Need.TANGENT in t.module.needs for t in (m.diffuse, m.specular)):
        # T = safeNormalize(vTangent), a unit vector as N is
        radii["T"] = p.vector * _lengths(base.T)
    if any(_points(light) for light in group.lights):
        # P moves L and the radiance of point lights; V's own radius covers the rest
        radii["P"] = r_p
    return radii


def tolerance(group: Group, p: Precision) -> tuple[np.ndarray, np.ndarray]:
    """(reference colour, tolerance), both (n, 3) float64."""
    base = terms(group, p.name)
    ref = colour(group, base, p)
    n = len(group)
    tol = np.zeros((n, 3))
    nl = len(base.lights)
    dev_d = [np.zeros(n) for _ in range(nl)]
    dev_s = [np.zeros(n) for _ in range(nl)]
    radii = {k: r for k, r in _radii(group, base, p).items() if np.any(r)}
    steps = [(name, axis, sign) for name in radii for axis in range(3) for sign in (1.0, -1.0)]
    if steps:
        # every step at once: the group tiled, one perturbation per tile
        k = len(steps)
        tiled = Group(np.tile(group.positions, (k, 1)), np.tile(group.normals, (k, 1)),
                      group.material, group.lights, group.model_view,
                      np.tile(group.tangents, (k, 1)))
        deltas = {f"d{name}": np.zeros((k * n, 3)) for name in radii}
        for j, (name, axis, sign) in enumerate(steps):
            deltas[f"d{name}"][j * n:(j + 1) * n, axis] = sign * radii[name]
        t = terms(tiled, p.name, **deltas)
        change = np.abs(colour(tiled, t, p).reshape(k, n, 3) - ref)
        for name in radii:
            rows = [j for j, step in enumerate(steps) if step[0] == name]
            tol += math.sqrt(3.0) * change[rows].max(axis=0)
        for i, (a, b) in enumerate(zip(t.lights, base.lights)):
            if a.D is not None and b.D is not None:
                dev_d[i] = np.abs(a.D.reshape(k, n) - b.D).max(axis=0)
            if a.S is not None and b.S is not None:
                dev_s[i] = np.abs(a.S.reshape(k, n, *b.S.shape[1:]) - b.S).max(axis=0)
    m = group.material
    kd = np.asarray(m.colours["kd"], dtype=np.float64)
    ks = np.asarray(m.colours["ks"], dtype=np.float64)
    incident = [light for light in group.lights if not light.module.ambient]
    for i, (light, lt) in enumerate(zip(incident, base.lights)):
        e_d = _own(m.diffuse, base, lt.L, lt.D, p, kd)
        e_s = _own(m.specular, base, lt.L, lt.S, p, kd)
        D, S = lt.D, lt.S
        if m.quantizer is not None:
            D, S = quantize(m, D, S)
            e_d, e_s = hooks.error_budget(m.quantizer)(m.quantizer_params, lt.D, lt.S,
                                                       e_d + math.sqrt(3.0) * dev_d[i],
                                                       e_s + math.sqrt(3.0) * dev_s[i])
        shade_err = np.zeros((n, 3))
        shade = np.zeros((n, 3))
        if D is not None:
            shade_err += kd * e_d[:, None]
            shade += kd * D[:, None]
        if S is not None and S.ndim == 2:  # a coloured term: its own colour
            shade_err += e_s
            shade += S
        elif S is not None:
            shade_err += ks * e_s[:, None]
            shade += ks * S[:, None]
        rad_err = budget.light_own_error(light.module, light.params, base.P, lt.radiance, p)
        tol += np.abs(lt.radiance) * shade_err + rad_err * np.abs(shade)
        # a D or S below the smallest normal number may be flushed to 0 (GLSL allows it)
        tol += p.tiny * np.abs(lt.radiance) * (np.abs(kd) + np.abs(ks)
                                               * (lt.S is None or lt.S.ndim == 1))
    # Kd D + Ks S, times the radiance, summed over lights, plus Ka x ambient; the
    # float32 rounding of every colour uniform: 6u per light on the colour
    tol += 6.0 * p.u * max(1, nl) * np.abs(ref) + p.tiny
    if reflects_ambient(m) is not None:
        # (1 - metallic), times INV_PI, times the base colour, times the irradiance, plus
        # the emission: 5 roundings of the ambient part, each within u relatively
        tol += 5.0 * p.u * np.abs(base.ambient)
    return ref, tol


def _own(term: Term | None, base: Terms, L: np.ndarray, value: np.ndarray | None,
         p: Precision, kd: np.ndarray) -> np.ndarray:
    if term is None or value is None:
        return np.zeros(len(base.P))
    return budget.own_error(term.module, dict(term.options), base.N, L, base.V,
                            term.params, value, p, base.T, kd)
