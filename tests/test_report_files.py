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


def test_an_output_that_is_a_pipe_is_refused_and_left_in_place(tmp_path):
    """write_all renames its temporary file over the target: over a device or a pipe that
    replaced the node itself (as root, /dev/null); such a target is refused, untouched."""
    fifo = tmp_path / "rows.csv"
    os.mkfifo(fifo)
    with pytest.raises(files.UserError, match="exists and is not a regular file"):
        report.write_rows_csv([{"a": 1}], fifo)
    assert fifo.is_fifo()
    assert sorted(os.listdir(tmp_path)) == ["rows.csv"]


def test_an_output_that_is_a_link_to_a_file_is_replaced_as_before(tmp_path):
    target = tmp_path / "real.csv"
    target.write_text("old\n")
    (tmp_path / "rows.csv").symlink_to(target)
    report.write_rows_csv([{"a": 1}], tmp_path / "rows.csv")
    assert (tmp_path / "rows.csv").read_text().splitlines() == ["a", "1"]
