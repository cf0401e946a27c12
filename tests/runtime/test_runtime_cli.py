"""``shadergen render`` and ``shadergen view`` as a user runs them: real processes."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from shadergen.runtime import showcase

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def shadergen(*args: str, cwd: Path | None = None, env: dict[str, str] | None = None,
              ) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "shadergen", *args], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=300, check=False)


def read_png(path: Path) -> np.ndarray:
    with Image.open(path) as img:
        return np.asarray(img.convert("RGB"))


def test_render_without_arguments_writes_the_showcase(tmp_path):
    done = shadergen("render", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "showcase.png"
    assert done.stdout.split() == [str(out.relative_to(tmp_path))]
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # as open() makes files, not 0600
    img = read_png(out)
    assert img.shape == (showcase.DEFAULT_SIZE[1], showcase.DEFAULT_SIZE[0], 3)
    # drawn through the recommended stage (Neutral, sRGB): the background is the stage's
    # float64 value of its linear colour, rounded to 8 bits (a stage left out: level 1)
    stage = showcase.description().output
    assert stage is not None and (stage.tone_map, stage.encoding) == ("neutral", "srgb")
    back = np.rint(255.0 * stage.apply(showcase.BACKGROUND)).astype(int)
    w, h = showcase.DEFAULT_SIZE
    assert img[2, 2].tolist() == back.tolist() and back.max() > 4
    # every sphere of the grid is lit: no black sphere at any row or column. "Lit" is
    # at least 32 levels (an eighth of the range) above the background
    lit = int(back.max()) + 32
    for r, row in enumerate(showcase.ROWS):
        centres = showcase._project(np.array([showcase._centre(r, c)
                                              for c in range(showcase.COLUMNS)]), (w, h))
        for c, (x, y) in enumerate(centres):
            patch = img[int(y) - 3:int(y) + 4, int(x) - 3:int(x) + 4]
            assert patch.max() >= lit, f"{row.title} sphere {c} is black"
    # the rows are distinct: each row's mean colour differs from the next one's
    means = [img[int(y) - 20:int(y) + 20].reshape(-1, 3).mean(axis=0)
             for y in showcase._project(np.array([showcase._centre(r, 2) for r in
                                                  range(len(showcase.ROWS))]), (w, h))[:, 1]]
    assert all(np.abs(a - b).max() > 3 for a, b in itertools.pairwise(means))


def test_render_flags_size_samples_gamma(tmp_path):
    linear = tmp_path / "linear.png"
    gamma = tmp_path / "gamma.png"
    for out, extra in ((linear, []), (gamma, ["--gamma"])):
        done = shadergen("render", str(EXAMPLES / "course.toml"), "-o", str(out),
                         "--size", "96x64", "--samples", "0", *extra)
        assert done.returncode == 0, done.stderr
    a, b = read_png(linear).astype(int), read_png(gamma).astype(int)
    assert a.shape == (64, 96, 3)
    # the sRGB curve lifts every value in (0, 1): never darker, brighter where lit
    assert (b >= a).all() and (b > a).mean() > 0.5


@pytest.mark.parametrize("name", sorted(p.stem for p in EXAMPLES.glob("*.toml")))
def test_every_example_renders(tmp_path, name):
    done = shadergen("render", str(EXAMPLES / f"{name}.toml"), "-o", str(tmp_path / "x.png"),
                     "--size", "128x96")
    assert done.returncode == 0, done.stderr
    img = read_png(tmp_path / "x.png")
    assert (img.max(axis=2) > 30).mean() > 0.05  # a real share of the frame is lit


@pytest.mark.parametrize("args, message", [
    (["--size", "100"], "argument --size: '100' is not WxH"),
    (["--size", "0x10"], "argument --size: '0x10' is not WxH"),
    (["--size", "99999x10"], "--size 99999x10: each side must be 1 to"),
    (["--samples", "64"], "--samples 64: this GL driver takes 0 to"),
    (["-o", "out.jpg"], "-o out.jpg: the output is a PNG file"),
    (["missing.toml"], "scene file not found: missing.toml"),
])
def test_render_bad_input_is_one_line_and_status_2(tmp_path, args, message):
    done = shadergen("render", *args, cwd=tmp_path)
    assert done.returncode == 2
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())  # nothing written


BALL = """\
[camera]
position = [0, 0, 3]
[[lights]]
kind = "directional"
direction = [1, 1, 1]
[[objects]]
mesh = "sphere"
[objects.material]
kd = [0.8, 0.5, 0.2]
"""


@pytest.mark.parametrize("gamma", [[], ["--gamma"]], ids=["linear", "gamma"])
def test_view_runs_under_xvfb_and_matches_the_offscreen_render(tmp_path, xvfb_display, gamma):
    (tmp_path / "ball.toml").write_text(BALL)
    env = {**os.environ, "DISPLAY": xvfb_display}
    flags = ["--size", "65x65", "--samples", "0", *gamma]
    done = shadergen("view", str(tmp_path / "ball.toml"), *flags, "--frames", "3",
                     "--screenshot", str(tmp_path / "window.png"), env=env)
    assert done.returncode == 0, done.stderr
    window = read_png(tmp_path / "window.png").astype(int)
    assert window.shape == (65, 65, 3)
    if not gamma:
        # the window's centre pixel is the Lambert formula Kd Kl N.L, N.L = 1/sqrt 3
        # (8-bit framebuffer: within one level of rounding, see tests/runtime/helpers.py)
        expected = np.array([0.8, 0.5, 0.2]) / np.sqrt(3)
        assert window[32, 32] / 255.0 == pytest.approx(expected, abs=1 / 255)
    done = shadergen("render", str(tmp_path / "ball.toml"), *flags, "-o",
                     str(tmp_path / "offscreen.png"))
    assert done.returncode == 0, done.stderr
    # same shaders, same rasteriser: the window (UNORM8, sRGB-encoded by GL with
    # --gamma) and the float framebuffer encoded and rounded on the CPU differ by at
    # most one level of rounding
    offscreen = read_png(tmp_path / "offscreen.png").astype(int)
    assert np.abs(window - offscreen).max() <= 1
    assert window.max() > 100


def test_view_without_a_display_says_so(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = shadergen("view", "--frames", "1", env=env)
    assert done.returncode == 2
    assert "no display" in done.stderr
