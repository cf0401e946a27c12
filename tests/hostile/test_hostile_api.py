"""Every Python API case of cases.py raises UserError (never AttributeError or
TypeError from inside), with a one-line message naming the argument."""

from __future__ import annotations

import warnings

import pytest

import shadergen as s
from shadergen.errors import MESSAGE_CHARS

from .cases import API_CASES


@pytest.mark.parametrize("case", API_CASES, ids=lambda c: c.id)
def test_bad_call(case):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no numpy overflow or other warning on the way
        with pytest.raises(s.UserError) as info:
            case.call()
    message = str(info.value)
    assert case.expect in message
    assert "\n" not in message and "\r" not in message
    assert len(message) <= MESSAGE_CHARS


def test_numpy_numbers_are_accepted_and_bool_is_not():
    import numpy as np

    mat = s.material("lambert", kd=np.array([0.8, 0.2, np.float32(0.1)]))
    assert s.compose(mat, {"spot": np.int64(2), "ambient": np.uint8(1)}).key == \
        s.compose(mat, {"spot": 2, "ambient": 1}).key
    assert s.light("spot", angle_min=np.float32(15), angle_max=np.int16(25))
    with pytest.raises(s.UserError, match="must be a whole number"):
        s.compose(mat, {"spot": np.bool_(True)})


def test_api_errors_are_documented_in_the_readme():
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    api = readme[readme.index("## Python API"):readme.index("### Your own module")]
    assert "UserError" in api


def test_a_texture_past_the_decoding_budget_through_the_runtime_api(tmp_path):
    """Resources.texture (the Python runtime's path, which no scene check precedes) reads
    the header first: a PNG claiming 20000 x 20000 is one line, not Pillow's
    DecompressionBombError."""
    from shadergen.runtime.resources import Resources

    from .cases import BOMB

    path = tmp_path / "bomb.png"
    path.write_bytes(BOMB)
    with pytest.raises(s.UserError, match="is 20000x20000") as info:
        Resources(None).texture(path)  # type: ignore[arg-type]  # refused before any GL call
    assert "\n" not in str(info.value)
    with pytest.raises(s.UserError, match="texture not found"):
        Resources(None).texture(tmp_path / "missing.png")  # type: ignore[arg-type]
