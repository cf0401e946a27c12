"""Lights of a scene: any number of each kind, each with its own parameters."""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Union

import numpy as np

from . import api_checks
from .errors import UserError, show, type_name
from .modules import LightModule, Uniform
from .params import FLOAT32_MAX, Value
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
        """The light's spelling: its kind and the options that are not the kind's
        defaults (``sphere_karis``), what a pair's counts are keyed by."""
        return self.module.name

    @property
    def options(self) -> tuple[tuple[str, str], ...]:
        """Its options, every axis (``(("approximation", "karis"),)``); () for a kind
        that has none."""
        return self.module.chosen_options()

    def uniform_values(self, view: np.ndarray | None = None) -> dict[str, Any]:
        """Values by uniform suffix, moved into camera space by ``view`` (matV); a
        UserError naming the parameter if a moved value is past float32."""
        return _camera_values(self, check_view(view), f"light {self.kind!r}")

    def with_params(self, **changes: object) -> Light:
        """A copy with parameter values changed, checked by the light's own module
        (whatever registry it came from)."""
        return _checked(self.module, {**self.params, **changes})


def _camera_values(item: Light, view: np.ndarray | None, label: str) -> dict[str, Any]:
    """``item``'s uniform values moved by ``view``, each finite in float32: a point of
    1e30 through a view that scales by 1e10 was 1e40, which reaches a float uniform as
    inf. Only what ``view`` moves is looked at (the rest was checked when it was given)."""
    values = item.module.uniform_values(item.params, view)
    if view is None:
        return values
    for u in _moved(item.module):
        moved = values[u.name]
        if not all(abs(x) <= FLOAT32_MAX for x in np.ravel(moved)):  # NaN fails it too
            raise UserError(f"{label}: {u.param} = {show(item.params[u.param])} moved into "
                            f"camera space by uniform_values(view) is "
                            f"{show(np.asarray(moved, dtype=np.float64).tolist())}, past "
                            f"float32's largest value {FLOAT32_MAX:.3g}")
    return values


@functools.lru_cache(maxsize=None)
def _moved(module: type[LightModule]) -> tuple[Uniform, ...]:
    """The uniforms of ``module`` that uniform_values(view) moves into camera space."""
    return tuple(u for u in module.uniforms() if u.space == "camera")


def light(kind: str, *, registry: Registry = DEFAULT_REGISTRY, **params: object) -> Light:
    """A checked light: ``light("spot", angle_min=15, angle_max=25)``. A ``range``
    given to a kind that has a bounded form (positional, spot) makes a light of that
    form: ``light("positional", range=4)`` is a ``positional_windowed`` light. A kind's
    option is given as a parameter: ``light("sphere", approximation="karis")`` is
    ``light("sphere_karis")`` (the registry resolves both)."""
    api_checks.check_name_argument(kind, "light(kind)", allow_none=False)
    api_checks.check_registry_argument(registry)
    module = registry.light(kind)
    options = {axis: params.pop(axis) for axis in list(params) if axis in module.options
               and axis not in module.params_by_name()}
    if options:
        for axis, option in options.items():
            if not isinstance(option, str):
                raise UserError(f"light({kind!r}, {axis}=...) = {show(option)} must be one "
                                f"of: {', '.join(module.options[axis])}")
        module = registry.light(kind, options)
    bounded = module.bounded_kind
    if bounded and bounded in registry.lights and registry.light(bounded).range_param in params \
            and registry.light(bounded).range_param not in module.params_by_name():
        module = registry.light(bounded)  # light("positional", range=4): the bounded kind
    return _checked(module, params)


def no_lights(registry: Registry = DEFAULT_REGISTRY) -> UserError:
    """The error for a command given no light, naming every kind it could have."""
    return UserError("no lights: give --light KIND[=COUNT] or a scene file (KIND: "
                     f"{', '.join(registry.light_forms())})")


def _checked(module: type[LightModule], params: Mapping[str, object]) -> Light:
    values = module.resolve_params(params)
    module.check_params(values)
    return Light(module, values)


