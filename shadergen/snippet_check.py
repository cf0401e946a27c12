"""Checking a module's GLSL on its own, before it is ever composed.

A user module's snippets are compiled by glslang inside the library the composer
draws on (its constants and helpers, :mod:`shadergen.glsl`); glslang's
line numbers are mapped back to the snippet file's own lines, so the message
points where the user has to look.
"""

from __future__ import annotations

import re
from pathlib import Path

from .errors import UserError
from .glsl import PRECISIONS, prelude
from .glslang import validate_sources
from .modules import (FRAGMENT_ARGUMENTS, VECTOR_ORDER, BrdfModule, Call, LightModule, Module,
                      QuantizerModule)
from .templating import read_snippet

_LINE = re.compile(r"^(ERROR|WARNING): 0:(\d+): (.*)$")

#: the dialects each precision's snippets are checked in: mediump forms only ever
#: reach ES targets; ES 1.00 (es100, WebGL1) as well, which has no uint, %, >>, array
#: constructors, round() or 1.0f: a snippet valid in 3.30 and ES 3.00 only registered,
#: and generate --target es100 wrote a pair glslang rejects
_HEADERS = {"highp": [("#version 330 core",), ("#version 100", "precision highp float;")],
            "mediump": [("#version 300 es", "precision mediump float;"),
                        ("#version 100", "precision mediump float;")]}
#: what a message adds for the ES 1.00 check: which target needs it
_ES100 = " (in GLSL ES 1.00, which target es100 composes it for)"


def snippet_sets(module: type[Module], precision: str) -> list[list[Path]]:
    """Each list is compiled together: the files of the defaults, and of each other
    option of each formula variant axis, in ``precision``."""
    if issubclass(module, QuantizerModule):
        return [module.part_paths("diffuse", precision), module.part_paths("specular", precision)]
    sets = [module.snippet_paths(module.resolve_options(None), precision)]
    for axis, choices in ({} if issubclass(module, LightModule) else module.options).items():
        for choice in choices[1:]:
            sets.append(module.snippet_paths(module.resolve_options({axis: choice}), precision))
    if issubclass(module, LightModule):  # an extended light's specular incidence, after its own
        sets = [paths + [p for p in module.specular_paths() if p not in paths] for paths in sets]
    return sets


def check_module(module: type[Module]) -> None:
    """Raise UserError with glslang's first message at the snippet's own line."""
    checks: list[tuple[str, list[tuple[Path, int, int]], str]] = []  # text, parts, where
    for precision in PRECISIONS:
        sets = snippet_sets(module, precision)
        for header in _HEADERS[precision]:
            head = "\n".join(header) + "\n" + prelude(precision)
            for paths in sets:
                if not paths:
                    continue
                parts: list[tuple[Path, int, int]] = []  # (file, first line, line count)
                text = head
                line = head.count("\n") + 1
                for path in paths:
                    source = _read(module, path)
                    parts.append((path, line, source.count("\n") + 1))
                    text += source + "\n"
                    line += source.count("\n") + 1
                checks.append((text + "void main() {}\n", parts,
                               _ES100 if header[0] == "#version 100" else ""))
    # one glslang process for every dialect and set; the first failure in order is told
    results = validate_sources([(f"{module.name}.frag", text) for text, _, _ in checks])
    for (_, parts, where), result in zip(checks, results):
        if not result.ok:
            raise UserError(_first_error(module, result.messages, parts) + where)
    for precision in PRECISIONS:
        _check_functions(module, snippet_sets(module, precision))


#: a global declaration of an interface variable (a parameter line ends in , or ))
_GLOBAL = re.compile(r"^\s*(?:(?:uniform|varying|attribute|buffer)\s|layout\s*\(|"
                     r"(?:in|out)\s+\w+\s+\w+\s*(?:\[[^\]]*\])?\s*;)")


def _read(module: type[Module], path: Path) -> str:
    try:
        source = read_snippet(path)
    except UnicodeDecodeError as exc:
        raise UserError(f"module {module.name}: {path.name} is not UTF-8 text "
                        f"(byte {exc.start})") from None
    if "\0" in source:  # glslang stops reading there: the check passed a cut snippet
        n = source[:source.index("\0")].count("\n") + 1
        raise UserError(f"module {module.name}: {path.name}:{n}: a NUL byte (GLSL has no "
                        "such character; the validator stops reading at it)")
    for n, raw in enumerate(source.splitlines(), 1):
        if _GLOBAL.match(raw):  # compiled alone it passed; in a pair it redefines one
            raise UserError(f"module {module.name}: {path.name}:{n}: a snippet declares "
                            f"no uniform, input or output ({raw.strip()[:60]!r}): the "
                            "composer declares those from the module's params")
    if "#" in source.replace("#version", ""):
        for n, raw in enumerate(source.splitlines(), 1):
            if raw.lstrip().startswith("#"):
                raise UserError(f"module {module.name}: {path.name}:{n}: a preprocessor "
                                "directive in a snippet would reach every pair it is "
                                "composed into; write GLSL without it")
    return source


_UNDECLARED = re.compile(r"'(\w+)' : undeclared identifier")


def _need_hint(module: type[Module], message: str) -> str:
    """For glslang's "'V' : undeclared identifier" where V is a vector the module could
    ask for: which Need brings it in (the function then takes it as a parameter)."""
    m = _UNDECLARED.search(message)
    need = FRAGMENT_ARGUMENTS.get(m.group(1)) if m else None
    if m is None or need is None or need in module.needs:
        return ""
    return (f": {m.group(1)} is a parameter the module gets by declaring Need.{need.name} in "
            f"needs (then {module.function}() takes it, in the order "
            f"{', '.join(n.value for n in VECTOR_ORDER)})" if issubclass(module, BrdfModule)
            else f": {m.group(1)} is an argument the module gets by declaring "
            f"Need.{need.name} in needs")


def _first_error(module: type[Module], messages: str,
                 parts: list[tuple[Path, int, int]]) -> str:
    for raw in messages.splitlines():
        m = _LINE.match(raw.strip())
        if not m or m.group(1) != "ERROR":
            continue
        n = int(m.group(2))
        text = m.group(3).strip() + _need_hint(module, m.group(3))
        for path, first, count in parts:
            if first <= n < first + count:
                return f"module {module.name}: {path.name}:{n - first + 1}: {text}"
        return f"module {module.name}: {text}"
    return f"module {module.name}: glslang rejected its snippet: {messages.splitlines()[0]}"


def _check_functions(module: type[Module], sets: list[list[Path]]) -> None:
    """The functions the declaration names must be defined by its snippets."""
    if issubclass(module, QuantizerModule):
        wanted = [("float", module.diffuse_function, sets[0]),
                  ("float", module.specular_function, sets[1])]
    elif issubclass(module, LightModule):
        wanted = [("vec3", call.function, paths) for paths in sets
                  for call in module.calls() if isinstance(call, Call)]
    else:
        assert issubclass(module, BrdfModule)
        wanted = [(module.returns, module.function, paths) for paths in sets]
        if module.view_function:
            wanted += [(module.view_type, module.view_function, paths) for paths in sets]
    for returns, function, paths in wanted:
        text = "\n".join(read_snippet(p) for p in paths)
        if not re.search(rf"^\s*{returns}\s+{function}\s*\(", text, re.M):
            names = ", ".join(p.name for p in paths) or "no snippet file"
            raise UserError(f"module {module.name}: {names} does not define "
                            f"'{returns} {function}(...)' named by its declaration")
