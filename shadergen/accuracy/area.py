"""Extended lights: the error of every approximation against the float64 integral over
the emitter, next to its frame time.

An approximation is not within a rounding tolerance of the integral (that is what
makes it cheap), so these rows are not verdicts: they measure max and mean error,
and ``shadergen accuracy --area`` reports them beside the frame time, per light kind,
approximation and BRDF. Every light kind of a registry whose module is extended
(``samples`` or a specular incidence) and that declares ``area_shape`` is measured.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import moderngl
import numpy as np

from shadergen.lights import _area
from shadergen.lightset import light
from shadergen.material import Material, material
from shadergen.registry import DEFAULT_REGISTRY, Registry

from .budget import Precision
from .budget import precision as precision_of
from .inputs import Group, f32
from .probe import ProbeCache
from .reference import extended, reference
from .samples import PARAM_GRID, SEED, around, param_sets, unit
from .timing import frame_times

#: the emitter sizes of the samples (a sphere's radius, or what its module's
#: ``area_emitter`` makes of it): from a near point light to an emitter as large as its
#: distance (the fragments are 0.6 to 3.5 away from its centre)
RADII = (0.05, 0.2, 0.5, 1.0)
#: how far below the horizon the centre of the emitter may be (cosine)
BELOW = -0.3


@dataclass
class AreaRow:
    kind: str
    brdf: str
    precision: str
    max_abs: float
    mean_abs: float
    #: max |error| / |reference| where |reference| >= 1 % of the largest of its group
    max_rel: float
    nonfinite: int
    samples: int
    #: the reference's own change, max |ref - ref at twice the nodes| / max(|ref|, 1e-3),
    #: on the first 32 fragments of each group: how far the errors can be trusted
    ref_change: float = math.nan
    frame: float = math.nan


def area_kinds(registry: Registry = DEFAULT_REGISTRY) -> list[str]:
    """The rows' lights: every area light in each of its approximations, by spelling
    (``sphere``, ``sphere_karis``, ...): a row's label is the light's spelling."""
    return [k for k, m in registry.light_forms().items()
            if extended(m) and getattr(m, "area_shape", "")]


def brdf_materials(registry: Registry = DEFAULT_REGISTRY) -> list[tuple[str, Material]]:
    """Each diffuse and each specular model alone, in its default variant (Kd = Ks = 1)."""
    out = []
    for name in registry.diffuse:
        out.append((name, material(name, None, kd=(1.0, 1.0, 1.0), registry=registry)))
    for name in registry.specular:
        out.append((name, material(None, name, ks=(1.0, 1.0, 1.0), registry=registry)))
    return out


def groups(mat: Material, kind: str, n: int, seed: int = SEED, grid: bool = True,
           radii: Sequence[float] = RADII) -> list[Group]:
    """About ``n`` fragments lit by one emitter of ``kind`` per group, one group per
    radius and parameter combination (``grid``: samples.PARAM_GRID's, else the
    material's own); the emitter's centre from 0.6 to 3.5 away, N facing it down to
    17 degrees below the horizon, V at least 6 degrees above it."""
    registry = mat.registry
    # the same fragments for every kind (the approximations of a shape meet the same
    # reference), other ones for every material
    rng = np.random.default_rng([seed, sum(map(ord, repr(mat.structure)))])
    sets = param_sets(mat) if grid else [{}]
    combos = [(r, combo) for r in radii for combo in sets]
    per = max(1, n // len(combos))
    out = []
    for radius, combo in combos:
        changes = {k: v for role in combo.values() for k, v in role.items()}
        m = mat.with_params(**changes) if changes else mat
        centre = f32(np.array([0.3, 0.6, -4.0]))
        to_p = unit(rng.normal(size=(per, 3)))
        to_p[:, 2] = np.abs(to_p[:, 2])  # fragments between the emitter and the eye
        P = f32(centre + to_p * rng.uniform(0.6, 3.5, (per, 1)))
        L = unit(centre - P)
        V = unit(-P)
        N = around(rng, L, per, low=BELOW)
        ok = np.einsum("ij,ij->i", N, V) >= 0.1
        N = np.where(ok[:, None], N, unit(L + V))
        # the module says what an emitter of this size about this centre is
        shape = registry.light(kind).area_emitter(tuple(centre), radius)  # type: ignore[attr-defined]
        lt = light(kind, registry=registry, color=(4.0, 4.0, 4.0), **shape)
        out.append(Group(P, N, m, (lt,)))
    return out


def _errors(gpu: Sequence[np.ndarray], ref: Sequence[np.ndarray]) -> tuple[float, float, float, int]:
    err = np.concatenate([np.abs(g.astype(np.float64) - r) for g, r in zip(gpu, ref)])
    rel = []
    for g, r in zip(gpu, ref):
        # > 0: a group whose reference is all 0 (a light below the horizon) has no
        # relative error, not 0/0
        mask = (np.abs(r) >= 0.01 * np.max(np.abs(r))) & (np.abs(r) > 0.0)
        rel.append(np.abs(g.astype(np.float64) - r)[mask] / np.abs(r[mask]))
    bad = int(sum(np.count_nonzero(~np.isfinite(g)) for g in gpu))
    finite = np.where(np.isfinite(err), err, np.inf)
    return (float(np.max(finite)), float(np.mean(finite)),
            float(np.max(np.concatenate(rel), initial=0.0)), bad)


def chunked(g: Group, p: Precision, size: int = 16) -> np.ndarray:
    """The reference of ``g``, ``size`` fragments at a time (an extended light's nodes
    take (fragments x nodes x 3) floats)."""
    return np.concatenate([reference(Group(g.positions[i:i + size], g.normals[i:i + size],
                                           g.material, g.lights, g.model_view), p)
                           for i in range(0, len(g), size)])


def reference_change(gs: Sequence[Group], p: Precision, k: int = 16) -> float:
    """max |reference - reference at twice the nodes| / max(|reference|, 1e-3), on the
    first ``k`` fragments of each group."""
    sub = [Group(g.positions[:k], g.normals[:k], g.material, g.lights, g.model_view)
           for g in gs]
    coarse = np.concatenate([chunked(g, p) for g in sub])
    old = _area.REFERENCE_RESOLUTION
    try:
        _area.REFERENCE_RESOLUTION = 2 * old
        fine = np.concatenate([chunked(g, p, 4) for g in sub])
    finally:
        _area.REFERENCE_RESOLUTION = old
    return float(np.max(np.abs(coarse - fine) / np.maximum(np.abs(fine), 1e-3)))


def measure(ctx: moderngl.Context, *, n: int = 1024, size: int = 256, frames: int = 15,
            precisions: Sequence[tuple[str, str]] = (("glsl330", "highp"), ("es300", "mediump")),
            kinds: Sequence[str] | None = None, registry: Registry = DEFAULT_REGISTRY,
            progress: Callable[[str], None] | None = None) -> list[AreaRow]:
    """Every area kind x BRDF x precision: errors against the float64 integral, and the
    frame time (all rows of a precision interleaved in one timing session)."""
    cache = ProbeCache(ctx)
    rows: list[AreaRow] = []
    draws = []
    known: dict[tuple[str, str, str], tuple[list[np.ndarray], float]] = {}
    for target, prec in precisions:
        p = precision_of(prec)
        for kind in kinds if kinds is not None else area_kinds(registry):
            shape = registry.light(kind).area_shape  # type: ignore[attr-defined]
            for name, mat in brdf_materials(registry):
                if progress:
                    progress(f"{kind} {name} [{prec}]")
                gs = groups(mat, kind, n)
                gpu = cache.evaluate(gs, target, prec)
                if (shape, name, prec) not in known:  # one reference per shape
                    known[(shape, name, prec)] = ([chunked(g, p) for g in gs],
                                                  reference_change(gs, p))
                ref, change = known[(shape, name, prec)]
                mx, mean, rel, bad = _errors(gpu, ref)
                rows.append(AreaRow(kind, name, prec, mx, mean, rel, bad,
                                    sum(len(g) for g in gs), change))
                draws.append((cache.probe(gs[-1], target, prec), gs[-1]))
    if frames > 0:
        for _, prec in precisions:
            index = [i for i, r in enumerate(rows) if r.precision == prec]
            if progress:
                progress(f"timing {len(index)} {prec} rows at {size}x{size}")
            for i, t in zip(index, frame_times(ctx, [draws[i] for i in index], size, frames)):
                rows[i].frame = t
    return rows


def table(rows: Sequence[AreaRow], shape: Callable[[str], str] | None = None) -> str:
    """The rows as a text table; with ``shape`` (a kind's emitter shape) and frame times,
    a ``front`` column marks with * the rows on their shape's Pareto front."""
    timed = shape is not None and all(not math.isnan(r.frame) for r in rows)
    front = pareto(rows, shape) if timed and shape is not None else set()
    head = ["light", "brdf", "prec", "max abs", "mean abs", "max rel", "ref change",
            "NaN/Inf", "ms", *(["front"] if timed else [])]
    lines = [[r.kind, r.brdf, r.precision, f"{r.max_abs:.2e}", f"{r.mean_abs:.2e}",
              f"{r.max_rel:.2e}", f"{r.ref_change:.1e}", str(r.nonfinite),
              "-" if math.isnan(r.frame) else f"{1e3 * r.frame:.2f}",
              *(["*" if (r.kind, r.brdf, r.precision) in front else ""] if timed else [])]
             for r in rows]
    widths = [max(len(h), *(len(x[i]) for x in lines)) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" if i < 3 else f"{{:>{w}}}" for i, w in enumerate(widths))
    return "\n".join([fmt.format(*head), fmt.format(*["-" * w for w in widths]),
                      *[fmt.format(*x) for x in lines]])


def pareto(rows: Sequence[AreaRow], shape: Callable[[str], str]) -> set[tuple[str, str, str]]:
    """(kind, brdf, precision) of the rows on their shape's front of (frame, max_abs) for
    the same BRDF and precision: no other kind of the shape is both faster and closer."""
    front = set()
    for r in rows:
        rivals = [o for o in rows if o.brdf == r.brdf and o.precision == r.precision
                  and shape(o.kind) == shape(r.kind) and o is not r]
        if not any(o.frame <= r.frame and o.max_abs <= r.max_abs
                   and (o.frame < r.frame or o.max_abs < r.max_abs) for o in rivals):
            front.add((r.kind, r.brdf, r.precision))
    return front


__all__ = ["AreaRow", "area_kinds", "groups", "measure", "pareto", "table", "PARAM_GRID"]
