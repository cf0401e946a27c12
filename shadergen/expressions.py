"""The manifest's small expression language for derived uniforms (docs/manifest.md).

Numbers, names, ``+ - * /``, parentheses and the functions ``cos``, ``sin``,
``radians``, ``max``, ``min``, ``sqrt``: enough to say how a uniform is computed
from parameters, and small enough that any engine can evaluate it. A derived uniform
is its formula alone: this evaluator gives its value in Python, and the browser
runtime's (``shadergen/web/expressions.js``) is the same recursive-descent parser, token
for token and message for message, with JavaScript's float arithmetic (``1 / 0`` is
inf, ``sqrt(-1)`` NaN): tests/web/test_node_units.py compares the two case by case.
Never evaluated with ``eval``.

A formula is a line, not a program: at most :data:`MAX_LENGTH` characters and
:data:`MAX_DEPTH` levels of nesting (parentheses, signs, calls), so that no input,
however long, reaches Python's recursion limit.
"""

from __future__ import annotations

import functools
import json
import math
import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from .errors import UserError

#: the longest formula, in characters (the spot's longest is 93)
MAX_LENGTH = 1000
#: the deepest nesting of parentheses, unary signs and function calls
MAX_DEPTH = 32


def _max(*xs: float) -> float:
    """Math.max: NaN if any is, +0 above -0."""
    if any(math.isnan(x) for x in xs):
        return math.nan
    out = xs[0]
    for x in xs[1:]:
        if x > out or (x == out == 0.0 and math.copysign(1.0, x) > math.copysign(1.0, out)):
            out = x
    return out


def _min(*xs: float) -> float:
    """Math.min: NaN if any is, -0 below +0."""
    return -_max(*(-x for x in xs))


def _ieee(f: Callable[[float], float]) -> Callable[[float], float]:
    def g(x: float) -> float:
        try:
            return f(x)
        except ValueError:  # math.sqrt(-1), math.cos(inf): NaN, as in JavaScript
            return math.nan
    return g


#: name -> (arity: 1, or 2 for "2 or more"; the function)
FUNCTIONS: dict[str, tuple[int, Callable[..., float]]] = {
    "cos": (1, _ieee(math.cos)), "sin": (1, _ieee(math.sin)), "sqrt": (1, _ieee(math.sqrt)),
    "radians": (1, lambda x: x * (math.pi / 180)),
    "max": (2, _max), "min": (2, _min),
}

_TOKEN = re.compile(r"[ \t\n\r]+|(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)"
                    r"|([A-Za-z_][A-Za-z_0-9]*)|([-+*/(),])", re.ASCII)

#: ("num", x), ("name", n), ("neg", node), ("chain", first, ((op, node), ...)), ("call", f, args)
Node = tuple[Any, ...]


#: the longest part of an expression a message echoes
SHOWN = 60


def _quote(text: str) -> str:
    """As JSON.stringify quotes it, cut after SHOWN characters."""
    return json.dumps(text if len(text) <= SHOWN else text[:SHOWN] + "...", ensure_ascii=False)


def _divide(a: float, b: float) -> float:
    if b != 0.0:
        return a / b
    if a == 0.0 or math.isnan(a):
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


