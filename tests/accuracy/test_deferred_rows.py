"""``shadergen accuracy --cases deferred``: a row per scene and G-buffer with its error
against forward and the reference, within the bound the format implies; a deferred image
pushed past that bound makes the command fail."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from shadergen.cli import main
from shadergen.runtime import deferred_rows

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "examples" / "spots.toml"


@pytest.mark.full  # every example deferred against forward (25 s)
def test_a_row_per_scene_and_gbuffer_within_its_bound(tmp_path, capsys, gl):
    out = tmp_path / "deferred.json"
    assert main(["accuracy", "--cases", "deferred", "--frames", "1", "--size", "64",
                 "--scene", str(SCENE), "--json", str(out), "--no-progress"]) == 0
    rows = json.loads(out.read_text())["rows"]
    scenes = ["showcase", SCENE.name]
    assert [(r["scene"], r["gbuffer"]) for r in rows] == [
        (s, g) for s in scenes for g in deferred_rows.GBUFFERS]
    for r in rows:
        assert r["pixels"] > 0 and r["nonfinite"] == 0 and r["bound_ratio"] <= 1.0
        assert r["forward_frame"] > 0 and r["deferred_frame"] > 0
    # the compact G-buffer is the smaller and the less accurate of the two
    for s in scenes:
        precise, compact = (r for r in rows if r["scene"] == s)
        assert compact["bytes_per_pixel"] < precise["bytes_per_pixel"]
        assert compact["against_forward"] > precise["against_forward"]
    table = capsys.readouterr().out
    assert all(f"{s}  " in table for s in scenes)


def test_an_image_past_its_bound_fails_the_command(monkeypatch, capsys, gl):
    real = deferred_rows.compare

    def sabotaged(scene, size, gbuffer):
        c = real(scene, size, gbuffer)
        # twice the bound the format allows, on every compared pixel
        shift = 2.0 * (c.deferred_tolerance + c.forward_tolerance)
        return dataclasses.replace(c, deferred=c.forward + shift)

    monkeypatch.setattr(deferred_rows, "compare", sabotaged)
    assert main(["accuracy", "--cases", "deferred", "--frames", "0", "--no-progress"]) == 1
    assert "outside their bound" in capsys.readouterr().err


@pytest.mark.full  # compiles every area kind's forward and deferred programs (20-40 s)
def test_an_area_light_scene_is_compared_against_forward_only(tmp_path, gl):
    """An extended light is an approximation: the harness has no rounding bound for it, so
    its rows give the error against forward and no bound (not an error)."""
    out = tmp_path / "area.json"
    area = ROOT / "examples" / "area.toml"
    assert main(["accuracy", "--cases", "deferred", "--frames", "0", "--scene", str(area),
                 "--json", str(out), "--no-progress"]) == 0
    rows = [r for r in json.loads(out.read_text())["rows"] if r["scene"] == area.name]
    assert [r["gbuffer"] for r in rows] == list(deferred_rows.GBUFFERS)
    precise, compact = rows
    for r in rows:
        assert r["pixels"] > 0 and r["nonfinite"] == 0
        assert r["bound_ratio"] == "nan" and r["against_reference"] == "nan"  # none
    # the layout is each format's own, also when no frame is timed
    assert compact["bytes_per_pixel"] < precise["bytes_per_pixel"]
    assert 0 < precise["against_forward"] < compact["against_forward"]
