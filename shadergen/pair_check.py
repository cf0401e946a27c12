"""Checking a module inside a composed pair, after its snippets passed on their own.

A snippet compiled with an empty ``main`` can still fail once composed: a function
that takes fewer arguments than the declaration's parameters pass, a helper whose
name the composer also writes. Registration composes one pair that uses the module,
with built-in partners, and has glslang validate both stages.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path

from .compose import compose
from .errors import UserError
from .glsl import PRECISIONS, library_dir
from .glslang import validate_sources
from .material import material
from .modules import BrdfModule, LightModule, Module
from .registry import DEFAULT_REGISTRY
from .snippet_check import snippet_sets
from .templating import read_snippet


def check_composed(module: type[Module]) -> None:
    """Raise UserError naming the module and glslang's first error in a pair that uses
    it: under one light of its own kind (a light), under one directional light (a BRDF
    or quantizer), in the default target."""
    registry = DEFAULT_REGISTRY.copy()
    registry.register(module, check_glsl=False)
    try:
        if issubclass(module, LightModule):
            mat = material("lambert", "blinn_phong", registry=registry)
            lights = {module.name: 1}
        elif issubclass(module, BrdfModule):
            pair_of = (module.name, None) if module.role == "diffuse" else ("lambert", module.name)
            mat = material(*pair_of, registry=registry)
            lights = {"directional": 1}
        else:
            mat = material("lambert", "phong", toon=module.name, registry=registry)
            lights = {"directional": 1}
        pair = compose(mat, lights, registry=registry)
    except UserError as exc:
        raise UserError(f"module {module.name}: composing a pair with it: {exc}") from None
    results = validate_sources([(f"{pair.name}.vert", pair.vertex),
                                (f"{pair.name}.frag", pair.fragment)])
    for result in results:
        if not result.ok:
            errors = [ln.strip() for ln in result.messages.splitlines()
                      if ln.strip().startswith("ERROR:") and "compilation terminated" not in ln
                      and "compilation errors" not in ln]
            first = errors[0] if errors else result.messages.strip().splitlines()[0]
            raise UserError(f"module {module.name}: its snippets compile alone, but the pair "
                            f"{pair.name} does not: {first}")


# -- functions another module (or the library) defines as well ----------------------------

#: a function definition's head: return type, name, parameters, then its body's brace
_DEFINITION = re.compile(r"\b([A-Za-z_]\w*)\s+([A-Za-z_]\w*)\s*\(([^()]*)\)\s*\{")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_NOT_A_NAME = frozenset({"if", "for", "while", "switch", "return", "else", "do"})
_QUALIFIERS = frozenset({"in", "out", "inout", "const", "highp", "mediump", "lowp"})

Signature = tuple[str, tuple[str, ...]]


def definitions(source: str) -> list[Signature]:
    """The functions ``source`` defines at file level, as (name, parameter types): two
    definitions with the same name and types are GLSL's 'function already has a body'
    (an overload, other types, is not)."""
    text = _COMMENT.sub(" ", source)
    found: list[Signature] = []
    depth, at = 0, 0
    for m in _DEFINITION.finditer(text):
        depth += text.count("{", at, m.start()) - text.count("}", at, m.start())
        at = m.start()
        if depth != 0 or m[2] in _NOT_A_NAME or m[1] in _NOT_A_NAME:
            continue
        types = []
        for part in m[3].split(","):
            words = [w for w in part.replace("[", " [").split() if w not in _QUALIFIERS]
            if words and words != ["void"]:
                types.append(words[0] + ("[]" if "[" in part else ""))
        found.append((m[2], tuple(types)))
    return found


def _defined(paths: Iterable[Path]) -> dict[Signature, Path]:
    out: dict[Signature, Path] = {}
    for path in paths:
        for signature in definitions(read_snippet(path)):
            out.setdefault(signature, path)
    return out


def _paths(module: type[Module]) -> list[Path]:
    """Every snippet file of ``module``, in every precision and formula variant."""
    seen: dict[Path, None] = {}
    for precision in PRECISIONS:
        for paths in snippet_sets(module, precision):
            seen.update(dict.fromkeys(paths))
    return list(seen)


def _role(module: type[Module]) -> str:
    """Modules of one role never meet in a pair (one diffuse, one specular, one
    quantizer); lights of every kind do."""
    return getattr(module, "role", "") if issubclass(module, BrdfModule) else \
        "light" if issubclass(module, LightModule) else "quantizer"


def check_definitions(module: type[Module]) -> None:
    """Refuse (one line naming both) a module whose snippets define a function that a
    registered module it can meet in a pair (another role, or another light), or the
    library, defines too: the composed pair of both did not compile ('function already
    has a body': a helper named fresnel beside Cook-Torrance, sphereSine beside a sphere
    light, the G-buffer's octSign in a deferred program). The same file, shared by a
    kind and its forms, is no clash."""
    own_paths = _paths(module)
    own = _defined(own_paths)
    if not own:
        return
    others: list[tuple[str, list[Path]]] = [
        ("the library (" + library_dir().name + "/)", sorted(library_dir().glob("*.glsl")))]
    others += [(f"module {other.name}", _paths(other)) for other in DEFAULT_REGISTRY.modules()
               if other.name != module.name
               and (_role(other) != _role(module) or _role(module) == "light")]
    for who, paths in others:
        theirs = _defined(p for p in paths if p not in own_paths)
        for signature, path in own.items():
            if signature in theirs:
                name, types = signature
                raise UserError(f"module {module.name}: {path.name} defines {name}("
                                f"{', '.join(types)}), which {who} defines too "
                                f"({theirs[signature].name}): a pair with both would not "
                                "compile; rename it")
