"""Checking a module's GLSL on its own, before it is ever composed.

A user module's snippets are compiled by glslang inside the same prelude the
composer gives them (guard constants, safeNormalize); glslang's
line numbers are mapped back to the snippet file's own lines, so the message
points where the user has to look.
"""

from __future__ import annotations

import re
from pathlib import Path

from .compose import GUARDS, precision_path
from .errors import UserError
from .glslang import validate_sources
from .modules import BrdfModule, LightModule, Module, QuantizerModule
from .templating import read_snippet, templates_dir

_LINE = re.compile(r"^(ERROR|WARNING): 0:(\d+): (.*)$")

#: the dialect each precision's snippets are checked in: mediump forms only ever
#: reach ES targets
_HEADER = {"highp": ["#version 330 core"],
           "mediump": ["#version 300 es", "precision mediump float;"]}


def _prelude(precision: str = "highp") -> str:
    column = 0 if precision == "highp" else 1
    guards = "\n".join(f"const float {name} = {values[column]};"
                       for name, values in GUARDS.items())
    return "\n".join([
        *_HEADER[precision],
        guards,
        read_snippet(precision_path(templates_dir() / "common.glsl", precision)),
        "",
    ])


def snippet_sets(module: type[Module]) -> list[list[Path]]:
    """Each list is compiled together: one per formula variant combination's files."""
    if issubclass(module, QuantizerModule):
        return [[module.part_path("diffuse")], [module.part_path("specular")]]
    sets = [module.snippet_paths(module.resolve_options(None))]
    for axis, choices in module.options.items():
        for choice in choices[1:]:
            given = {axis: choice}
            sets.append(module.snippet_paths(module.resolve_options(given)))
    return sets


def mediump_sets(sets: list[list[Path]]) -> list[list[Path]]:
    """The sets in which some file has a ``_mediump`` form, with those forms in."""
    out = []
    for paths in sets:
        swapped = [precision_path(p, "mediump") for p in paths]
        if swapped != paths:
            out.append(swapped)
    return out


def check_module(module: type[Module]) -> None:
    """Raise UserError with glslang's first message at the snippet's own line."""
    sets = snippet_sets(module)
    for precision, group in (("highp", sets), ("mediump", mediump_sets(sets))):
        prelude = _prelude(precision)
        for paths in group:
            parts: list[tuple[Path, int, int]] = []  # (file, first line, line count)
            text = prelude
            line = prelude.count("\n") + 1
            for path in paths:
                source = read_snippet(path)
                parts.append((path, line, source.count("\n") + 1))
                text += source + "\n"
                line += source.count("\n") + 1
            text += "void main() {}\n"
            result = validate_sources([(f"{module.name}.frag", text)])[0]
            if result.ok:
                continue
            raise UserError(_first_error(module, result.messages, parts))
    _check_functions(module, sets)
    _check_functions(module, [[precision_path(p, "mediump") for p in paths] for paths in sets])


def _first_error(module: type[Module], messages: str,
                 parts: list[tuple[Path, int, int]]) -> str:
    for raw in messages.splitlines():
        m = _LINE.match(raw.strip())
        if not m or m.group(1) != "ERROR":
            continue
        n = int(m.group(2))
        for path, first, count in parts:
            if first <= n < first + count:
                return f"module {module.name}: {path.name}:{n - first + 1}: {m.group(3).strip()}"
        return f"module {module.name}: {m.group(3).strip()}"
    return f"module {module.name}: glslang rejected its snippet: {messages.splitlines()[0]}"


def _check_functions(module: type[Module], sets: list[list[Path]]) -> None:
    """The functions the declaration names must be defined by its snippets."""
    returns = "vec3" if issubclass(module, LightModule) else "float"
    if issubclass(module, QuantizerModule):
        wanted = [(returns, module.diffuse_function, sets[0]),
                  (returns, module.specular_function, sets[1])]
    else:
        wanted = [(returns, module.function, paths) for paths in sets]
        if issubclass(module, LightModule) and not module.ambient:
            wanted += [(returns, module.radiance_function, paths) for paths in sets]
        if issubclass(module, BrdfModule) and module.view_function:
            wanted += [(module.view_type, module.view_function, paths) for paths in sets]
    for returns, function, paths in wanted:
        text = "\n".join(read_snippet(p) for p in paths)
        if not re.search(rf"^\s*{returns}\s+{function}\s*\(", text, re.M):
            names = ", ".join(p.name for p in paths)
            raise UserError(f"module {module.name}: {names} does not define "
                            f"'{returns} {function}(...)' named by its declaration")
