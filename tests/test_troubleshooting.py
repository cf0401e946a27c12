"""The troubleshooting table of docs/troubleshooting.md is exactly what
scripts/troubleshooting.py writes from the hostile suite's cases marked readme=True
(tests/hostile/cases.py); the hostile suite itself checks each case (status 2, one line
naming the input, no file left)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("troubleshooting", ROOT / "scripts" /
                                              "troubleshooting.py")
troubleshooting = importlib.util.module_from_spec(spec)
sys.modules["troubleshooting"] = troubleshooting  # dataclasses look their module up there
spec.loader.exec_module(troubleshooting)


def test_the_table_comes_from_the_hostile_cases():
    from hostile.cases import CLI_CASES

    assert troubleshooting.CASES == [c for c in CLI_CASES if c.readme]
    assert len(troubleshooting.CASES) >= 24


def test_the_documented_table_is_current():
    text = (ROOT / "docs" / "troubleshooting.md").read_text(encoding="utf-8")
    begin, end = troubleshooting.BEGIN, troubleshooting.END
    assert begin in text, "add the table: python scripts/troubleshooting.py --write"
    current = text[text.index(begin):text.index(end) + len(end)]
    assert current == troubleshooting.table(), \
        "regenerate: python scripts/troubleshooting.py --write"
