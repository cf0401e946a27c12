"""Parameters: declared once by a module, read by validation, uniforms, manifest and docs."""

from __future__ import annotations

import math
import numbers as numbers_
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Union

from .errors import UserError, message_of, show, unknown_name
from .expressions import evaluate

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


@dataclass(frozen=True, init=False)
class Derived:
    """A uniform computed on the CPU from parameters (a spot's cone from its angles),
    defined by its formula alone: ``components`` is one closed expression per component
    over the ``inputs`` (float parameters), in the manifest's grammar (docs/manifest.md:
    numbers, names, + - * /, cos, sin, radians, max, min, sqrt). The Python runtime
    evaluates it with :mod:`shadergen.expressions`, the browser with the same parser in
    ``expressions.js``: one formula, one value.

    ``Derived(name, type, meaning, inputs, components)``. The earlier form
    ``Derived(name, type, meaning, inputs, compute, components)`` is still accepted, with a
    DeprecationWarning: its ``compute`` is no longer called, the formula gives the value
    (the one the browser always used)."""

    name: str
    glsl_type: str
    meaning: str
    inputs: tuple[str, ...]
    components: tuple[str, ...]

    def __init__(self, name: str, glsl_type: str, meaning: str, inputs: tuple[str, ...],
                 *formula: object, components: object = None, compute: object = None) -> None:
        if len(formula) == 2 and callable(formula[0]):  # the earlier (compute, components)
            compute, formula = formula[0], formula[1:]
        if components is None and len(formula) == 1:
            components = formula[0]
        elif formula or components is None:
            raise TypeError(f"Derived({name!r}, ...): give the formula, one expression per "
                            "component: Derived(name, type, meaning, inputs, components)")
        if compute is not None:
            warnings.warn(f"Derived({name!r}): compute is no longer called; the value is its "
                          "formula's: Derived(name, type, meaning, inputs, components)",
                          DeprecationWarning, stacklevel=2)
        if isinstance(components, str):
            components = (components,)
        for key, value in (("name", name), ("glsl_type", glsl_type), ("meaning", meaning),
                           ("inputs", inputs), ("components", components)):
            object.__setattr__(self, key, value)

    def value(self, owner: str, *args: Value) -> Value:
        """The formula's value at ``args`` (the ``inputs`` values in order), checked: a
        formula that fails or gives a value that is not finite in float32 is a UserError,
        one line naming ``owner``, this value and the inputs' values."""
        values = dict(zip(self.inputs, args))
        given = ", ".join(f"{k} = {show(v)}" for k, v in values.items())
        out = []
        for text in self.components:
            try:
                x = evaluate(text, values)
            except UserError as exc:
                raise UserError(f"{owner}: derived {self.name}: {message_of(exc)} "
                                f"(at {given})") from None
            if not (math.isfinite(x) and abs(x) <= FLOAT32_MAX):
                raise UserError(f"{owner}: derived {self.name} = {text} gives {show(x)}: not "
                                f"finite in float32 (check the parameters it reads: {given})")
            out.append(x)
        return out[0] if len(out) == 1 else tuple(out)

