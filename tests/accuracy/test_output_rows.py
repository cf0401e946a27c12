"""``shadergen accuracy``'s output-stage table (issue 24: "the accuracy table has the
encoding and tone-mapping rows"): a row per tone map and encoding of the catalogue
(TONE_MAPS, ENCODINGS: not typed in), each against its float64 reference; a module whose
GLSL is not its formula fails its row and the command."""

from __future__ import annotations

import json

import numpy as np

from shadergen.cli import main
from shadergen.output import DITHERS, ENCODINGS, TONE_MAPS
from shadergen.output.stages import Reinhard
from shadergen.runtime import output_rows


class NotReinhard(Reinhard):
    """Reinhard's GLSL against another formula: x / (1 + 2x)."""

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        x = np.maximum(x, 0.0)
        return x / (1.0 + 2.0 * x)


def _rows(text: str) -> dict[str, str]:
    """The output table's rows of ``text``, by module name."""
    return {line[len(kind):].split()[0]: line for line in text.splitlines()
            for kind in ("tone map ", "encoding ") if line.startswith(kind)}


def _kinds() -> list[tuple[str, str]]:
    return [("tone map", n) for n in TONE_MAPS] + [("encoding", n) for n in ENCODINGS] + [
        ("dither", n) for n in DITHERS]


def _one_variant(monkeypatch) -> None:
    """The variant table cut to its first row: its rows are tests/accuracy/test_command.py's."""
    from shadergen.accuracy import variants

    every = variants.variants
    monkeypatch.setattr(variants, "variants", lambda registry: every(registry)[:1])


def test_every_module_has_its_row_and_passes(gl):
    rows = output_rows.measure_rows(gl, size=16, frames=1)
    assert [(r.kind, r.name) for r in rows] == _kinds()
    assert all(r.ok and r.ms > 0 for r in rows), [r for r in rows if not r.ok]
    srgb = {r.name: r.vs_srgb for r in rows if r.kind == "encoding"}
    assert srgb["srgb"] < output_rows.TOLERANCE_LEVELS < srgb["srgb_sqrt"] < srgb["gamma22"]


def test_the_command_prints_and_writes_the_rows(gl, tmp_path, capsys, monkeypatch):
    _one_variant(monkeypatch)
    path = tmp_path / "a.json"
    assert main(["accuracy", "--frames", "1", "--size", "16", "--samples", "1",
                 "--json", str(path), "--no-progress"]) == 0
    rows = _rows(capsys.readouterr().out)
    assert set(rows) == {*TONE_MAPS, *ENCODINGS} and all(" ok " in r for r in rows.values())
    data = json.loads(path.read_text())["output"]
    assert [(r["kind"], r["name"]) for r in data] == _kinds()


def test_a_module_off_its_formula_fails_its_row(gl, capsys, monkeypatch):
    monkeypatch.setitem(TONE_MAPS, "reinhard", NotReinhard)
    rows = {r.name: r for r in output_rows.measure_rows(gl) if r.kind == "tone map"}
    assert not rows["reinhard"].ok and rows["reinhard"].vs_reference > 10
    assert all(r.ok for name, r in rows.items() if name != "reinhard")
    _one_variant(monkeypatch)
    assert main(["accuracy", "--frames", "0", "--samples", "1", "--no-progress"]) == 1
    out = capsys.readouterr()
    assert "FAIL" in _rows(out.out)["reinhard"] and "outside their tolerance" in out.err


def test_the_dither_removes_the_bands_and_is_its_reference(gl):
    """Bayer's ordered dither: its GLSL is its float64 reference (the matrix by its
    recursion, at each pixel's gl_FragCoord) within float32 rounding, and on a gradient of
    a few levels over the probe's width the 8 x 8 tiles' mean levels follow the values: no
    dither leaves each band's tiles up to half a level off. Sabotage: the pattern moved by
    a pixel is levels off its reference (the reference reads the pixel)."""
    from shadergen.output.stages import Bayer
    from shadergen.runtime.output import banding, module_inputs, probe_xy, run_module

    rows = {r.name: r for r in output_rows.measure_rows(gl) if r.kind == "dither"}
    assert rows["bayer"].ok and rows["none"].ok
    # no dither: the rounding's own error, half a level less the tile's slope
    assert rows["none"].banding > 0.4
    # an 8 x 8 Bayer tile holds every threshold once: its mean is the value's, to the
    # gradient's change across the tile (8 px of 8 levels / 1023 px: 0.06 levels, halved)
    assert rows["bayer"].banding < 0.05 and rows["bayer"].banding < rows["none"].banding / 10
    assert banding(gl, Bayer) == rows["bayer"].banding
    x = module_inputs(Bayer, True)
    shifted = Bayer.reference(x.astype(np.float64), probe_xy(len(x)) + [1.0, 0.0])
    assert np.abs(run_module(gl, Bayer, x) - shifted).max() * 255 > 0.5
