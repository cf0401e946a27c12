"""The accuracy plot (report.figure): no two of its text labels overlap, and no panel
mixes light rows with BRDF rows (issue 23: 'Blinn-Phong none/approx/exact' and
'spot light' / 'spot_windowed light' were printed over each other, in one panel with
the BRDFs). Synthetic rows, no GL: every variant's real label, with the clusters that
overlapped placed at one point."""

from __future__ import annotations

import itertools
from unittest.mock import patch

import pytest

from shadergen.accuracy.report import PANELS, Report, Row, figure
from shadergen.accuracy.variants import variants

pytest.importorskip("matplotlib")


def synthetic(cluster: bool = True) -> Report:
    """A row per variant of the default registry; with ``cluster``, Blinn-Phong's three
    normalizations at one point and every spot row at one point, the rest spread."""
    rows = []
    for i, v in enumerate(variants()):
        ms, err = 5.0 + i % 7, 10.0 ** -(3 + i % 5)
        if cluster and v.model == "blinn_phong":
            ms, err = 10.1, 3e-5
        if cluster and "spot" in v.light_kind:
            ms, err = 8.9, 7e-5
        if v.precision == "mediump":
            ms, err = 15 * ms, 1e3 * err
        rows.append(Row(v.model, v.label, v.short, v.light_kind, v.target, v.precision,
                        v.is_default, err, err, err, err, 0.5, 0, 4096, None,
                        frame=ms / 1e3))
    return Report(1024, 25, 1, rows, renderer="llvmpipe (synthetic)")


def overlapping(fig) -> list[tuple[str, str]]:
    """The pairs of texts the figure draws (non-empty) whose boxes overlap (touching counts):
    the texts Text.draw is called for, so a tick label out of view or of an axes turned
    off, which exists but is not drawn, is not counted."""
    from matplotlib.text import Text

    drawn: dict[int, Text] = {}
    draw = Text.draw

    def record(self, renderer):
        drawn[id(self)] = self
        return draw(self, renderer)

    with patch.object(Text, "draw", record):
        fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    # Text's own box: an annotation's would take in its leader line too
    boxes = [(t.get_text(), Text.get_window_extent(t, renderer)) for t in drawn.values()
             if t.get_visible() and t.get_text().strip()]
    return [(a, b) for (a, ba), (b, bb) in itertools.combinations(boxes, 2) if ba.overlaps(bb)]


@pytest.mark.parametrize("cluster", [True, False])
def test_no_two_labels_overlap(cluster):
    fig = figure(synthetic(cluster))
    assert overlapping(fig) == []


def test_the_check_sees_an_overlap():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure()
    FigureCanvasAgg(fig)
    fig.text(0.5, 0.5, "spot light")
    fig.text(0.51, 0.5, "spot_windowed light")
    assert overlapping(fig) == [("spot light", "spot_windowed light")]


def test_no_panel_mixes_light_and_brdf_rows():
    report = synthetic()
    model = {(r.variant, r.precision): r.model for r in report.rows}
    fig = figure(report)
    shown = []
    for ax in fig.axes:
        points = [c.get_gid() for c in ax.collections if c.get_gid()]
        if not points:
            continue
        prec = "mediump" if "mediump" in ax.get_title() else "highp"
        kinds = {model[(gid, prec)] == "light" for gid in points}
        assert len(kinds) == 1, (ax.get_title(), points)
        shown += [(gid, prec) for gid in points]
    # every timed row but the directional light's (the Lambert row's program) is shown once
    expected = [(r.variant, r.precision) for r in report.rows
                if not (r.model == "light" and r.light == "directional")]
    assert sorted(shown) == sorted(expected)
    assert len(fig.axes) == 2 * 2 * len(PANELS)  # a key beside each panel
