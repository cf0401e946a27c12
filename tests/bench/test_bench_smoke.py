"""The benchmark keeps working: `shadergen bench --smoke` runs everything at a tiny size."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from bench.run import CONTENDERS, LOOPS
from bench.scenes import SCENES

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.full  # a whole bench run at smoke size (35-50 s)
def test_smoke_run_prints_the_tables_and_writes_json(tmp_path):
    out = tmp_path / "bench.json"
    shadergen = Path(sys.executable).with_name("shadergen")
    done = subprocess.run([str(shadergen), "bench", "--smoke", "--quiet", "--json", str(out)],
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    text = done.stdout
    assert "generated / hand-written" in text and "über / generated" in text
    for scene in SCENES:
        assert f"| {scene.number}. {scene.title} |" in text
    results = json.loads(out.read_text())
    assert len(results["scenes"]) == len(SCENES)
    for row in results["scenes"]:
        # the light-loop form is a fourth contender exactly where two lights share a kind
        many = any(n > 1 for kind, n in SCENES[row["scene"] - 1].lights.counts
                   if kind != "ambient")
        assert set(row["frame_median_s"]) == set(CONTENDERS) | ({LOOPS} if many else set())
        if many:
            # a loop is smaller code than the unrolled blocks
            assert row["spirv"][LOOPS]["fragment"] < row["spirv"]["generated"]["fragment"]
        for value in (*row["frame_median_s"].values(), *row["ratios"].values(),
                      *row["spirv_ratios"].values()):
            assert math.isfinite(value) and value > 0
        assert row["spirv"]["über"]["fragment"] > row["spirv"]["hand-written"]["fragment"]
    assert results["animation"]["later_programs"] == 0
    # smoke sizes say nothing about speed: timing targets are left unjudged
    judged = {t["target"]: t["met"] for t in results["targets"]}
    assert judged["scene 1: frame time generated / hand-written"] is None
    assert judged["programs compiled after the first frame"] is True


def test_python_dash_m_bench_is_the_same_entry_point():
    done = subprocess.run([sys.executable, "-m", "bench", "--help"], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    assert "--smoke" in done.stdout and "--json" in done.stdout


def test_markdown_update_keeps_the_prose_round_the_tables():
    from bench.report import BEGIN, END, update

    doc = f"# Title\n\nprose\n\n{BEGIN}\n\nold table\n{END}\n\nfindings\n"
    new = update(doc, "| new | table |\n")
    assert new.startswith("# Title\n\nprose\n\n") and new.endswith(f"{END}\n\nfindings\n")
    assert "new | table" in new and "old table" not in new
    assert update("no markers", "tables") == "tables"


def test_python_m_bench_checks_its_flags_as_shadergen_bench_does(tmp_path):
    """`python -m bench` goes through the same parser and checks as `shadergen bench`:
    a bad value is one line with exit status 2 before any measuring."""
    for flags, said in ((["--frames", "0"], "--frames 0"), (["--size", "1e9"], "'1e9'"),
                        (["--json", str(tmp_path / "no" / "x.json")], "does not exist")):
        done = subprocess.run([sys.executable, "-m", "bench", *flags], cwd=ROOT,
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 2, (flags, done.stderr)
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and said in lines[0], (flags, done.stderr)
