"""validate --all covers the output stage (issue 24): every tone map x encoding on every
target, highp and, on the ES targets, mediump (es100 included: no ``uint``, no ``round``).
The expected forms are the output registry's (TONE_MAPS x ENCODINGS), not typed in."""

from __future__ import annotations

import itertools

from shadergen import matrix
from shadergen.matrix_materials import map_structures
from shadergen.output import DITHERS, ENCODINGS, TONE_MAPS
from shadergen.targets import TARGETS, get_target

#: every tone map x encoding undithered, and each dither after each encoding
FORMS = {(t, e, "none") for t, e in itertools.product(TONE_MAPS, ENCODINGS)} | {
    ("none", e, d) for e in ENCODINGS for d in DITHERS if d != "none"}


def test_every_tone_map_and_encoding_on_every_target():
    got = {(s.target, s.precision, s.output) for s in
           [*matrix.output_specs(), *matrix.output_specs(precision="mediump")]}
    want = {(t, "highp", f) for t in TARGETS for f in FORMS}
    want |= {(t, "mediump", f) for t in TARGETS if get_target(t).es for f in FORMS}
    assert got == want


def test_validate_all_checks_them_on_es100(monkeypatch):
    """validate_all lists the output pairs (the rest of the matrix left out here) and
    glslang passes each, highp and mediump, on es100."""
    for name in ("specs", "loop_specs", "mediump_specs", "kd_source_specs"):
        monkeypatch.setattr(matrix, name, lambda *args, **kwargs: iter(()))
    summary = matrix.validate_all(jobs=1, targets=["es100"])
    assert summary.failures == []
    assert summary.pairs == summary.valid == len(FORMS)
    assert summary.mediump is not None and summary.mediump.valid == len(FORMS)


def test_each_form_is_its_own_source(monkeypatch):
    """A chunk composes each spec with its stage: each form is its own fragment code, not one
    pair without a stage checked 24 times."""
    chunk = list(matrix.output_specs(targets=["es100"], precision="mediump"))
    monkeypatch.setattr(matrix, "_VERDICTS", {})  # glslang's verdicts, by code
    summary = matrix.check_chunk(chunk)
    assert summary.valid == len(chunk) == len(FORMS)
    assert len(matrix._VERDICTS) >= len(FORMS)


def test_cli_docs_quote_the_counts():
    from pathlib import Path

    text = " ".join((Path(__file__).parents[1] / "docs" / "cli.md").read_text().split())
    highp, mediump = (len(list(matrix.output_specs(precision=p))) for p in ("highp", "mediump"))
    assert (f"The output stage ([output.md](output.md)) adds {highp} pairs: every tone map x "
            f"encoding ({len(TONE_MAPS)} x {len(ENCODINGS)}), and each encoding dithered "
            f"({len(ENCODINGS)} x {len(DITHERS) - 1})") in text
    assert f"the output stage's {mediump} mediump pairs ({2 * mediump} sources)" in text
    kd, maps = len(list(matrix.kd_source_specs())), len(map_structures())
    assert f"and the material maps, add {kd} pairs" in text
    assert f"and {maps} structures with maps or alpha modes" in text