_OPS: dict[str, Callable[[float, float], float]] = {
    "+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b, "/": _divide}


class _Parser:
    def __init__(self, text: object, inputs: Sequence[str]) -> None:
        if not isinstance(text, str):
            raise UserError(f"expression {_quote(str(text))} is not text")
        self.text, self.inputs = text, list(inputs)
        if len(text) > MAX_LENGTH:
            raise UserError(f"expression {_quote(text)} is {len(text)} characters "
                            f"long: a formula has at most {MAX_LENGTH}")
        self.tokens: list[tuple[str, object, str]] = []  # kind, value, its text
        i = 0
        while i < len(text):
            m = _TOKEN.match(text, i)
            if m is None:
                self.fail(f"unexpected {_quote(text[i])} at {i}")
            i = m.end()
            if m[1] is not None:
                self.tokens.append(("number", float(m[1]), m[1]))
            elif m[2] is not None:
                self.tokens.append(("name", m[2], m[2]))
            elif m[3] is not None:
                self.tokens.append((m[3], None, m[3]))
        self.at = 0
        self.depth = 0

    def fail(self, why: str) -> None:
        raise UserError(f"expression {_quote(self.text)}: {why}")

    def peek(self) -> tuple[str, object, str]:
        return self.tokens[self.at] if self.at < len(self.tokens) else ("end", None, "")

    def take(self, kind: str) -> None:
        found, _, shown = self.peek()
        if found != kind:
            want = "the end" if kind == "end" else f"'{kind}'"
            got = "the end" if found == "end" else f"'{shown}'"
            self.fail(f"expected {want}, found {got}")
        self.at += 1

    def nest(self) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            self.fail(f"nests deeper than {MAX_DEPTH} levels")

    def chain(self, ops: tuple[str, ...], operand: Callable[[], Node]) -> Node:
        first = operand()
        rest = []
        while self.peek()[0] in ops:
            op = self.peek()[0]
            self.at += 1
            rest.append((op, operand()))
        return ("chain", first, tuple(rest)) if rest else first

    def sum(self) -> Node:
        return self.chain(("+", "-"), self.product)

    def product(self) -> Node:
        return self.chain(("*", "/"), self.unary)

    def unary(self) -> Node:
        kind = self.peek()[0]
        if kind in ("-", "+"):
            self.at += 1
            self.nest()
            x = self.unary()
            self.depth -= 1
            return ("neg", x) if kind == "-" else x
        return self.primary()

    def primary(self) -> Node:
        kind, value, _ = self.peek()
        if kind == "number":
            self.at += 1
            return ("num", value)
        if kind == "(":
            self.at += 1
            self.nest()
            x = self.sum()
            self.take(")")
            self.depth -= 1
            return x
        if kind != "name":
            self.fail("ends too soon" if kind == "end" else f"unexpected '{kind}'")
        self.at += 1
        name = str(value)
        if self.peek()[0] == "(":
            if name not in FUNCTIONS:
                self.fail(f"'{name}' is not one of {', '.join(FUNCTIONS)}")
            arity = FUNCTIONS[name][0]
            self.take("(")
            self.nest()
            args = [self.sum()]
            while self.peek()[0] == ",":
                self.at += 1
                args.append(self.sum())
            self.take(")")
            self.depth -= 1
            if len(args) != 1 if arity == 1 else len(args) < 2:
                self.fail(f"{name} takes {'1 argument' if arity == 1 else '2 or more arguments'}")
            return ("call", name, tuple(args))
        if name not in self.inputs:
            self.fail(f"'{name}' is not an input ({', '.join(self.inputs)})")
        return ("name", name)

    def parse(self) -> Node:
        root = self.sum()
        self.take("end")
        return root


def compile_expression(text: object, inputs: Sequence[str]) -> Callable[[Mapping[str, object]], float]:
    """``text`` as a function of {name: number}; a UserError naming it where it is not
    the grammar, names no input, or passes :data:`MAX_LENGTH` / :data:`MAX_DEPTH`."""
    shown = _quote(str(text))
    Fn = Callable[[Mapping[str, object]], float]

    def closure(node: Node) -> Fn:  # as expressions.js builds them: one per node
        tag = node[0]
        if tag == "num":
            x = float(node[1])
            return lambda v: x
        if tag == "name":
            name = node[1]

            def read(v: Mapping[str, object]) -> float:
                x = v.get(name) if isinstance(v, Mapping) else None
                if isinstance(x, bool) or not isinstance(x, (int, float)):
                    raise UserError(f"expression {shown}: input '{name}' has no number")
                return float(x)
            return read
        if tag == "neg":
            f = closure(node[1])
            return lambda v: -f(v)
        if tag == "chain":
            first = closure(node[1])
            rest = [(_OPS[op], closure(operand)) for op, operand in node[2]]

            def chain(v: Mapping[str, object]) -> float:
                out = first(v)
                for op, f in rest:
                    out = op(out, f(v))
                return out
            return chain
        fn, args = FUNCTIONS[node[1]][1], [closure(a) for a in node[2]]
        return lambda v: float(fn(*[a(v) for a in args]))

    return closure(_Parser(text, inputs).parse())


def check_expression(text: object, names: Sequence[str], where: str) -> None:
    """Raise UserError (``where: ...``, one line) unless ``text`` is in the grammar and
    names only ``names``."""
    try:
        _Parser(text, names).parse()
    except UserError as exc:
        raise UserError(f"{where}: {exc}") from None


@functools.lru_cache(maxsize=512)
def _compiled(text: str, inputs: tuple[str, ...]) -> Callable[[Mapping[str, object]], float]:
    return compile_expression(text, inputs)


def evaluate(text: str, values: Mapping[str, float]) -> float:
    """The value of ``text`` with ``values`` for its names (inf or NaN where JavaScript
    gives them); each text is parsed once."""
    if not isinstance(text, str):
        return compile_expression(text, list(values))(values)
    return _compiled(text, tuple(values))(values)
