"""The GLSL library a pair draws on: named constants and helper functions, as data.

A pair declares a constant or a helper only when its code names it. Names are
found by :func:`identifiers`, a tokenizer that drops comments and reads GLSL
identifiers; nothing here rewrites GLSL. A helper's own code may name further
entries (``safeNormalize`` reads ``MIN_MAGNITUDE``); :func:`library_for` follows
those until nothing new is named.

Each constant has one value per precision: a snippet writes ``max(x, MIN_DIVISOR)``
once, and the pair's precision picks the number. So a module needs an fp16 form of
a function (``<stem>_mediump.glsl``) only where its code, not just its guard
values, has to differ.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from .templating import read_snippet, templates_dir

PRECISIONS = ("highp", "mediump")


@dataclass(frozen=True)
class Constant:
    """``const float NAME = value;`` with one value per precision."""

    name: str
    highp: str
    mediump: str
    #: what the value prevents (a guard) or is (a mathematical constant)
    why: str
    #: for a guard that changes the model, not only the arithmetic: what it changes
    #: (listed in the manifest so that another engine can reproduce the model)
    changes_model: str = ""

    def value(self, precision: str) -> str:
        return self.highp if precision == "highp" else self.mediump


#: every constant a snippet may name, in the order a pair declares them
CONSTANTS: tuple[Constant, ...] = (
    Constant("PI", "3.14159265", "3.14159265", "pi"),
    Constant("INV_PI", "0.31830989", "0.31830989", "1 / pi"),
    Constant("MIN_MAGNITUDE", "1.0e-15", "6.2e-5",
             "size below which a vector counts as zero (normalize(0) is NaN)"),
    Constant("MIN_NORMAL", "1.0e-37", "6.2e-5",
             "smallest length a vertex normal may have (near the smallest normal float)"),
    Constant("MIN_DISTANCE", "0.01", "0.01",
             "a light is never nearer than 1 cm: 1/d^2 stays finite",
             "radiance = colour / max(d, 0.01)^2"),
    Constant("MIN_EMITTER_DISTANCE", "1.0e-9", "0.01",
             "an area light's distance floor where its size sets none (a radius of 0: 1/d^2 "
             "would be infinite); on mediump the point light's 1 cm, as fp16 holds no 1/d^2 "
             "past 65504",
             "an area light's distances are max(d, its radius, the value)"),
    Constant("MIN_DIVISOR", "1.0e-12", "6.2e-5", "floor of a divisor that may reach 0 (0/0 is NaN)"),
    Constant("MIN_EXPONENT", "1.0e-4", "1.0e-4", "pow(x, 0) is undefined at x = 0 (GLSL spec)",
             "an exponent below 1e-4 counts as 1e-4"),
    Constant("MAX_EXPONENT", "1.0e6", "16384.0",
             "largest exponent: fp16 holds no 1e6, and pow(1, inf) is NaN",
             "an exponent above the value counts as the value"),
    Constant("MIN_GGX_ALPHA", "0.002025", "0.007921",
             "GGX alpha floor (Filament): alpha = 0 makes D = 0/0",
             "alpha = max(roughness^2, the value)"),
    Constant("POINT_EMITTER_SIZE", "0.01", "0.2",
             "an area light smaller than this times its distance is shaded as a point: "
             "its edge sum would cancel to rounding",
             "an emitter whose half-axes sum to less than the value times its distance "
             "brings cos / d^2 from its centre"),
    Constant("MAX_VALUE", "3.4e38", "65504.0",
             "largest float: an overflow stops there, so a product with 0 stays 0 "
             "(inf * 0 is NaN)"),
)

CONSTANTS_BY_NAME = {c.name: c for c in CONSTANTS}

#: helper functions: name -> file stem in templates/library/ (a ``_mediump`` form
#: beside it replaces it in mediump pairs)
HELPERS: dict[str, str] = {
    "safeNormalize": "safe_normalize",
    "unitVector": "unit_vector",
    "saturate": "saturate",
    "rangeWindow": "range_window",
    "perturbNormal": "normal_map",
    "tangentNormal": "normal_map_tangents",
}

_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def identifiers(source: str) -> set[str]:
    """The identifiers a GLSL source names, comments excluded."""
    return set(_IDENTIFIER.findall(_COMMENT.sub(" ", source)))


def library_dir() -> Path:
    return templates_dir() / "library"


def helper_path(name: str, precision: str) -> Path:
    return precision_form(library_dir() / f"{HELPERS[name]}.glsl", precision)


def precision_form(path: Path, precision: str) -> Path:
    """A library file's ``_mediump`` form for a mediump pair, where there is one."""
    if precision == "highp":
        return path
    variant = path.with_name(f"{path.stem}_{precision}{path.suffix}")
    return variant if variant.exists() else path


@dataclass(frozen=True)
class Library:
    """What of the library one pair declares, in declaration order."""

    constants: tuple[Constant, ...]
    helpers: tuple[tuple[str, Path], ...]  # (function name, file)


def library_for(sources: Iterable[str], precision: str) -> Library:
    """The constants and helpers that ``sources`` name, directly or through helpers."""
    named: set[str] = set()
    for source in sources:
        named |= identifiers(source)
    helpers: dict[str, Path] = {}
    pending = [n for n in HELPERS if n in named]
    while pending:
        name = pending.pop()
        if name in helpers:
            continue
        path = helper_path(name, precision)
        helpers[name] = path
        inner = identifiers(read_snippet(path))
        named |= inner
        pending += [n for n in HELPERS if n in inner and n not in helpers]
    order = list(HELPERS)
    return Library(tuple(c for c in CONSTANTS if c.name in named),
                   tuple(sorted(helpers.items(), key=lambda kv: order.index(kv[0]))))


#: helpers only main calls, never a module's snippet: left out of the prelude a snippet is
#: checked with (perturbNormal's dFdx needs an extension in GLSL ES 1.00)
MAIN_ONLY = frozenset({"perturbNormal"})


@lru_cache(maxsize=2)
def prelude(precision: str) -> str:
    """Every constant and helper a snippet may call, for checking a snippet on its own."""
    lines = [f"const float {c.name} = {c.value(precision)};" for c in CONSTANTS]
    lines += [read_snippet(helper_path(name, precision)) for name in HELPERS
              if name not in MAIN_ONLY]
    return "\n".join(lines) + "\n"


#: names a module may not define: the library's, and GLSL's own entry point
RESERVED = frozenset({*CONSTANTS_BY_NAME, *HELPERS, "main"})