@dataclass(frozen=True)
class LightSet:
    """The lights of a scene, in the order given; ``for light in lights`` walks them.
    ``registry`` orders the kinds (the pair's structure) and is the one the lights came
    from."""

    lights: tuple[Light, ...]
    registry: Registry = field(default=DEFAULT_REGISTRY, compare=False, repr=False)

    def __iter__(self) -> Iterator[Light]:
        return iter(self.lights)

    def __post_init__(self) -> None:  # the argument checks: a tuple of Light, bounded
        lights = check_lights_argument(self.lights, argument="LightSet(lights)")
        if not isinstance(lights, tuple):
            raise UserError(f"LightSet(lights) = {show(self.lights)} must be a list of "
                            "light(...) values; counts such as {'spot': 2} go to compose()")
        object.__setattr__(self, "lights", lights)
        api_checks.check_registry_argument(self.registry, "LightSet(registry)")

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
        view = check_view(view)
        values: dict[str, list[Any]] = {}
        for i, item in enumerate(self.lights):
            prefix = item.module.prefix()
            label = f"LightSet.lights[{i}] ({item.kind})"
            for suffix, v in _camera_values(item, view, label).items():
                values.setdefault(f"u{prefix}{suffix}", []).append(v)
        return values


def check_lights_argument(lights: object, registry: Registry | None = None,
                          argument: str = "lights"
                          ) -> LightSet | tuple[Light, ...] | dict[str, int]:
    """compose()'s ``lights``: a LightSet, an iterable of ``light(...)`` values, or
    counts such as ``{"spot": 2}``. Returns the LightSet, a tuple of lights or a dict."""
    if isinstance(lights, LightSet):
        return lights
    if isinstance(lights, Mapping):
        return api_checks.check_light_counts(lights, argument, registry)
    if isinstance(lights, Light):
        raise UserError(f"{argument} = {show(lights.kind)} light: give a list of lights, "
                        f"e.g. [light({lights.kind!r})]")
    if isinstance(lights, (str, bytes)) or not isinstance(lights, Iterable):
        raise UserError(f"{argument} = {show(lights)} must be a LightSet, a list of "
                        f"light(...) values or counts such as {{'spot': 2}}, not "
                        f"{type_name(lights)}")
    items = tuple(itertools.islice(lights, api_checks.MAX_LIGHTS + 1))
    if len(items) > api_checks.MAX_LIGHTS:
        raise api_checks.too_many(argument, len(items), more=True)
    for i, item in enumerate(items):
        if not isinstance(item, Light):
            raise UserError(f"{argument}[{i}] = {show(item)} must be a light(...) value, not "
                            f"{type_name(item)}")
    return items


LightsLike = Union[LightSet, Iterable[Light], Mapping[str, int]]


def counts_of(lights: LightsLike, registry: Registry = DEFAULT_REGISTRY) -> LightCounts:
    """The structure of ``lights``: a LightSet, a list of Light, or {kind: count}."""
    if isinstance(lights, LightSet):
        return lights.counts
    lights = check_lights_argument(lights, registry)
    if isinstance(lights, Mapping):
        out = [(kind, count) for kind, count in lights.items() if count]
        return tuple(sorted(out, key=lambda kv: registry.light_order(kv[0])))
    return LightSet(tuple(lights), registry).counts


def check_view(view: object) -> np.ndarray | None:
    """matV for uniform_values: None, or a 4x4 matrix of float32-finite numbers (a str was
    a numpy ValueError, a 3x3 a matmul error, NaN gave NaN uniforms)."""
    if view is None:
        return None
    try:
        m = np.asarray(view, dtype=np.float64)
    except (TypeError, ValueError):
        raise UserError(f"uniform_values(view) = {show(view)} must be a 4x4 matrix (matV)"
                        ) from None
    if m.shape != (4, 4):
        raise UserError(f"uniform_values(view) must be a 4x4 matrix (matV), not of shape "
                        f"{m.shape}")
    if not (np.all(np.isfinite(m)) and np.all(np.abs(m) <= FLOAT32_MAX)):
        raise UserError(f"uniform_values(view) = {show(m.tolist())} must be finite in float32")
    if not np.any(m[:3, :3]):
        raise UserError("uniform_values(view): its 3x3 part is zero: no direction survives")
    return m
