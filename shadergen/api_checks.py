"""Checks of the Python API's arguments: a wrong type is a :class:`UserError` naming
the argument, raised at the public function's entry, never an AttributeError or a
TypeError from deep inside.

Each ``check_*`` returns the argument in the form the function reads (a list of
lights becomes a tuple, numpy integers become ints), so a generator is consumed
once, here. ``compose()``, ``material()``, ``light()`` and ``LightSet`` call them; the checks of
a Material and of a list of lights live beside their types (material.py, lightset.py),
which import this module.

``MAX_LIGHTS`` bounds a light set before anything is allocated per light: no GL
target holds more (see its comment). Exact per-target budgets may lower it.
"""

from __future__ import annotations

import numbers
import os
from collections.abc import Mapping
from typing import Any

from .errors import UserError, show, type_name, unknown_name
from .registry import Registry
from .targets import PRECISIONS, TARGETS, get_target

#: The most lights a light set may hold, all kinds together. The largest fragment
#: uniform budget drivers offer is 4096 vec4 (GL_MAX_FRAGMENT_UNIFORM_VECTORS on
#: llvmpipe and desktop NVIDIA/AMD; the GL 3.3 minimum is 256, ES 2.0's 16), and an
#: incident light takes 2 to 4 vec4 of it: 1024 lights fill any target.
MAX_LIGHTS = 1024


def check_name_argument(value: object, argument: str, *, allow_none: bool = True) -> str | None:
    """A module name such as ``"lambert"`` (or None where allowed)."""
    if value is None and allow_none:
        return None
    if not isinstance(value, str):
        raise UserError(f"{argument} = {show(value)} must be a name (a str), not "
                        f"{type_name(value)}")
    _no_nul(value, argument)
    return value


def check_bool_argument(value: object, argument: str) -> bool:
    """True or False (numpy's bool too); ``"yes"`` or 1 are refused."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return bool(value)
    raise UserError(f"{argument} = {show(value)} must be True or False, not {type_name(value)}")


def check_mapping_argument(value: object, argument: str) -> dict[str, Any]:
    """A mapping of names to values (``diffuse_params={"sigma2": 0.3}``), or None."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise UserError(f"{argument} = {show(value)} must be a dict of names to values, not "
                        f"{type_name(value)}")
    for key in value:
        if not isinstance(key, str):
            raise UserError(f"{argument}: the key {show(key)} must be a name (a str)")
    return dict(value)


def check_texture_argument(texture: object, argument: str = "texture") -> str | None:
    """An image path (a str or os.PathLike) or None; NUL bytes and "" are refused."""
    if texture is None:
        return None
    if isinstance(texture, os.PathLike):
        texture = os.fspath(texture)
    if not isinstance(texture, str):
        raise UserError(f"{argument} = {show(texture)} must be an image path (a str), not "
                        f"{type_name(texture)}")
    if not texture.strip():
        raise UserError(f"{argument} = {show(texture)} must name an image file")
    _no_nul(texture, argument)
    return texture


def check_light_count(kind: str, count: object, where: str = "lights") -> int:
    """A count of one kind: a whole number >= 0 (int or numpy integer, not bool)."""
    if isinstance(count, bool) or not isinstance(count, numbers.Integral):
        raise UserError(f"{where}: count {kind} = {show(count)} must be a whole number >= 0, "
                        f"not {type_name(count)}")
    value = int(count)
    if value < 0:
        raise UserError(f"{where}: count {kind} = {value} must be a whole number >= 0")
    if value > MAX_LIGHTS:
        raise too_many(where, value)
    return value


def check_light_counts(counts: Mapping[object, object], where: str = "lights",
                       registry: Registry | None = None) -> dict[str, int]:
    """``{"spot": 2}``: known kinds, whole counts, at most MAX_LIGHTS in all."""
    out: dict[str, int] = {}
    for kind, count in counts.items():
        name = check_name_argument(kind, f"{where}: light kind", allow_none=False)
        assert name is not None
        if registry is not None:  # an alias ("point") is counted under its light's name
            name = registry.light(name).name
        out[name] = out.get(name, 0) + check_light_count(name, count, where)
    total = sum(out.values())
    if total > MAX_LIGHTS:
        raise too_many(where, total)
    return out


def check_target_argument(target: object, argument: str = "target") -> str:
    """A target name (``"es300"``) among shadergen.TARGETS."""
    if not isinstance(target, str):
        raise UserError(f"{argument} = {show(target)} must be a target name (a str), not "
                        f"{type_name(target)}; choose from: {', '.join(sorted(TARGETS))}")
    get_target(target)
    return target


def check_precision_argument(precision: object, argument: str = "precision") -> str:
    """``"highp"`` or ``"mediump"``."""
    if not isinstance(precision, str):
        raise UserError(f"{argument} = {show(precision)} must be a str, not "
                        f"{type_name(precision)}; choose from: {', '.join(PRECISIONS)}")
    if precision not in PRECISIONS:
        raise unknown_name(argument, precision, PRECISIONS)
    return precision


def check_registry_argument(registry: object, argument: str = "registry") -> Registry | None:
    """A Registry or None (the built-in one)."""
    if registry is None or isinstance(registry, Registry):
        return registry
    raise UserError(f"{argument} = {show(registry)} must be a Registry or None, not "
                    f"{type_name(registry)}")


def too_many(where: str, count: int, more: bool = False) -> UserError:
    told = f"more than {MAX_LIGHTS}" if more else str(count)
    return UserError(f"{where}: {told} lights is more than a GL target can hold (at most "
                     f"{MAX_LIGHTS} in all)")


def _no_nul(text: str, argument: str) -> None:
    if "\0" in text:
        raise UserError(f"{argument} = {show(text)} holds a NUL byte")


__all__ = ["MAX_LIGHTS", "check_bool_argument", "check_light_count", "check_light_counts",
           "check_mapping_argument", "check_name_argument", "check_precision_argument",
           "check_registry_argument", "check_target_argument", "check_texture_argument",
           "too_many"]
