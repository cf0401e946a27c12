"""shadergen.js as an npm package (shadergen/web/package.json): its version is the Python
package's, its declarations (shadergen.d.ts) name every export of the index and nothing
else, tsc type-checks a user's typed page against them as the package resolves them, and
the wheel installs the package's files."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tomllib
from fnmatch import fnmatch
from pathlib import Path

import pytest

from shadergen.version import __version__
from shadergen.web import HERE, runtime_files

from .serve import npm_package
from .test_node_units import _node

ROOT = HERE.parents[1]
NPM = Path(__file__).resolve().parent / "npm"
PACKAGE = json.loads((HERE / "package.json").read_text(encoding="utf-8"))


def test_the_package_json_names_the_runtime():
    assert PACKAGE["name"] == "shadergen"
    assert PACKAGE["version"] == __version__
    assert PACKAGE["type"] == "module"
    assert PACKAGE["exports"]["."] == {"types": "./shadergen.d.ts", "default": "./shadergen.js"}
    assert PACKAGE["types"] == "./shadergen.d.ts" and PACKAGE["main"] == "./shadergen.js"
    files = runtime_files()
    assert {"package.json", "shadergen.js", "shadergen.d.ts", "three.js"} <= set(files)
    # npm's "files": every runtime file, not the page's own code
    for name in files:
        if name != "package.json":
            assert any(fnmatch(name, p) for p in PACKAGE["files"] if not p.startswith("!")), name
            assert not any(fnmatch(name, p[1:]) for p in PACKAGE["files"] if p.startswith("!")), name
    assert "app.js" not in files and "index.html" not in files


def test_the_wheel_installs_the_package_files():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    patterns = data["tool"]["setuptools"]["package-data"]["shadergen.web"]
    for name in runtime_files():
        assert any(fnmatch(name, p) for p in patterns), f"{name} is not in the wheel ({patterns})"


def _exported_names() -> list[str]:
    script = ("const m = await import(%s); console.log(JSON.stringify(Object.keys(m).sort()));"
              % json.dumps((HERE / "shadergen.js").as_uri()))
    done = subprocess.run([_node(), "--input-type=module", "-e", script], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_the_declarations_name_every_export():
    text = (HERE / "shadergen.d.ts").read_text(encoding="utf-8")
    declared = sorted(re.findall(r"^export (?:declare )?(?:function|class|const) (\w+)", text, re.M))
    assert sorted(set(declared)) == _exported_names()


def tsc(folder: Path) -> subprocess.CompletedProcess[str]:
    compiler = npm_package("typescript") / "bin" / "tsc"
    return subprocess.run([_node(), str(compiler), "-p", str(folder / "tsconfig.json")],
                          capture_output=True, text=True, timeout=300, cwd=folder)


def typed_user(folder: Path, files: dict[str, bytes]) -> Path:
    """A user's folder: example.ts, and the package in node_modules/shadergen."""
    folder.mkdir()
    for name in ("example.ts", "tsconfig.json"):
        shutil.copy(NPM / name, folder / name)
    (folder / "package.json").write_text('{"type": "module"}\n', encoding="utf-8")
    package = folder / "node_modules" / "shadergen"
    package.mkdir(parents=True)
    for name, content in files.items():
        (package / name).write_bytes(content)
    return folder


@pytest.mark.full  # tsc with the DOM's declarations: 3 s, 9 s under load
def test_tsc_checks_a_typed_example_against_the_declarations(tmp_path):
    done = tsc(typed_user(tmp_path / "ok", runtime_files()))
    assert done.returncode == 0, done.stdout + done.stderr
    # sabotage: a declaration that takes anything leaves an expected error unused
    files = runtime_files()
    files["shadergen.d.ts"] = files["shadergen.d.ts"].replace(
        b"export function perspective(fovYDegrees: number,", b"export function perspective(fovYDegrees: any,")
    done = tsc(typed_user(tmp_path / "loose", files))
    assert done.returncode != 0 and "Unused '@ts-expect-error'" in done.stdout, done.stdout
