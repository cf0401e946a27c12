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
import textwrap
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
#: the near-emitter fragments' distances to the emitter's surface, over the emitter's radius
#: (a rectangle's shorter half-axis): log-uniform in [NEAR[0], NEAR[1]], and a share INSIDE
#: of them within the emitter (a sphere's or capsule's inside, NEAR[1] to 0.9 of the way to
#: its centre or axis)
NEAR = (1.0e-3, 0.3)
INSIDE = 0.25
#: where a fragment lies (AreaRow's max_REGION columns, and the region of each row's max):
#: within the emitter; less than half the emitter's bounding radius R from its surface; else
#: with the ball of radius R across the horizon; else wholly above (or below) it
REGIONS = ("inside", "near", "horizon", "far")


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
    #: on the first 16 fragments of each group: how far the errors can be trusted
    ref_change: float = math.nan
    frame: float = math.nan
    #: the median and the 99th percentile of the fragments' abs error
    p50: float = math.nan
    p99: float = math.nan
    #: the region (REGIONS) of the fragment with the largest error
    max_region: str = ""
    #: the largest abs error in each region, and its fragments' count (nan: none there)
    max_inside: float = math.nan
    max_near: float = math.nan
    max_horizon: float = math.nan
    max_far: float = math.nan
    n_inside: int = 0
    n_near: int = 0
    n_horizon: int = 0
    n_far: int = 0


def area_kinds(registry: Registry = DEFAULT_REGISTRY) -> list[str]:
    """The rows' lights: every area light in each of its approximations, by spelling
    (``sphere``, ``sphere_karis``, ...): a row's label is the light's spelling."""
    return [k for k, m in registry.light_forms().items()
            if extended(m) and getattr(m, "area_shape", "")]


def brdf_materials(registry: Registry = DEFAULT_REGISTRY) -> list[tuple[str, Material]]:
    """Each diffuse and each specular model alone, in its default variant (Kd = Ks = 1).

    A coloured term (glTF's metallic-roughness) has no area rows yet: it declares no lobe
    width (its diffuse is inside its one term, which a representative point would move
    too), and glTF scenes have punctual lights only (KHR_lights_punctual)."""
    out = []
    for name in registry.diffuse:
        out.append((name, material(name, None, kd=(1.0, 1.0, 1.0), registry=registry)))
    for name, module in registry.specular.items():
        if not module.coloured():
            out.append((name, material(None, name, ks=(1.0, 1.0, 1.0), registry=registry)))
    return out


