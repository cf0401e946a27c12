"""The two tiers (pyproject.toml's ``full`` marker, scripts/test.sh): the fast tier keeps
what a change can break, the full tier adds the exhaustive walks, and together they are
every test."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _collected(*marker: str) -> set[str]:
    done = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q",
                           "-p", "no:cacheprovider", *marker],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return {line for line in done.stdout.splitlines() if "::" in line}


@pytest.fixture(scope="module")
def tiers() -> tuple[set[str], set[str], set[str]]:
    return _collected(), _collected("-m", "not full"), _collected("-m", "full")


def test_the_tiers_split_every_test(tiers):
    every, fast, full = tiers
    assert fast and full
    assert fast | full == every and not fast & full


def _in(tier: set[str], prefix: str) -> list[str]:
    return [t for t in tier if t.startswith(prefix)]


def test_the_fast_tier_holds_what_a_change_can_break(tiers):
    """The issue's list: every module's pairs through glslang, a GL draw per light kind and
    BRDF, the hostile CLI table, the web smoke test, the stiff catalogue on the default
    target."""
    every, fast, _ = tiers
    for whole in ("tests/test_every_module.py", "tests/hostile/test_hostile_cli.py",
                  "tests/hostile/test_hostile_api.py"):
        assert _in(every, whole) and set(_in(every, whole)) <= fast, whole
    assert "tests/web/test_web_command.py::test_the_files_of_a_page" in fast
    assert _in(fast, "tests/web/test_web_pixels.py::test_page_matches_render")
    stiff = [t for t in _in(every, "tests/accuracy/test_stiff.py::test_stiff_case")
             if "glsl330-highp" in t]
    assert stiff and set(stiff) <= fast


def test_the_full_tier_holds_the_exhaustive_walks(tiers):
    _, _, full = tiers
    assert "tests/test_cli.py::test_validate_all_passes_and_counts" in full
    assert _in(full, "tests/accuracy/test_reference_convergence.py")
    assert _in(full, "tests/test_leave_out_gl.py::test_every_declaration_is_active")
    assert _in(full, "tests/test_manifest.py::test_every_manifest_of_the_matrix")


def test_the_scripts_run_the_tiers():
    """scripts/test.sh's default run is the fast tier and --full runs both and the
    install check; CI runs --full."""
    script = (ROOT / "scripts" / "test.sh").read_text(encoding="utf-8")
    assert 'tier=(-m "not full")' in script and "install_check.sh" in script
    assert "scripts/test.sh --full" in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
