"""``python -m bench.forms`` keeps working at a tiny size (it judges no timing), and its
auto column is the form the cost model picks."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import shadergen as sg
from shadergen.compose import forms

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.full  # the light-forms bench at smoke size (20 s)
def test_forms_bench_smoke():
    n = 1
    mat = sg.material("lambert", "blinn_phong")
    while forms.choose(mat.structure, (("positional", n + 1),), "glsl330") == (False, 1):
        n += 1
    past = n + 1  # the first count auto does not unroll
    done = subprocess.run([sys.executable, "-m", "bench.forms", "--n", f"1,2,3,{past}",
                           "--materials", "lambert+blinn_phong", "--forms",
                           "unrolled,loops,loops4,auto", "--size", "16", "--frames", "1",
                           "--repeats", "1"], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    rows = {line.split("|")[1].strip(): line for line in done.stdout.splitlines()
            if line.startswith("| ") and line.split("|")[1].strip().isdigit()}
    assert "(= unrolled)" in rows["2"]
    assert f"(= loops{forms.LOOP_STEP})" in rows[str(past)]
    assert "fit: FIXED =" in done.stdout
