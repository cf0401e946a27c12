"""bench.loop_cost's rewrite: every uniform array read at the loop counter becomes a
constant index, and a pair with no such read is refused (the timing would compare a
pair with itself)."""

from __future__ import annotations

import pytest

import shadergen as sg
from bench.forms import lights
from bench.loop_cost import constant_indices


def test_counter_indices_become_constants():
    mat = sg.material("lambert", "blinn_phong")
    ls = lights(8)
    loops4 = sg.compose(mat, ls, "glsl330", light_form="loops4").fragment
    assert "[i + 3]" in loops4
    changed = constant_indices(loops4)
    assert "[i" not in changed and "[3]" in changed
    assert changed.count("uPositionalPosition[") == loops4.count("uPositionalPosition[")
    with pytest.raises(ValueError):
        constant_indices(sg.compose(mat, ls, "glsl330", light_form="unrolled").fragment)
