"""Every documented bad input: exit status 2, one line, its expected text, no file left,
and the README's troubleshooting table is exactly what the CLI prints today."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("troubleshooting", ROOT / "scripts" /
                                              "troubleshooting.py")
troubleshooting = importlib.util.module_from_spec(spec)
sys.modules["troubleshooting"] = troubleshooting  # dataclasses look their module up there
spec.loader.exec_module(troubleshooting)


@pytest.mark.parametrize("case", troubleshooting.CASES, ids=lambda c: c.what)
def test_bad_input_message(case):
    status, err = troubleshooting.run_case(case)
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert case.expect in lines[0]
    assert "Traceback" not in err


def test_readme_table_is_current():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    begin, end = troubleshooting.BEGIN, troubleshooting.END
    assert begin in text, "add the table: python scripts/troubleshooting.py"
    current = text[text.index(begin):text.index(end) + len(end)]
    assert current == troubleshooting.table(), "regenerate: python scripts/troubleshooting.py"
