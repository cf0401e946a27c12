"""shadergen.js as one ES module, from the modules it is written in.

The runtime is ES modules in this folder, one per concern, and ``shadergen.js``, an index
that re-exports their public names. A page opened from ``file://`` imports no module, so
``shadergen web`` inlines the runtime as one script; :func:`bundle` makes that script by a
line-based rule that every module follows (``tests/web/test_runtime_modules.py`` checks
them all):

* a module starts with its comment (``//`` lines), then its imports, then its code;
* an import starts at column 0 with ``import {`` and ends on the first line that ends
  with ``} from "./NAME.js";`` (a module of this folder); it names names only;
* a module exports only by a declaration at column 0: ``export function NAME``,
  ``export class NAME`` or ``export const NAME``;
* every top-level declaration starts at column 0, and no two modules declare one name
  (the bundle is one scope);
* the index is its comment, then only re-exports,
  ``export { NAMES } from "./NAME.js";`` (on one line or several).

The bundle is the index's comment, then each module after the modules it imports
(depth first, in the index's order), its imports dropped; a declaration keeps its
``export`` only where the index re-exports the name, so the bundle exports exactly the
index's names. Any other shape is an error naming the file and line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

INDEX = "shadergen.js"

_FROM = re.compile(r'^(?P<names>.*)\}\s*from\s*"\./(?P<module>[a-z_][a-z0-9_]*)\.js";$')
_DECLARATION = re.compile(r"^(?P<export>export )?(?:async )?(?:function\*?|class|const|let|var)"
                          r"\s+(?P<name>[A-Za-z_$][\w$]*)")
_NAME = re.compile(r"^[A-Za-z_$][\w$]*$")


class BundleError(ValueError):
    """A module that does not follow the rule above."""


@dataclass
class Module:
    name: str
    comment: list[str] = field(default_factory=list)
    imports: dict[str, list[str]] = field(default_factory=dict)  # module -> names
    body: list[str] = field(default_factory=list)
    declared: dict[str, bool] = field(default_factory=dict)  # name -> exported


def _statement(lines: list[str], i: int, path: Path, keyword: str) -> tuple[str, list[str], int]:
    """The ``keyword { NAMES } from "./M.js";`` statement starting at line ``i``: the
    module, its names and the line after it."""
    text = lines[i][len(keyword):].strip()
    j = i
    while not _FROM.match(text.strip()):
        j += 1
        if j == len(lines) or lines[j].startswith((keyword, "//")) or not lines[j].strip():
            raise BundleError(f"{path.name}:{i + 1}: a {keyword}statement that does not end "
                              f'with `}} from "./NAME.js";` (line-based rule: bundle.py)')
        text += " " + lines[j].strip()
    m = _FROM.match(text.strip())
    assert m is not None
    names = [n.strip() for n in m["names"].split(",") if n.strip()]
    bad = [n for n in names if not _NAME.match(n)]
    if bad or not names:
        raise BundleError(f"{path.name}:{i + 1}: {keyword}names {bad or '(none)'}: "
                          "only plain names (no `as`, no default, no `*`)")
    return m["module"], names, j + 1


def parse(path: Path, index: bool = False) -> Module:
    """A module (or the index) read by the rule; a :class:`BundleError` where it breaks it."""
    lines = path.read_text(encoding="utf-8").splitlines()
    mod = Module(path.stem)
    i = 0
    while i < len(lines) and lines[i].startswith("//"):
        mod.comment.append(lines[i])
        i += 1
    if not mod.comment:
        raise BundleError(f"{path.name}:1: a module starts with its comment (// lines)")
    keyword = "export {" if index else "import {"
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith(keyword):
            module, names, i = _statement(lines, i, path, keyword)
            if module in mod.imports:
                raise BundleError(f"{path.name}:{i}: {module}.js named twice")
            mod.imports[module] = names
        else:
            break
    mod.body = lines[i:]
    if index and mod.body:
        raise BundleError(f"{path.name}:{i + 1}: the index holds only its comment and "
                          f"re-exports, not {lines[i]!r}")
    for n, line in enumerate(mod.body, i + 1):
        if re.match(r"\s*(import|export)\b", line) and not _DECLARATION.match(line):
            raise BundleError(f"{path.name}:{n}: {line.strip()!r}: imports come first and "
                              "exports are `export function|class|const NAME` at column 0")
        if (m := _DECLARATION.match(line)) is not None:
            if m["export"] and not re.match(r"^export (?:function|class|const) ", line):
                raise BundleError(f"{path.name}:{n}: export only function, class or const")
            if m["name"] in mod.declared:
                raise BundleError(f"{path.name}:{n}: {m['name']} declared twice")
            mod.declared[m["name"]] = bool(m["export"])
    return mod


def modules(folder: Path) -> tuple[Module, list[Module]]:
    """The index and the modules it needs, each after those it imports."""
    index = parse(folder / INDEX, index=True)
    parsed: dict[str, Module] = {}
    order: list[Module] = []

    def visit(name: str, chain: tuple[str, ...]) -> Module:
        if name in chain:
            raise BundleError(f"an import cycle: {' -> '.join((*chain, name))}")
        if name not in parsed:
            path = folder / f"{name}.js"
            if name == index.name or not path.is_file():
                raise BundleError(f"{' -> '.join(chain)}: no module {name}.js in {folder.name}/")
            parsed[name] = parse(path)
        mod = parsed[name]
        if mod not in order:
            for dep, names in mod.imports.items():
                _exports(visit(dep, (*chain, name)), names, f"{name}.js")
            order.append(mod)
        return mod

    for name, names in index.imports.items():
        _exports(visit(name, (index.name,)), names, INDEX)
    owner: dict[str, str] = {}
    for mod in order:
        for name in mod.declared:
            if name in owner:
                raise BundleError(f"{name} is declared in {owner[name]}.js and {mod.name}.js: "
                                  "the bundle is one scope")
            owner[name] = mod.name
    return index, order


def _exports(mod: Module, names: list[str], by: str) -> None:
    missing = [n for n in names if not mod.declared.get(n)]
    if missing:
        raise BundleError(f"{by} imports {', '.join(missing)} from {mod.name}.js, "
                          "which does not export it")


def bundle(folder: Path) -> str:
    """The runtime as one ES module: see the module docstring for the rule."""
    index, order = modules(folder)
    public = {n for names in index.imports.values() for n in names}
    out = [*index.comment]
    for mod in order:
        body = list(mod.body)
        for k, line in enumerate(body):
            m = _DECLARATION.match(line)
            if m is not None and m["export"] and m["name"] not in public:
                body[k] = line[len("export "):]
        while body and not body[0].strip():
            body.pop(0)
        out += ["", *mod.comment, "", *body]
    return "\n".join(out) + "\n"
