"""The runtime's pure logic under Node's own test runner (``node --test``): the matrix
helpers, the expression evaluator (also case by case against the Python one) and the
bundle ``shadergen web`` inlines. No browser; without Node the tests skip, under CI
(``CI`` set) they fail."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from shadergen.expressions import evaluate
from shadergen.web import HERE, runtime_source

from .test_web_runtime import EXPRESSIONS

NODE_TESTS = Path(__file__).resolve().parent / "node"


def _node() -> str:
    node = shutil.which("node")
    if node is None:
        if os.environ.get("CI"):
            pytest.fail("node is not installed; CI must run the runtime's unit tests")
        pytest.skip("node is not installed (the runtime's unit tests need Node >= 20)")
    return node


def test_the_node_unit_tests_pass(tmp_path):
    bundled = tmp_path / "shadergen.mjs"
    bundled.write_text(runtime_source(), encoding="utf-8")
    files = sorted(str(p) for p in NODE_TESTS.glob("*.test.mjs"))
    assert len(files) >= 3
    done = subprocess.run([_node(), "--test", *files], capture_output=True, text=True,
                          timeout=120, env={**os.environ, "SHADERGEN_BUNDLE": bundled.as_uri()})
    out = done.stdout + done.stderr
    assert done.returncode == 0, out[-4000:]
    counts = {k: int(v) for k, v in re.findall(r"^# (pass|fail|skipped) (\d+)$", out, re.M)}
    assert counts.get("fail") == 0 and counts.get("skipped") == 0, out[-2000:]
    assert counts.get("pass", 0) >= 11, out[-2000:]


def test_the_evaluator_in_node_matches_python():
    script = ("import { evaluateExpression } from %s;\n"
              "const cases = JSON.parse(process.argv[1]);\n"
              "console.log(JSON.stringify(cases.map(([t, v]) => evaluateExpression(t, v))));\n"
              % json.dumps((HERE / "expressions.js").as_uri()))
    done = subprocess.run([_node(), "--input-type=module", "-e", script,
                           json.dumps(EXPRESSIONS)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    for (text, values), value in zip(EXPRESSIONS, json.loads(done.stdout), strict=True):
        assert value == pytest.approx(evaluate(text, values), rel=1e-15, abs=1e-300), text
