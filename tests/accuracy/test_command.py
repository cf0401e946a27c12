"""``shadergen accuracy`` on a small budget: tables, JSON, CSV, plot, bad flags."""

from __future__ import annotations

import json

import pytest

from shadergen.cli import main


@pytest.mark.full  # the whole stiff table from the command line (20 s)
def test_stiff_table_and_json(tmp_path, capsys, gl):
    out = tmp_path / "stiff.json"
    assert main(["accuracy", "--cases", "stiff", "--case", "normal-zero", "--case",
                 "spot-90", "--describe", "--json", str(out), "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "normal-zero" in text and "es100-m" in text and "inputs:" in text
    data = json.loads(out.read_text())
    assert {r["case"] for r in data["stiff"]} == {"normal-zero", "spot-90"}
    assert all(r["ok"] for r in data["stiff"])
    assert len(data["stiff"]) == 2 * 7  # every target and precision


@pytest.mark.full  # the whole variant table, written four ways (20 s)
def test_variant_table_csv_json_and_plot(tmp_path, capsys, gl):
    paths = {k: tmp_path / f"a.{k}" for k in ("json", "csv", "png")}
    assert main(["accuracy", "--samples", "64", "--frames", "2", "--size", "32",
                 "--json", str(paths["json"]), "--csv", str(paths["csv"]),
                 "--plot", str(paths["png"]), "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "* oren_nayar form=trigfree" in text and "mediump" in text
    rows = json.loads(paths["json"].read_text())["variants"]["rows"]
    assert len(rows) == len(paths["csv"].read_text().splitlines()) - 1
    assert all(r["frame"] > 0 and r["nonfinite"] == 0 for r in rows)
    assert paths["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("argv, message", [
    (["--cases", "hard"], "choose random, stiff, all, area or deferred"),
    (["--size", "0"], "--size 0: each side must be 1 to 16384 pixels"),
    (["--frames", "-1"], "--frames -1: must be 0 to 1000000"),
    (["--cases", "stiff", "--plot", "x.png"], "--plot needs the variant table"),
    (["--frames", "0", "--plot", "x.png"], "--plot needs frame times"),
    (["--cases", "stiff", "--case", "grazing"], "unknown stiff case 'grazing'"),
    (["--case", "normal-zero"], "--case goes with --cases stiff or all"),
    (["--json", "/no/such/folder/a.json"], "does not exist"),
    (["--scene", "x.toml"], "--scene goes with --cases deferred"),
    (["--cases", "deferred", "--plot", "x.png"], "--plot does not go with --cases deferred"),
    (["--cases", "deferred", "--scene", "nothere.toml"], "nothere.toml"),
])
def test_bad_flags_are_user_errors(argv, message, capsys):
    assert main(["accuracy", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
