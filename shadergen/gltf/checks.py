"""The checked reads of one glTF value: an index in range, a finite number, a list of
n numbers. pygltflib parses the JSON into dataclasses but checks no value's type or
range (a ``"count": "x"`` stays a string), so every value the reader uses is read
through here, and a bad one is a :class:`GltfError` naming where it stands
(``accessor 3: count -1 must be >= 1``). :func:`shadergen.gltf.load` puts the file's
name in front of the message."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ..errors import UserError, show


class GltfError(UserError):
    """A file we refuse; the message lacks the file's name, which ``load`` adds."""


def integer(value: Any, where: str, low: int = 0, default: int | None = None) -> int:
    """``value`` as an int >= ``low``; None is ``default`` (a GltfError when there is none)."""
    if value is None and default is not None:
        return default
    if value is None:
        raise GltfError(f"{where} is missing")
    if isinstance(value, bool) or not isinstance(value, int):
        raise GltfError(f"{where} = {show(value)} must be an integer")
    if value < low:
        raise GltfError(f"{where} = {show(value)} must be >= {low}")
    return value


def index(value: Any, count: int, where: str, what: str) -> int:
    """``value`` as an index into a list of ``count`` ``what`` (``"accessors"``)."""
    i = integer(value, where)
    if i >= count:
        raise GltfError(f"{where} = {i} is out of range: the file has {count} {what}")
    return i


def item(items: Sequence[Any] | None, value: Any, where: str, what: str) -> tuple[int, Any]:
    """``(i, items[i])`` for an index read from the file."""
    listed = items or []
    i = index(value, len(listed), where, what)
    return i, listed[i]


def number(value: Any, where: str, default: float | None = None, low: float = -math.inf,
           high: float = math.inf) -> float:
    """``value`` as a finite float in ``[low, high]``; None is ``default``."""
    if value is None and default is not None:
        return default
    if value is None:
        raise GltfError(f"{where} is missing")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise GltfError(f"{where} = {show(value)} must be a number")
    try:
        out = float(value)
    except OverflowError:  # an integer of 400 digits
        out = math.inf
    if not math.isfinite(out):
        raise GltfError(f"{where} = {show(value)} must be a finite number")
    if not low <= out <= high:
        raise GltfError(f"{where} = {show(value)} must be in [{low:g}, {high:g}]")
    return out


def numbers(value: Any, size: int, where: str, default: Sequence[float] | None = None,
            ) -> tuple[float, ...]:
    """``value`` as ``size`` finite floats; None is ``default``."""
    if value is None and default is not None:
        return tuple(float(v) for v in default)
    if not isinstance(value, (list, tuple)) or len(value) != size:
        raise GltfError(f"{where} = {show(value)} must be a list of {size} numbers")
    return tuple(number(v, f"{where}[{i}]") for i, v in enumerate(value))


def boolean(value: Any, where: str, default: bool) -> bool:
    if value is None:
        return default
    if not isinstance(value, bool):
        raise GltfError(f"{where} = {show(value)} must be true or false")
    return value


def text(value: Any, where: str, default: str) -> str:
    if value is None:
        return default
    if not isinstance(value, str):
        raise GltfError(f"{where} = {show(value)} must be a string")
    return value


def table(value: Any, where: str) -> dict[str, Any]:
    """A JSON object (``extensions``, an extension's own object); None is empty."""
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise GltfError(f"{where} = {show(value)} must be a JSON object")
    return value


def indices(value: Any, where: str) -> list[int]:
    """A list of non-negative ints (a node's ``children``, a scene's ``nodes``)."""
    if value is None:
        return []
    if not isinstance(value, list):
        raise GltfError(f"{where} = {show(value)} must be a list of indices")
    return [integer(v, f"{where}[{i}]") for i, v in enumerate(value)]
