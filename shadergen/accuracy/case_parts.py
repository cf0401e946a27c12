"""The building blocks of stiff cases: :class:`Case`, the materials that hold every
BRDF variant (:func:`pairs`), views and lights around a normal, and builds that turn
them into probe groups. The catalogue itself (cases.py) and the built-in modules' own
cases (own_cases.py) are made of these.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from shadergen.lightset import Light, light
from shadergen.material import Material, material
from shadergen.precision import Precision
from shadergen.registry import DEFAULT_REGISTRY, Registry

from .inputs import Group

#: a BRDF in one formula variant: (name, options or None)
BrdfVariant = tuple[str | None, dict[str, str] | None]


def brdf_variants(registry: Registry, role: str) -> list[BrdfVariant]:
    """Every module of ``role`` in the registry, in every combination of its options; a
    module that declares no float64 ``reference`` is left out (nothing to compare with)."""
    table = registry.diffuse if role == "diffuse" else registry.specular
    out: list[BrdfVariant] = []
    for name, module in table.items():
        if not callable(getattr(module, "reference", None)):  # hooks.declares (hooks imports us)
            continue
        axes = list(module.options.items())
        for combo in itertools.product(*[choices for _, choices in axes]):
            out.append((name, dict(zip([a for a, _ in axes], combo)) or None))
    return out


def pairs(registry: Registry = DEFAULT_REGISTRY
          ) -> list[tuple[str | None, dict[str, str] | None, str | None, dict[str, str] | None]]:
    """One diffuse and one specular term per material (D lands in red, S in green), so
    that every variant of every BRDF of ``registry`` is in at least one: the longer list
    of variants in order, the shorter one cycled beside it. For the built-ins, 8
    materials: each of the 8 specular variants beside one of the 4 diffuse ones."""
    d = brdf_variants(registry, "diffuse") or [(None, None)]
    s = brdf_variants(registry, "specular") or [(None, None)]
    return [(*d[i % len(d)], *s[i % len(s)]) for i in range(max(len(d), len(s)))]


def pair_material(diffuse: str | None, diffuse_options: dict[str, str] | None,
                  specular: str | None, specular_options: dict[str, str] | None,
                  registry: Registry = DEFAULT_REGISTRY, **params: float) -> Material:
    mat = material(diffuse, specular, kd=(1.0, 0.0, 0.0), ks=(0.0, 1.0, 0.0),
                   diffuse_options=diffuse_options, specular_options=specular_options,
                   registry=registry)
    own = {k: v for k, v in params.items() if _has(mat, k)}
    return mat.with_params(**own) if own else mat


def _has(mat: Material, name: str) -> bool:
    return any(t is not None and name in t.params for t in (mat.diffuse, mat.specular))


def all_pairs(registry: Registry = DEFAULT_REGISTRY, **params: float) -> list[Material]:
    """Every diffuse and specular model in every formula variant (:func:`pairs`)."""
    return [pair_material(d, do, s, so, registry, **params) for d, do, s, so in pairs(registry)]


def pairs_with(registry: Registry, name: str, **params: float) -> list[Material]:
    """The materials of :func:`pairs` that hold the BRDF ``name``."""
    return [pair_material(d, do, s, so, registry, **params)
            for d, do, s, so in pairs(registry) if name in (d, s)]


def unit(v: Sequence[float]) -> tuple[float, float, float]:
    a = np.asarray(v, dtype=np.float64)
    a = a / np.linalg.norm(a)
    return (float(a[0]), float(a[1]), float(a[2]))


def directional(L: Sequence[float], registry: Registry = DEFAULT_REGISTRY) -> Light:
    return light("directional", registry=registry, direction=unit(L))


def looking(N: Any, V: Any, distance: float = 3.0) -> tuple[np.ndarray, np.ndarray]:
    """Positions (the eye at the origin sees the fragment along V) and normals."""
    V = np.atleast_2d(np.asarray(V, dtype=np.float64))
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    N = np.broadcast_to(np.atleast_2d(np.asarray(N, dtype=np.float64)), V.shape)
    return -V * distance, N


#: views above the horizon of N = +z, from straight on to grazing
VIEWS = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [-0.6, 0.0, 0.8], [0.0, 0.8, 0.6],
                  [-0.8, -0.36, 0.48], [0.3, -0.9, 0.3162], [0.99, 0.0, 0.141]])
#: light directions above the horizon of N = +z
LIGHTS = [(0.0, 0.0, 1.0), (0.6, 0.0, 0.8), (-0.28, 0.96, 0.0001), (0.5, 0.5, 0.7071),
          (-0.9, 0.1, 0.4)]
Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class Case:
    """One stiff configuration: inputs, the limit they must reach, why the tolerance."""

    name: str
    inputs: str
    limit: str
    tolerance: str
    #: the groups to draw: ``build(p, registry)`` for a precision (None: any), their
    #: materials and lights made in ``registry`` (the one the catalogue was gathered from)
    build: Callable[[Precision | None, Registry], list[Group]]
    #: an extra, case-specific tolerance (n, 3) beyond the derived one
    extra: Callable[[Group, Precision], np.ndarray] | None = None
    #: an independent statement of the limit: f(group, p) -> expected colour, checked
    #: against the reference itself (so the reference's limit is not taken on trust)
    expect: Callable[[Group, Precision], np.ndarray] | None = None
    tags: tuple[str, ...] = field(default_factory=tuple)
    #: the registry the case is drawn from, set by :func:`catalogue` (None: the default)
    registry: Registry | None = field(default=None, compare=False, repr=False)

    def groups(self, p: Precision | None = None) -> list[Group]:
        return self.build(p, self.registry if self.registry is not None else DEFAULT_REGISTRY)


def groups_of(materials: Sequence[Material], configs: Sequence[tuple[np.ndarray, np.ndarray,
            tuple[Light, ...]]], model_view: np.ndarray | None = None) -> list[Group]:
    out = []
    for mat in materials:
        for positions, normals, lights in configs:
            kw = {} if model_view is None else {"model_view": model_view}
            out.append(Group(positions, normals, mat, lights, **kw))
    return out


def brdf_case(materials: Callable[[Registry], list[Material]], N: np.ndarray,
              views: np.ndarray, light_dirs: Sequence[Sequence[float]]
              ) -> Callable[[Precision | None, Registry], list[Group]]:
    """A build: ``materials(registry)`` under one directional light per direction, at
    every view of the normal ``N``."""
    def build(p: Precision | None, registry: Registry) -> list[Group]:
        configs = []
        for L in light_dirs:
            P, n = looking(N, views)
            configs.append((P, n, (directional(L, registry),)))
        return groups_of(materials(registry), configs)
    return build


def zero(group: Group, p: Precision) -> np.ndarray:
    return np.zeros((len(group), 3))
