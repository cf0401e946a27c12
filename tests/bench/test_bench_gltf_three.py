"""The glTF frame-time bench (bench/gltf_three.py) keeps working: a tiny canvas and 3
frames, every contender's row printed. Judges no timing."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _needs(reason: str) -> None:
    """As tests/web/conftest.py's browser fixture: skip, but fail under CI."""
    if os.environ.get("CI"):
        pytest.fail(f"{reason}; CI installs it (scripts/test.sh) and must run it")
    pytest.skip(reason)


@pytest.mark.full  # a Chromium of its own and three compiles a contender (10-20 s)
@pytest.mark.parametrize("asset", ["grid", "maps", "alpha"])
def test_smoke_run_prints_every_row(tmp_path, asset):
    from tests.web.conftest import chromium_path

    try:
        import playwright  # noqa: F401
    except ImportError:
        _needs("Playwright for Python is not installed")
    if chromium_path() is None:
        _needs("Chromium is not installed (Debian/Ubuntu: apt-get install chromium)")
    if not (ROOT / "tests" / "web" / "npm" / "node_modules" / "three" / "package.json").is_file():
        _needs("npm's three is not installed in tests/web/npm (scripts/setup.sh)")
    out = tmp_path / "gltf_three.json"
    done = subprocess.run([sys.executable, "-m", "bench.gltf_three", "--size", "48x32",
                           "--frames", "3", "--warmup", "1", "--compiles", "2",
                           "--asset", asset, "--json", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    from bench.gltf_three import LABELS

    for label in LABELS.values():
        assert f"| {label} |" in done.stdout, done.stdout
    assert "shadergen / it" in done.stdout and "SwiftShader" in done.stdout
    results = json.loads(out.read_text())
    assert results["asset"] == asset
    assert [r["name"] for r in results["rows"]] == list(LABELS)
    for row in results["rows"]:
        assert len(row["first_draws_ms"]) == 2 and row["median_ms"] > 0 and row["mean_level"] > 0
