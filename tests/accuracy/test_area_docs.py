"""The area table's columns are explained under it and in docs/lights.md (issue 23:
`front` and `ref change` had no footnote)."""

from __future__ import annotations

import math
import re
from pathlib import Path

from shadergen.accuracy.area import COLUMNS, AreaRow, table

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _row(kind: str, ms: float) -> AreaRow:
    return AreaRow(kind, "lambert", "highp", 1.0, 0.1, 0.0, 0, 8, 1e-9, ms / 1e3,
                   p50=0.01, p99=0.5, max_region="near")


def _columns(text: str) -> list[str]:
    """The header's column names (separated by two spaces or more)."""
    return re.split(r"\s{2,}", text.splitlines()[0].strip())


def test_every_measured_column_has_a_footnote_under_the_table():
    for ms in (1.0, math.nan):  # with and without the front column
        text = table([_row("a", ms), _row("b", 2 * ms)], lambda kind: "s")
        notes = text.split("\n\n", 1)[1].splitlines()
        for name in _columns(text)[3:]:  # light, brdf, prec name themselves
            assert any(line.startswith(f"{name}: ") for line in notes), name
        assert ("front" in _columns(text)) == (not math.isnan(ms))


def test_docs_explain_every_column():
    text = (DOCS / "lights.md").read_text()
    part = text.split("### What the area tables say", 1)[1].split("\n### ", 1)[0]
    for name in COLUMNS:
        if name in ("max abs", "mean abs"):
            continue  # the tables quote them
        assert f"**{name}**" in part, name
