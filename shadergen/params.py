"""Parameters: declared once by a module, read by validation, uniforms, manifest and docs."""

from __future__ import annotations

import math
import numbers as numbers_
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Union

from .errors import UserError, message_of, show, unknown_name

Value = Union[float, tuple[float, ...]]

#: number of float components of each GLSL type a parameter may have
COMPONENTS: dict[str, int] = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}

#: the largest float32: every parameter reaches the GPU as a float uniform
FLOAT32_MAX = 3.4028234663852886e38

#: (low, high) of a non-negative quantity such as a colour or an intensity
INF_PARAM_RANGE = (0.0, math.inf)


@dataclass(frozen=True)
class Param:
    """One user-facing parameter of a light or BRDF module.

    ``low``/``high`` bound every component; ``open_low`` makes the lower bound
    exclusive (angles in (0°, 90°]).
    """

    name: str
    glsl_type: str
    default: Value
    low: float
    high: float
    meaning: str
    unit: str = ""
    open_low: bool = False
    #: what the value is, which decides how it reaches its uniform: "point",
    #: "direction" and "vector" are in scene space and move into camera space each frame
    #: (a direction is re-normalised after matV, a vector keeps its length: a rectangle
    #: light's half-axes), "colour" is linear RGB, "" a plain number
    kind: str = ""
    #: False for a parameter that feeds a derived uniform only (a spot's angles)
    uniform: bool = True

    @property
    def components(self) -> int:
        return COMPONENTS[self.glsl_type]

    def range_text(self) -> str:
        low = "(" if self.open_low else "["
        high = "inf" if math.isinf(self.high) else _num(self.high)
        return f"{low}{_num(self.low)}, {high}]"

    def check(self, owner: str, value: object) -> Value:
        """Return ``value`` as a float or a tuple of floats, or raise UserError."""
        label = f"{owner}.{self.name}"
        numbers = _as_numbers(label, value, self.components, self.glsl_type)
        unit = self.unit if self.unit else ""
        for x in numbers:
            below = x <= self.low if self.open_low else x < self.low
            if below or x > self.high:
                raise UserError(
                    f"{label} = {_show(value)}{unit} is outside {self.range_text()}{unit}"
                )
            if not abs(x) <= FLOAT32_MAX:  # it would reach its uniform as inf
                raise UserError(f"{label} = {_show(value)}{unit} is too large for a GLSL "
                                f"float (|x| <= {FLOAT32_MAX:.3g})")
        return numbers[0] if self.components == 1 else tuple(numbers)


def _num(x: float) -> str:
    return f"{x:g}"


def _show(value: object) -> str:
    return show(value)  # quoted, escaped and shortened, as every message echoes values


def _as_numbers(label: str, value: object, n: int, glsl_type: str) -> list[float]:
    items: list[object]
    if hasattr(value, "tolist") and hasattr(value, "shape"):  # a numpy array or scalar
        value = value.tolist()  # type: ignore[union-attr]
    if n == 1:
        items = [value]
    elif isinstance(value, (list, tuple)):
        items = list(value)
        if len(items) != n:
            raise UserError(f"{label} = {_show(value)} must have {n} numbers ({glsl_type})")
    else:
        raise UserError(f"{label} = {_show(value)} must be a list of {n} numbers ({glsl_type})")
    numbers: list[float] = []
    for item in items:
        # numbers.Real: int, float, numpy's numbers, Fraction; bool is an int but no number
        if isinstance(item, bool) or not isinstance(item, numbers_.Real):
            kind = "a number" if n == 1 else f"{n} numbers"
            raise UserError(f"{label} = {_show(value)} must be {kind}")
        try:
            x = float(item)
        except OverflowError:  # an int of 400 digits: past every float, for the range checks
            x = math.inf if item > 0 else -math.inf
        if math.isnan(x) or (math.isinf(x) and not isinstance(item, numbers_.Integral)):
            raise UserError(f"{label} = {_show(value)} must be finite")
        numbers.append(x)
    return numbers


def resolve(owner: str, params: tuple[Param, ...], given: Mapping[str, object]) -> dict[str, Value]:
    """Defaults overlaid with ``given``, each value checked; unknown names refused."""
    known = {p.name: p for p in params}
    for name in given:
        if name not in known:
            if not known:
                raise UserError(f"{owner} takes no parameters, got {show(name)}")
            raise unknown_name(f"{owner} parameter", name, known)
    return {p.name: p.check(owner, given.get(p.name, p.default)) for p in params}


@dataclass(frozen=True)
class Derived:
    """A uniform computed on the CPU from parameters (a spot's cone from its angles).

    ``compute`` takes the ``inputs`` values in order; ``components`` says the same as
    one closed expression per component over those names (the manifest's grammar,
    docs/manifest.md: numbers, names, + - * /, cos, sin, radians, max, min, sqrt), so
    that another engine computes it without reading Python."""

    name: str
    glsl_type: str
    meaning: str
    inputs: tuple[str, ...]
    compute: Callable[..., Value]
    components: tuple[str, ...]

    def value(self, owner: str, *args: Value) -> Value:
        """``compute(*args)``, checked: a user's compute that raises, or gives a value
        that is not glsl_type's count of finite float32 numbers, is a UserError naming
        ``owner`` and this value (a ZeroDivisionError or a numpy error before)."""
        try:
            out = self.compute(*args)
        except Exception as exc:  # noqa: BLE001 - the user's code: any failure is theirs
            raise UserError(f"{owner}: derived {self.name}: its compute raised "
                            f"{type(exc).__name__}: {message_of(exc)}") from None
        width = COMPONENTS.get(self.glsl_type, 0)
        plain = out.tolist() if hasattr(out, "tolist") else out  # numpy values
        flat = tuple(plain) if isinstance(plain, (tuple, list)) else (plain,)
        if len(flat) != width or not all(
                isinstance(x, numbers_.Real) and not isinstance(x, bool) for x in flat):
            raise UserError(f"{owner}: derived {self.name} ({self.glsl_type}) computed "
                            f"{show(out)}: not {width} number(s)")
        if not all(math.isfinite(x) and abs(x) <= FLOAT32_MAX for x in flat):
            raise UserError(f"{owner}: derived {self.name} computed {show(out)}: not "
                            "finite in float32 (check the parameters it reads: "
                            f"{', '.join(self.inputs)})")
        return out
