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

from shadergen.errors import UserError
from shadergen.expressions import MAX_DEPTH, MAX_LENGTH, evaluate
from shadergen.web import HERE, runtime_source

from .test_web_runtime import EXPRESSIONS, REFUSED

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
    # three.test.mjs skips without npm's three (tests/web/npm): allowed only where npm is
    # absent outside CI (scripts/setup.sh installs it wherever npm is)
    three_missing = not (NODE_TESTS.parent / "npm" / "node_modules" / "three").is_dir()
    may_skip = three_missing and shutil.which("npm") is None and not os.environ.get("CI")
    assert counts.get("fail") == 0 and (may_skip or counts.get("skipped") == 0), out[-2000:]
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


#: where JavaScript's arithmetic gives inf, NaN or a signed zero, and Python's would raise
#: or pick another: the Python evaluator gives what the browser does
IEEE = [("1 / a", {"a": 0.0}), ("-1 / a", {"a": 0.0}), ("1 / -a", {"a": 0.0}),
        ("a / a", {"a": 0.0}), ("sqrt(-a)", {"a": 1.0}), ("cos(a * 1e400)", {"a": 1.0}),
        ("max(a * 1e400 - a * 1e400, 1)", {"a": 1.0}), ("max(1, a * 1e400 - a * 1e400)", {"a": 1.0}),
        ("min(a, 0)", {"a": -0.0}), ("min(0, a)", {"a": -0.0}), ("max(a, 0)", {"a": -0.0}),
        ("max(0, a)", {"a": -0.0}), ("sqrt(-a)", {"a": 0.0}), ("1e400 * a", {"a": -1.0}),
        ("a * 1e308 * 10", {"a": 1.0})]

#: past the limits: refused alike, in one line (Python's ast raised RecursionError)
LIMITS = ["+".join(["a"] * 6000), "a" + " + a" * (MAX_LENGTH // 4 + 1), "(" * (MAX_DEPTH + 1)
          + "a" + ")" * (MAX_DEPTH + 1), "-" * (MAX_DEPTH + 1) + "a",
          "max(" * (MAX_DEPTH + 1) + "a" + ", a)" * (MAX_DEPTH + 1),
          "(" * MAX_DEPTH + "a" + ")" * MAX_DEPTH, "-" * MAX_DEPTH + "a",
          " + ".join(["a"] * 200)]


def _node_results(cases):
    """[value as text, or the error's message] for each (text, values) in Node."""
    script = ("import { evaluateExpression } from %s;\n"
              "const cases = JSON.parse(process.argv[1]);\n"
              "console.log(JSON.stringify(cases.map(([t, v]) => { try {\n"
              "  const x = evaluateExpression(t, v); return Object.is(x, -0) ? '-0' : String(x);\n"
              "} catch (e) { return { error: e.message }; } })));\n"
              % json.dumps((HERE / "expressions.js").as_uri()))
    done = subprocess.run([_node(), "--input-type=module", "-e", script, json.dumps(cases)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _python_result(text, values):
    try:
        x = evaluate(text, values)
    except UserError as exc:
        return {"error": str(exc)}
    if x == 0 and str(x).startswith("-"):
        return "-0"
    return {"inf": "Infinity", "-inf": "-Infinity", "nan": "NaN"}.get(str(x), x)


def test_the_evaluators_agree_on_infinities_nans_and_zeros():
    for (text, values), got in zip(IEEE, _node_results(IEEE), strict=True):
        want = _python_result(text, values)
        if isinstance(want, float):
            assert float(got) == want, text
        else:
            assert got == want, (text, values, got, want)


def test_the_evaluators_refuse_alike_in_one_line():
    """The same parser: what one refuses the other refuses, with the same message."""
    cases = [[t, {"a": 1.0}] for t in [*REFUSED, *LIMITS]]
    for (text, values), got in zip(cases, _node_results(cases), strict=True):
        want = _python_result(text, values)
        assert got == (want if isinstance(want, dict) else str(float(want)).removesuffix(".0")), text
        if isinstance(want, dict):
            assert "\n" not in want["error"] and len(want["error"]) < 300, text
    refused = [t for t, g in zip([*REFUSED, *LIMITS], _node_results(cases)) if isinstance(g, dict)]
    assert len(refused) == len(REFUSED) + 5  # the last three are within the limits


def test_the_stage_in_node_matches_python():
    """stage.js (the background's stage at run time) against Output.apply, every tone map x
    encoding, on greys from 0 to 1e4, random colours and each module's stiff inputs, at
    three exposures: both are float64 with the same operations, so they agree to a few ulp
    (1e-12 on values in [0, 1]; a formula's constant off in its 4th digit moves 1e-4)."""
    import numpy as np

    from shadergen.output import ENCODINGS, TONE_MAPS, Output

    rng = np.random.default_rng(26)
    stiff = [s for m in (*TONE_MAPS.values(), *ENCODINGS.values()) for s, _ in m.stiff]
    greys = np.concatenate([[0.0], np.geomspace(1e-4, 1e4, 60), stiff])
    colours = np.concatenate([np.repeat(greys[:, None], 3, 1),
                              10.0 ** rng.uniform(-4, 4, (60, 3))])
    cases, want = [], []
    for tone in TONE_MAPS:
        for encoding in ENCODINGS:
            for exposure in (0.25, 1.0, 3.0):
                output = Output(tone, encoding, exposure)
                cases.append([{"tone_map": tone, "encoding": encoding, "exposure": exposure},
                              colours.tolist()])
                want.append(output.apply(colours))
    script = ("import { stageValue } from %s;\n"
              "const cases = JSON.parse(require('fs').readFileSync(0, 'utf8'));\n"
              % json.dumps((HERE / "stage.js").as_uri()))
    script = script.replace("require('fs')", "(await import('node:fs'))")
    script += ("console.log(JSON.stringify(cases.map(([o, rows]) => "
               "rows.map((rgb) => stageValue(o, rgb)))));\n")
    done = subprocess.run([_node(), "--input-type=module", "-e", script],
                          input=json.dumps(cases), capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    for case, g, w in zip(cases, got, want):
        assert np.abs(np.array(g) - w).max() < 1e-12, case[0]
    # the sabotage: Reinhard's values against Narkowicz's expected ones are far off
    by = {(c[0]["tone_map"], c[0]["encoding"], c[0]["exposure"]): i for i, c in enumerate(cases)}
    wrong = np.array(got[by["reinhard", "srgb", 1.0]]) - want[by["aces", "srgb", 1.0]]
    assert np.abs(wrong).max() > 1e-3
