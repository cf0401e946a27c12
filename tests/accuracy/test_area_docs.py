"""The area table's columns are explained under it and in docs/lights.md (issue 23:
`front` and `ref change` had no footnote), and docs' area CSVs have the columns and rows
the measurement makes now (p50, p99, the region of the max, near-emitter fragments), for
every kind x BRDF x precision of the registry."""

from __future__ import annotations

import csv
import dataclasses
import math
import re
from pathlib import Path

import pytest

from shadergen.accuracy.area import COLUMNS, REGIONS, AreaRow, area_kinds, brdf_materials, table
from shadergen.commands.accuracy import AREA_PRECISIONS
from shadergen.registry import DEFAULT_REGISTRY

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


def _shape_files() -> dict[str, Path]:
    """docs' CSV of each area shape: docs/area.csv for the sphere (the first one made),
    docs/SHAPE.csv for the others (docs/lights.md)."""
    shapes = {DEFAULT_REGISTRY.light(k).area_shape for k in area_kinds(DEFAULT_REGISTRY)}
    return {s: DOCS / ("area.csv" if s == "sphere" else f"{s}.csv") for s in shapes}


@pytest.mark.parametrize("shape", sorted(_shape_files()))
def test_docs_csv_has_every_column_and_row(shape):
    """Each shape's CSV has AreaRow's columns (p50, p99, max_region, the regions' maxima
    and counts) and a row per kind of the shape x BRDF x precision, none twice."""
    with _shape_files()[shape].open(newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        assert reader.fieldnames == [x.name for x in dataclasses.fields(AreaRow)]
    kinds = [k for k in area_kinds(DEFAULT_REGISTRY)
             if DEFAULT_REGISTRY.light(k).area_shape == shape]
    want = [(k, b, p) for _, p in AREA_PRECISIONS for k in kinds
            for b, _ in brdf_materials(DEFAULT_REGISTRY)]
    assert sorted((r["kind"], r["brdf"], r["precision"]) for r in rows) == sorted(want)
    for r in rows:
        assert r["max_region"] in REGIONS
        assert int(r["nonfinite"]) == 0
        counts = sum(int(r[f"n_{name}"]) for name in REGIONS)
        assert counts == int(r["samples"])
        # the near-emitter fragments are measured: every kind has some within R / 2
        assert int(r["n_near"]) + int(r["n_inside"]) > 0
        assert float(r["max_abs"]) == max(float(r[f"max_{name}"]) for name in REGIONS
                                          if int(r[f"n_{name}"]))


# -- docs/lights.md's area tables, made from the CSVs ----------------------------------

TITLES = {"lambert": "Lambert", "oren_nayar": "Oren-Nayar", "blinn_phong": "Blinn-Phong",
          "cook_torrance": "Cook-Torrance"}
#: an approximation holds in a region where its largest error there is under 1 % of the
#: samples' light colour (4)
HOLDS = 0.04
SECTIONS = {"sphere": "### Sphere lights", "rect": "### Rectangle lights",
            "tube": "### Tube lights"}


def number(x: float) -> str:
    """Two significant digits as docs/lights.md writes them (2.3e-4, 0.036, 3.8, 317)."""
    if math.isnan(x):
        return "-"
    if x == 0:
        return "0"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 0.01:
        return f"{x:.2g}"
    return f"{x:.1e}".replace("e-0", "e-")


def _load(path: Path) -> dict[tuple[str, str, str], dict[str, str]]:
    with path.open(newline="") as f:
        return {(r["kind"], r["brdf"], r["precision"]): r for r in csv.DictReader(f)}


def _kinds(rows: dict[tuple[str, str, str], dict[str, str]]) -> list[str]:
    return list(dict.fromkeys(k for k, _, _ in rows))


def errors_table(rows: dict[tuple[str, str, str], dict[str, str]]) -> str:
    """Max abs / p99 / p50 per kind and BRDF (highp), and the median frame time over the
    kind's BRDF rows."""
    out = ["| kind | " + " | ".join(TITLES.values()) + " | ms |",
           "| --- |" + " --- |" * (len(TITLES) + 1)]
    for k in _kinds(rows):
        cells = [" / ".join(number(float(rows[(k, b, "highp")][c]))
                            for c in ("max_abs", "p99", "p50")) for b in TITLES]
        ms = sorted(1e3 * float(r["frame"]) for (kk, _, p), r in rows.items()
                    if kk == k and p == "highp")
        median = 0.5 * (ms[(len(ms) - 1) // 2] + ms[len(ms) // 2])
        out.append(f"| `{k}` | " + " | ".join(cells) + f" | {number(median)} |")
    return "\n".join(out)


def regions_table(rows: dict[tuple[str, str, str], dict[str, str]]) -> str:
    """The largest error in each region, Lambert and Cook-Torrance (highp)."""
    out = ["| kind | BRDF | " + " | ".join(REGIONS) + " | max at |",
           "| --- | --- |" + " ---: |" * len(REGIONS) + " --- |"]
    for b in ("lambert", "cook_torrance"):
        for k in _kinds(rows):
            r = rows[(k, b, "highp")]
            cells = [number(float(r[f"max_{n}"])) if int(r[f"n_{n}"]) else "-"
                     for n in REGIONS]
            out.append(f"| `{k}` | {TITLES[b]} | " + " | ".join(cells)
                       + f" | {r['max_region']} |")
    return "\n".join(out)


def holds(r: dict[str, str]) -> str:
    """The regions where the row's largest error is under HOLDS ('all', 'none')."""
    have = [n for n in REGIONS if int(r[f"n_{n}"])]
    ok = [n for n in have if float(r[f"max_{n}"]) < HOLDS]
    return "all" if ok == have else ", ".join(ok) or "none"


def holds_table(rows: dict[tuple[str, str, str], dict[str, str]]) -> str:
    out = ["| kind | " + " | ".join(TITLES.values()) + " |",
           "| --- |" + " --- |" * len(TITLES)]
    for k in _kinds(rows):
        out.append(f"| `{k}` | " + " | ".join(holds(rows[(k, b, "highp")]) for b in TITLES)
                   + " |")
    return "\n".join(out)


@pytest.mark.parametrize("shape", sorted(SECTIONS))
def test_docs_tables_are_the_csvs(shape):
    """docs/lights.md's three tables per shape (errors, regions, where each holds) are its
    CSV's numbers, as errors_table, regions_table and holds_table write them."""
    text = (DOCS / "lights.md").read_text()
    part = text.split(SECTIONS[shape] + "\n", 1)[1].split("\n### ", 1)[0]
    rows = _load(_shape_files()[shape])
    for make in (errors_table, regions_table, holds_table):
        assert make(rows) in part, make.__name__


def test_every_shape_has_a_section():
    assert set(SECTIONS) == set(_shape_files())


# -- a second draw of the fragments (issue 23: an independent seed gives the same table
# within a stated factor) --------------------------------------------------------------

#: the second draw's seed (`--seed 2`), beside each shape's CSV as SHAPE_seed2.csv
SECOND_SEED = 2
#: the columns compared: a row's largest error, its 99th percentile and its mean
DRAW_COLUMNS = ("max_abs", "p99", "mean_abs")
#: values under this are float32 rounding (an exact form's p50 is 1e-7; 1e-3 is a
#: thousandth of the samples' light colour 4), where a ratio says nothing
DRAW_FLOOR = 1e-3


def _second_files() -> dict[str, Path]:
    return {s: p.with_name(f"{p.stem}_seed{SECOND_SEED}.csv")
            for s, p in _shape_files().items()}


def draw_factors(first: dict, second: dict) -> dict[str, float]:
    """Per column, the largest factor between the two draws' values of a highp row (both
    at least DRAW_FLOOR)."""
    out = {}
    for c in DRAW_COLUMNS:
        ratios = [max(x / y, y / x) for k in first if k[2] == "highp"
                  for x, y in [(float(first[k][c]), float(second[k][c]))]
                  if min(x, y) >= DRAW_FLOOR]
        out[c] = max(ratios)
    return out


def draw_agreement(first: dict, second: dict) -> tuple[int, int]:
    """How many highp rows' 'holds' verdicts the two draws share, of how many."""
    keys = [k for k in first if k[2] == "highp"]
    return sum(holds(first[k]) == holds(second[k]) for k in keys), len(keys)


def second_draw_sentence(shape: str) -> str:
    first, second = _load(_shape_files()[shape]), _load(_second_files()[shape])
    f = draw_factors(first, second)
    same, total = draw_agreement(first, second)
    return (f"`{shape}`: max {f['max_abs']:.2g}x, p99 {f['p99']:.2g}x, mean "
            f"{f['mean_abs']:.2g}x; {same} of {total} verdicts")


@pytest.mark.parametrize("shape", sorted(SECTIONS))
def test_a_second_draw_is_the_table_within_the_stated_factors(shape):
    """docs/lights.md states, per shape, the largest factor between the tables of two
    draws of the fragments (the CSVs at the tables' seed and at --seed 2, each measured by
    the command) and how many 'holds' verdicts they share: the numbers these CSVs give.
    The second draw is another one: its rows are the first's, its values are not."""
    first, second = _load(_shape_files()[shape]), _load(_second_files()[shape])
    assert set(first) == set(second)
    assert any(first[k]["max_abs"] != second[k]["max_abs"] for k in first)
    assert second_draw_sentence(shape) in " ".join((DOCS / "lights.md").read_text().split())
