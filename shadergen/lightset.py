"""Lights of a scene: any number of each kind, each with its own parameters."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Union

import numpy as np

from .errors import UserError
from .modules import LightModule
from .params import Value
from .registry import DEFAULT_REGISTRY, Registry

#: the structure of a light set: (kind, count) in registry order, counts > 0
LightCounts = tuple[tuple[str, int], ...]


@dataclass(frozen=True)
class Light:
    """One light: its kind's module and its checked parameters (scene space)."""

    module: type[LightModule]
    params: Mapping[str, Value]

    @property
    def kind(self) -> str:
        return self.module.name

    def uniform_values(self, view: np.ndarray | None = None) -> dict[str, Any]:
        """Values by uniform suffix, moved into camera space by ``view`` (matV)."""
        return self.module.uniform_values(self.params, view)

    def with_params(self, **changes: object) -> Light:
        return light(self.kind, registry=DEFAULT_REGISTRY, **{**self.params, **changes})


def light(kind: str, *, registry: Registry = DEFAULT_REGISTRY, **params: object) -> Light:
    """A checked light: ``light("spot", angle_min=15, angle_max=25)``."""
    module = registry.light(kind)
    values = module.resolve_params(params)
    module.check_params(values)
    return Light(module, values)


@dataclass(frozen=True)
class LightSet:
    lights: tuple[Light, ...]
    registry: Registry = field(default=DEFAULT_REGISTRY, compare=False, repr=False)

    @property
    def counts(self) -> LightCounts:
        counts: dict[str, int] = {}
        for item in self.lights:
            counts[item.kind] = counts.get(item.kind, 0) + 1
        return tuple(sorted(counts.items(), key=lambda kv: self.registry.light_order(kv[0])))

    def of_kind(self, kind: str) -> list[Light]:
        return [item for item in self.lights if item.kind == kind]

    def uniform_values(self, view: np.ndarray | None = None) -> dict[str, list[Any]]:
        """Per uniform GLSL name (``uSpotPosition``), the list of values, one per light."""
        values: dict[str, list[Any]] = {}
        for item in self.lights:
            prefix = item.module.prefix()
            for suffix, v in item.uniform_values(view).items():
                values.setdefault(f"u{prefix}{suffix}", []).append(v)
        return values


LightsLike = Union[LightSet, Iterable[Light], Mapping[str, int]]


def counts_of(lights: LightsLike, registry: Registry = DEFAULT_REGISTRY) -> LightCounts:
    """The structure of ``lights``: a LightSet, a list of Light, or {kind: count}."""
    if isinstance(lights, LightSet):
        return lights.counts
    if isinstance(lights, Mapping):
        out = []
        for kind, count in lights.items():
            registry.light(kind)
            if isinstance(count, bool) or not isinstance(count, int) or count < 0:
                raise UserError(f"light count {kind} = {count!r} must be a whole number >= 0")
            if count:
                out.append((kind, count))
        return tuple(sorted(out, key=lambda kv: registry.light_order(kv[0])))
    return LightSet(tuple(lights), registry).counts
