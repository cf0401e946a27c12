"""Seeded, well-conditioned random samples for any material under any light kind.

"Well-conditioned": the light and the eye at least ~6 degrees above the horizon
(N.L, N.V >= 0.1), fragments 1 to 10 units from the eye, lights 0.5 to 10 units
from the fragment, parameters spread over their useful range. The stiff cases
(cases.py) cover the rest.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np

from shadergen.errors import UserError
from shadergen.lightset import Light, light
from shadergen.material import Material
from shadergen.registry import Registry

from .inputs import Group, f32

SEED = 20240613
#: the light kinds whose geometry the samples know how to place
LIGHT_KINDS = ("ambient", "directional", "positional", "spot", "positional_windowed",
               "spot_windowed")
#: the bounded kinds' range: the samples lie 0.5 to 10 from the light, so they fall
#: before, across and past it
SAMPLE_RANGE = 6.0
#: cosine floor of a well-conditioned light or view direction
MIN_COSINE = 0.1

#: parameter values the random samples use, per model (others: the declared default)
PARAM_GRID: dict[str, dict[str, tuple[float, ...]]] = {
    "minnaert": {"m": (0.25, 0.5, 1.0, 2.0)},
    "oren_nayar": {"sigma2": (0.05, 0.3, 0.6, 1.0)},
    "phong": {"ns": (1.0, 8.0, 32.0, 128.0)},
    "blinn_phong": {"ns": (1.0, 8.0, 32.0, 128.0)},
    "cook_torrance": {"roughness": (0.2, 0.5, 0.8, 1.0), "f0": (0.02, 0.04, 0.5, 0.95)},
    # a dielectric, a metal and two mixes in between (the mix's weights are both read)
    "metallic_roughness": {"roughness": (0.2, 0.5, 0.8, 1.0), "metallic": (0.0, 0.3, 0.7, 1.0)},
}


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def around(rng: np.random.Generator, axis: np.ndarray, n: int,
           low: float = MIN_COSINE) -> np.ndarray:
    """n unit vectors whose cosine with the unit rows of ``axis`` is uniform in [low, 1]."""
    axis = np.broadcast_to(axis, (n, 3))
    c = rng.uniform(low, 1.0, n)
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    helper = np.where(np.abs(axis[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    t = unit(np.cross(axis, helper))
    b = np.cross(axis, t)
    s = np.sqrt(1.0 - c * c)
    return unit(axis * c[:, None] + (t * np.cos(phi)[:, None] + b * np.sin(phi)[:, None])
                * s[:, None])


def param_sets(material: Material) -> list[dict[str, dict[str, float]]]:
    """One dict per parameter combination: {"diffuse": {...}, "specular": {...}}."""
    axes: list[tuple[str, str, tuple[float, ...]]] = []
    for role, term in (("diffuse", material.diffuse), ("specular", material.specular)):
        if term is None:
            continue
        grid = PARAM_GRID.get(term.module.name, {})
        for name in term.params:
            axes.append((role, name, grid.get(name, (float(term.params[name]),))))  # type: ignore[arg-type]
    if not axes:
        return [{}]
    # zip the axes (not their product): each combination mixes the grids' values
    depth = max(len(values) for _, _, values in axes)
    out = []
    for i in range(depth):
        combo: dict[str, dict[str, float]] = {}
        for role, name, values in axes:
            combo.setdefault(role, {})[name] = values[i % len(values)]
        out.append(combo)
    return out


def _with(material: Material, combo: Mapping[str, Mapping[str, float]]) -> Material:
    changes = {name: v for role in combo.values() for name, v in role.items()}
    return material.with_params(**changes) if changes else material


def _light_geometry(rng: np.random.Generator, kind: str, n: int, registry: Registry
                    ) -> tuple[Light, np.ndarray, np.ndarray]:
    """A light of ``kind`` (camera space, from ``registry``), fragment positions and
    unit L at them."""
    P = unit(rng.normal(size=(n, 3))) * rng.uniform(1.0, 10.0, (n, 1))
    P[:, 2] = -np.abs(P[:, 2]) - 0.5  # in front of the eye
    P = f32(P)
    if kind == "directional":
        d = f32(unit(rng.normal(size=3)))
        lt = light("directional", registry=registry, direction=tuple(d))
        return lt, P, np.broadcast_to(unit(d), (n, 3))
    centre = P.mean(axis=0)
    position = f32(centre + unit(rng.normal(size=3)) * 2.0)
    module = registry.light(kind)
    reach = {module.range_param: SAMPLE_RANGE} if module.range_param else {}
    if "direction" not in module.params_by_name():  # positional, bounded or not
        lt = light(kind, registry=registry, position=tuple(position),
                   color=(4.0, 4.0, 4.0), **reach)
    else:
        # aim at the centre: samples fall inside, across and outside the cone
        direction = f32(unit(centre - position))
        lt = light(kind, registry=registry, position=tuple(position),
                   direction=tuple(direction), angle_min=25.0, angle_max=45.0,
                   color=(4.0, 4.0, 4.0), **reach)
        # spread the samples around the cone's axis, 0.5 to 10 units away
        to_p = around(rng, direction, n, low=float(np.cos(np.radians(60.0))))
        P = f32(position + to_p * rng.uniform(0.5, 10.0, (n, 1)))
        P[:, 2] = np.minimum(P[:, 2], -0.5)
        P = f32(P)
    return lt, P, unit(position - P)


def groups(material: Material, kind: str, n: int, seed: int = SEED) -> list[Group]:
    """About ``n`` samples of ``material`` lit by one light of ``kind``, in groups of
    one parameter combination each. Lights come from the material's registry."""
    if kind not in LIGHT_KINDS:
        raise UserError(f"the accuracy samples cannot place a {kind!r} light; they place "
                        f"{', '.join(LIGHT_KINDS)}")
    registry = material.registry
    rng = np.random.default_rng([seed, sum(map(ord, kind))])
    sets = param_sets(material)
    per = max(1, n // len(sets))
    out = []
    for combo in sets:
        mat = _with(material, combo)
        if kind == "ambient":
            P = f32(rng.uniform(-3, 3, (per, 3)) - [0, 0, 5])
            out.append(Group(P, unit(rng.normal(size=(per, 3))), mat,
                             (light("ambient", registry=registry, color=(0.3, 0.2, 0.1)),)))
            continue
        lt, P, L = _light_geometry(rng, kind, per, registry)
        # N around L, then V around N: both cosines in [0.1, 1]; the eye sits at the
        # origin, so the fragment moves to -V at its own distance
        N = around(rng, L, per)
        V = around(rng, N, per)
        if kind == "directional":
            P = f32(-V * np.linalg.norm(P, axis=1, keepdims=True))
        else:
            # keep P (it sets L); turn the normal so that it faces both L and V = -P/|P|
            V = unit(-P)
            N = unit(L + V + 0.6 * rng.normal(size=(per, 3)))
            ok = (np.einsum("ij,ij->i", N, L) >= MIN_COSINE) & \
                 (np.einsum("ij,ij->i", N, V) >= MIN_COSINE)
            N = np.where(ok[:, None], N, unit(L + V))
        out.append(Group(P, N, mat, (lt,)))
    return out


def all_kinds() -> Iterator[str]:
    yield from ("directional", "positional", "spot")




