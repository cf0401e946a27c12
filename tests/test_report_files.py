"""The accuracy reports (CSV, JSON, SVG, PNG) are written whole or not at all, as every
other output (shadergen.files.write_all): a run interrupted while writing leaves no
half-written report and no temporary file."""

from __future__ import annotations

import os

import pytest

from shadergen import files
from shadergen.accuracy import report


def _interrupted(monkeypatch):
    def interrupt(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(files.os, "replace", interrupt)


@pytest.mark.parametrize("write", [
    lambda path: report.write_rows_csv([{"a": 1, "b": 2}] * 1000, path),
    lambda path: report.write_json(path, {"rows": list(range(1000))}),
])
def test_an_interrupted_report_leaves_nothing(tmp_path, monkeypatch, write):
    path = tmp_path / "out.txt"
    _interrupted(monkeypatch)
    with pytest.raises(KeyboardInterrupt):
        write(path)
    assert os.listdir(tmp_path) == []


def test_a_report_replaces_the_old_one_whole(tmp_path):
    path = tmp_path / "rows.csv"
    path.write_text("old\n")
    report.write_rows_csv([{"kind": "sphere", "max_abs": 0.5}], path)
    assert path.read_text().splitlines() == ["kind,max_abs", "sphere,0.5"]
    assert os.listdir(tmp_path) == ["rows.csv"]
