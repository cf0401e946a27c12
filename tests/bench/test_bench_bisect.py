"""python -m bench.bisect: its contenders are scene 7's generated fragment with one change
each, found in today's generated code, and each draws."""

from __future__ import annotations

import pytest

from bench import ab, bisect


def test_each_contender_changes_the_generated_code_and_draws():
    names = [name for name, _ in bisect.contenders()]
    assert len(names) == len(set(names)) == 7
    rows = ab.measure(7, bisect.contenders(), size=16, frames=1, warmup=0, compiles=1)
    assert [r["name"] for r in rows] == ["hand-written", "generated", *names]
    sources = {source for _, source in bisect.contenders()}
    assert len(sources) == 7  # no change left the code as it was
    assert all(r["median_ms"] > 0 and r["first_draw_s"] > 0 for r in rows)


def test_a_change_it_cannot_find_is_an_error():
    with pytest.raises(SystemExit, match="no longer holds"):
        bisect.no_clamp("void main() { fragColor = vec4(color, 1.0); }")
