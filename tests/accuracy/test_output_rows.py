"""``shadergen accuracy``'s output-stage table (issue 24: "the accuracy table has the
encoding and tone-mapping rows"): a row per tone map and encoding of the catalogue
(TONE_MAPS, ENCODINGS: not typed in), each against its float64 reference; a module whose
GLSL is not its formula fails its row and the command."""

from __future__ import annotations

import json

import numpy as np

from shadergen.cli import main
from shadergen.output import ENCODINGS, TONE_MAPS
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


def _one_variant(monkeypatch) -> None:
    """The variant table cut to its first row: its rows are tests/accuracy/test_command.py's."""
    from shadergen.accuracy import variants

    every = variants.variants
    monkeypatch.setattr(variants, "variants", lambda registry: every(registry)[:1])


def test_every_module_has_its_row_and_passes(gl):
    rows = output_rows.measure_rows(gl, size=16, frames=1)
    want = [("tone map", n) for n in TONE_MAPS] + [("encoding", n) for n in ENCODINGS]
    assert [(r.kind, r.name) for r in rows] == want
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
    assert {r["name"] for r in data} == {*TONE_MAPS, *ENCODINGS}


def test_a_module_off_its_formula_fails_its_row(gl, capsys, monkeypatch):
    monkeypatch.setitem(TONE_MAPS, "reinhard", NotReinhard)
    rows = {r.name: r for r in output_rows.measure_rows(gl) if r.kind == "tone map"}
    assert not rows["reinhard"].ok and rows["reinhard"].vs_reference > 10
    assert all(r.ok for name, r in rows.items() if name != "reinhard")
    _one_variant(monkeypatch)
    assert main(["accuracy", "--frames", "0", "--samples", "1", "--no-progress"]) == 1
    out = capsys.readouterr()
    assert "FAIL" in _rows(out.out)["reinhard"] and "outside their tolerance" in out.err