def groups(mat: Material, kind: str, n: int, seed: int = SEED, grid: bool = True,
           radii: Sequence[float] = RADII, near: bool = True) -> list[Group]:
    """About ``n`` fragments lit by one emitter of ``kind`` per group, one group per
    radius and parameter combination (``grid``: samples.PARAM_GRID's, else the
    material's own); the emitter's centre from 0.6 to 3.5 away, N facing it down to
    17 degrees below the horizon, V at least 6 degrees above it. With ``near``, a third
    as many again beside the emitter, a group per radius and combination after those:
    NEAR[0] to NEAR[1] of its radius from its surface, a share INSIDE within it where it
    has an inside (the module's ``area_near``), N facing the surface as above."""
    registry = mat.registry
    # the same fragments for every kind (the approximations of a shape meet the same
    # reference), other ones for every material
    rng = np.random.default_rng([seed, sum(map(ord, repr(mat.structure)))])
    # a stream of its own: the other fragments are those of a measurement without them
    near_rng = np.random.default_rng([seed, sum(map(ord, repr(mat.structure))), 1])
    sets = param_sets(mat) if grid else [{}]
    combos = [(r, combo) for r in radii for combo in sets]
    per = max(1, n // len(combos))
    out: list[Group] = []
    near_groups: list[Group] = []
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
        # the module says what an emitter of this size about this centre is
        module = registry.light(kind)
        shape = module.area_emitter(tuple(centre), radius)  # type: ignore[attr-defined]
        lt = light(kind, registry=registry, color=(4.0, 4.0, 4.0), **shape)
        out.append(Group(P, _seen(N, L, V), m, (lt,)))
        if near and hasattr(module, "area_near"):
            k = max(1, per // 3)
            gap = np.exp(near_rng.uniform(*np.log(NEAR), k))
            gap = np.where(near_rng.uniform(size=k) < INSIDE,
                           -near_rng.uniform(NEAR[1], 0.9, k), gap)
            Pn, out_n = module.area_near(lt.params, gap, near_rng)
            Pn = f32(Pn)
            near_groups.append(Group(Pn, _seen(around(near_rng, -out_n, k, low=BELOW), -out_n,
                                               unit(-Pn)), m, (lt,)))
    return out + near_groups


def _seen(N: np.ndarray, L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """N, or unit(L + V) where the eye is less than 6 degrees above N's horizon."""
    ok = np.einsum("ij,ij->i", N, V) >= 0.1
    return np.where(ok[:, None], N, unit(L + V))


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


def regions(g: Group, registry: Registry = DEFAULT_REGISTRY) -> np.ndarray:
    """Each fragment's region, an index into REGIONS, from its light module's ``area_gap``
    and ``area_bound`` (camera space: the area groups have no view); a module without
    them puts every fragment in ``far``."""
    lt = g.lights[0]
    module = registry.light(lt.kind)
    P = g.camera_positions()
    out = np.full(len(P), REGIONS.index("far"))
    if not (hasattr(module, "area_gap") and hasattr(module, "area_bound")):
        return out
    centre, bound = module.area_bound(lt.params)
    gap = module.area_gap(P, lt.params)
    across = np.abs(np.einsum("ij,ij->i", g.normals, centre - P)) < bound
    out[across] = REGIONS.index("horizon")
    out[gap < 0.5 * bound] = REGIONS.index("near")
    out[gap < 0.0] = REGIONS.index("inside")
    return out


def _stats(gpu: Sequence[np.ndarray], ref: Sequence[np.ndarray], where: np.ndarray
           ) -> dict[str, float | int | str]:
    """p50, p99, the region of the max, and each region's max and count, of the fragments'
    abs error (the largest of its colour channels; a NaN/Inf counts as inf)."""
    err = np.concatenate([np.abs(g.astype(np.float64) - r) for g, r in zip(gpu, ref)])
    err = np.where(np.isfinite(err), err, np.inf).max(axis=1)
    out: dict[str, float | int | str] = {
        "p50": float(np.percentile(err, 50)), "p99": float(np.percentile(err, 99)),
        "max_region": REGIONS[int(where[int(np.argmax(err))])]}
    for i, name in enumerate(REGIONS):
        mine = err[where == i]
        out[f"max_{name}"] = float(np.max(mine)) if len(mine) else math.nan
        out[f"n_{name}"] = int(len(mine))
    return out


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
            progress: Callable[[str], None] | None = None, seed: int = SEED,
            brdfs: Sequence[str] | None = None) -> list[AreaRow]:
    """Every area kind x BRDF x precision (``brdfs``: only those BRDFs): errors against
    the float64 integral, and the frame time (all rows of a precision interleaved in one
    timing session)."""
    cache = ProbeCache(ctx)
    rows: list[AreaRow] = []
    draws = []
    known: dict[tuple[str, str, str], tuple[list[np.ndarray], float]] = {}
    for target, prec in precisions:
        p = precision_of(prec)
        for kind in kinds if kinds is not None else area_kinds(registry):
            shape = registry.light(kind).area_shape  # type: ignore[attr-defined]
            for name, mat in brdf_materials(registry):
                if brdfs is not None and name not in brdfs:
                    continue
                if progress:
                    progress(f"{kind} {name} [{prec}]")
                gs = groups(mat, kind, n, seed=seed)
                gpu = cache.evaluate(gs, target, prec)
                if (shape, name, prec) not in known:  # one reference per shape
                    known[(shape, name, prec)] = ([chunked(g, p) for g in gs],
                                                  reference_change(gs, p))
                ref, change = known[(shape, name, prec)]
                mx, mean, rel, bad = _errors(gpu, ref)
                where = np.concatenate([regions(g, registry) for g in gs])
                rows.append(AreaRow(kind, name, prec, mx, mean, rel, bad,
                                    sum(len(g) for g in gs), change,
                                    **_stats(gpu, ref, where)))  # type: ignore[arg-type]
                draws.append((cache.probe(gs[-1], target, prec), gs[-1]))
    if frames > 0:
        for _, prec in precisions:
            index = [i for i, r in enumerate(rows) if r.precision == prec]
            if progress:
                progress(f"timing {len(index)} {prec} rows at {size}x{size}")
            for i, t in zip(index, frame_times(ctx, [draws[i] for i in index], size, frames)):
                rows[i].frame = t
    return rows


#: what each column of table() means, printed under it (and quoted in docs/lights.md)
COLUMNS = {
    "max abs": "the largest |GPU - reference| over the fragments and colour channels, against "
               "the float64 integral over the emitter (light colour 4, Kd = Ks = 1)",
    "mean abs": "its mean over every fragment and channel",
    "p50": "the median of the fragments' errors (each fragment's largest channel)",
    "p99": "their 99th percentile: the max of all but the worst 1 %",
    "max at": "the region of the fragment with the largest error: inside (within the "
              "emitter), near (less than half the emitter's bounding radius R from its "
              "surface), horizon (the ball of radius R across N's horizon), far (the rest); "
              "the CSV has each region's max and count (max_inside, n_inside, ...)",
    "max rel": "the largest |error| / |reference| where |reference| >= 1 % of the largest "
               "of its group (one emitter size and parameter set)",
    "ref change": "the reference's own change on doubling its nodes, max |ref - ref at 2x| "
                  "/ max(|ref|, 1e-3) on the first 16 fragments of each group: errors "
                  "below it are not resolved",
    "NaN/Inf": "fragments with a non-finite result",
    "ms": "median frame time of a full frame lit by the row's light (all rows of a "
          "precision interleaved in one session)",
    "front": "* where no other approximation of the same shape, BRDF and precision is both "
             "faster and closer (max abs): the row's shape's Pareto front",
}


def table(rows: Sequence[AreaRow], shape: Callable[[str], str] | None = None) -> str:
    """The rows as a text table and, under it, what each column means (COLUMNS); with
    ``shape`` (a kind's emitter shape) and frame times, a ``front`` column marks with *
    the rows on their shape's Pareto front."""
    timed = shape is not None and all(not math.isnan(r.frame) for r in rows)
    front = pareto(rows, shape) if timed and shape is not None else set()
    head = ["light", "brdf", "prec", "max abs", "mean abs", "p50", "p99", "max at", "max rel",
            "ref change", "NaN/Inf", "ms", *(["front"] if timed else [])]
    lines = [[r.kind, r.brdf, r.precision, f"{r.max_abs:.2e}", f"{r.mean_abs:.2e}",
              f"{r.p50:.1e}", f"{r.p99:.1e}", r.max_region or "-",
              f"{r.max_rel:.2e}", f"{r.ref_change:.1e}", str(r.nonfinite),
              "-" if math.isnan(r.frame) else f"{1e3 * r.frame:.2f}",
              *(["*" if (r.kind, r.brdf, r.precision) in front else ""] if timed else [])]
             for r in rows]
    widths = [max([len(h), *(len(x[i]) for x in lines)]) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" if i < 3 else f"{{:>{w}}}" for i, w in enumerate(widths))
    notes = [""]
    for name in head[3:]:
        notes += textwrap.wrap(f"{name}: {COLUMNS[name]}.", 100, subsequent_indent="    ")
    return "\n".join([fmt.format(*head), fmt.format(*["-" * w for w in widths]),
                      *[fmt.format(*x) for x in lines], *notes])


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


__all__ = ["AreaRow", "COLUMNS", "REGIONS", "area_kinds", "groups", "measure", "pareto", "regions", "table",
           "PARAM_GRID"]
