"""``shadergen web --runtime-only DIR``: the runtime's files as the package has them, and
shadergen.bundle.js, one classic script whose global ``shadergen`` has the index's exports
(a file:// page loads no ES module). No browser: Node runs both."""

from __future__ import annotations

import json
import subprocess

import pytest

from shadergen.cli import main
from shadergen.web import runtime_files
from shadergen.web.runtime_package import BUNDLE

from .test_node_units import _node

#: what each form of the runtime gives: its exports' names and one function's result
PROBE = """
const names = Object.keys(m).sort();
console.log(JSON.stringify({ names, lookAt: [...m.lookAt([1, 2, 3], [0, 0, 0], [0, 1, 0])],
  shape: m.materialShape({ uniforms: [{ name: "uKd", type: "vec3", meaning: "Kd",
    feed: { source: "material", field: "kd", how: "colour" } }] }) }));
"""


def _run(script: str, *args: str) -> dict:
    done = subprocess.run([_node(), "--input-type=module", "-e", script, *args],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_runtime_only_writes_the_package_and_a_classic_bundle(tmp_path, capsys):
    out = tmp_path / "vendor" / "shadergen"
    assert main(["web", "--runtime-only", str(out)]) == 0
    files = runtime_files()
    assert sorted(p.name for p in out.iterdir()) == sorted([*files, BUNDLE])
    for name, content in files.items():
        assert (out / name).read_bytes() == content, name
    assert len(capsys.readouterr().out.splitlines()) == len(files) + 1  # each path written
    modules = _run(f"const m = await import({json.dumps((out / 'shadergen.js').as_uri())});"
                   + PROBE)
    # the classic script in a context of its own, as a <script src> runs it
    classic = _run("import vm from 'node:vm'; import fs from 'node:fs';\n"
                   "const context = {}; vm.createContext(context);\n"
                   "vm.runInContext(fs.readFileSync(process.argv[1], 'utf8'), context);\n"
                   "const m = context.shadergen;" + PROBE, str(out / BUNDLE))
    assert classic == modules
    assert {"Material", "Mesh", "threeMaterial", "materialShape"} <= set(modules["names"])
    assert modules["shape"] == "{kd: [r, g, b] (Kd)}"
    assert main(["web", "--runtime-only", str(out)]) == 0  # again: the same files replaced


@pytest.mark.parametrize("extra", [["examples/course.toml"], ["-o", "x"]])
def test_runtime_only_takes_no_scene_and_no_output(extra, capsys):
    assert main(["web", "--runtime-only", "rt", *extra]) == 2
    assert "--runtime-only DIR writes the runtime alone" in capsys.readouterr().err
