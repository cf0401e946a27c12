"""The runtime's ES modules and the bundle ``shadergen web`` inlines (shadergen/web/bundle.py):
every module follows the line-based rule, each name a module uses from another is imported,
the bundle exports exactly the index's names and a module that breaks the rule is refused. No
browser."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from shadergen.web import HERE, runtime_source
from shadergen.web.bundle import INDEX, BundleError, bundle, modules

#: the folder's scripts that are not runtime modules: the page's own code
NOT_MODULES = {"app.js"}


def _code(lines: list[str]) -> str:
    """A module's code without comments and string contents (a rough cut, enough to
    find the names it uses)."""
    text = "\n".join(lines)
    text = re.sub(r"/\*.*?\*/|//[^\n]*", " ", text, flags=re.S)
    return re.sub(r'"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', '""', text)


def test_every_module_follows_the_rule_and_is_bundled():
    index, order = modules(HERE)
    on_disk = {p.stem for p in HERE.glob("*.js")} - {Path(INDEX).stem} - {
        Path(n).stem for n in NOT_MODULES}
    assert {m.name for m in order} == on_disk  # no module left out of the bundle
    for mod in order:
        assert mod.comment[0].startswith(f"// {mod.name}.js: "), mod.name  # says what it is
        assert len(mod.body) + len(mod.comment) <= 400


def _unmatched_imports(folder: Path) -> dict[str, tuple[dict, dict]]:
    """Each module whose imports differ from the names it uses from the others:
    module -> (used, imported)."""
    _, order = modules(folder)
    owner = {name: mod.name for mod in order for name in mod.declared}
    out = {}
    for mod in order:
        code = _code(mod.body)
        # a name used: not a property (.name) nor an object key (name:)
        used = {n for n in owner if re.search(rf"(?<![.\w$]){re.escape(n)}(?![\w$]|\s*:(?!:))",
                                              code)}
        wanted: dict[str, list[str]] = {}
        for n in sorted(used):
            if owner[n] != mod.name:
                wanted.setdefault(owner[n], []).append(n)
        imported = {k: sorted(v) for k, v in mod.imports.items()}
        if wanted != imported:
            out[mod.name] = (wanted, imported)
    return out


def test_each_module_imports_what_it_uses_from_another(tmp_path):
    assert _unmatched_imports(HERE) == {}
    folder = _copy(tmp_path)  # a name used but not imported is found
    _edit(folder / "programs.js", 'import { transpose } from "./matrices.js";\n', "")
    assert set(_unmatched_imports(folder)) == {"programs"}
    folder = _copy(tmp_path / "unused")  # and a name imported but not used
    _edit(folder / "scenes.js", "import { multiply4,", "import { multiply4, identity4,")
    assert set(_unmatched_imports(folder)) == {"scenes"}


def test_the_bundle_exports_the_index_names_and_nothing_else():
    index, order = modules(HERE)
    public = sorted(n for names in index.imports.values() for n in names)
    text = runtime_source()
    assert sorted(re.findall(r"^export (?:function|class|const) (\w+)", text, re.M)) == public
    assert not re.search(r"^import\b", text, re.M)
    assert text.startswith("\n".join(index.comment))
    names = {"Material", "Mesh", "Scene", "LightFrame", "Texture", "compileExpression",
             "lookAt", "perspective", "normalMatrix", "MANIFEST_VERSION"}
    assert names <= set(public)
    # each module's code is in the bundle as it is written, less its imports
    for mod in order:
        body = "\n".join(line.removeprefix("export ") for line in mod.body).strip()
        assert body in "\n".join(line.removeprefix("export ") for line in text.splitlines())


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "web"
    folder.mkdir(parents=True)
    for p in HERE.glob("*.js"):
        shutil.copy(p, folder / p.name)
    assert bundle(folder) == runtime_source()
    return folder


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, old
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


SABOTAGE = [
    ("an import cycle", "matrices.js", 'import { shown, finiteNumbers } from "./checks.js";',
     'import { shown, finiteNumbers } from "./checks.js";\n'
     'import { LightFrame } from "./lights.js";',
     "an import cycle: shadergen -> programs -> matrices -> lights -> matrices"),
    ("an import after the code", "checks.js", "\nexport function shown",
     '\nimport { identity4 } from "./matrices.js";\nexport function shown',
     "imports come first"),
    ("a default export", "scenes.js", "export class Scene", "export default class Scene",
     "exports are `export function"),
    ("an exported let", "textures.js", "export const LINEAR8_TOLERANCE",
     "export let LINEAR8_TOLERANCE", "export only function, class or const"),
    ("export braces", "lights.js", "export class LightFrame",
     "export { LightFrame };\nclass LightFrame", "imports come first"),
    ("a missing module", "scenes.js", '"./lights.js"', '"./light.js"', "no module light.js"),
    ("a name not exported", "scenes.js", "import { multiply4,", "import { multiply4, sub3,",
     "does not export"),
    ("a renamed import", "scenes.js", "import { multiply4,", "import { multiply4 as m4,",
     "only plain names"),
    ("one name in two modules", "lights.js", "export class LightFrame",
     "function shown() {}\nexport class LightFrame", "declared in checks.js and lights.js"),
    ("an unfinished import", "scenes.js", '} from "./textures.js";', "} from textures;",
     "does not end with"),
    ("code in the index", "shadergen.js", 'export { Scene } from "./scenes.js";',
     'export { Scene } from "./scenes.js";\nconst x = 1;', "only its comment and re-exports"),
    ("a module with no comment", "expressions.js", "// expressions.js: ", "const Q = 1; // ",
     "starts with its comment"),
]


@pytest.mark.parametrize("what, file, old, new, error", SABOTAGE, ids=[s[0] for s in SABOTAGE])
def test_a_module_that_breaks_the_rule_is_refused(tmp_path, what, file, old, new, error):
    folder = _copy(tmp_path)
    _edit(folder / file, old, new)
    with pytest.raises(BundleError, match=error):
        bundle(folder)

