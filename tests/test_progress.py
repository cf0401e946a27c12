"""The long commands' progress bar (issue 23: ``validate --all`` printed nothing for 25 s
on a terminal, ``accuracy --cases area`` one line per variant into logs): a count and an
ETA on stderr when stderr is a terminal; nothing when it is not, under CI, or with
--no-progress."""

from __future__ import annotations

import fcntl
import os
import pty
import struct
import subprocess
import sys
import termios

import pytest

from shadergen.commands._progress import Steps, wanted

#: a validate --all of a few hundred pairs (5-10 s)
SMALL = ["validate", "--all", "--diffuse", "none", "--specular", "none", "--light",
         "directional", "--target", "es100"]


def _terminal() -> tuple[int, int]:
    """A pseudo-terminal of 120 columns (a bare pty has 0, and tqdm draws 0 of them)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 120, 0, 0))
    return master, slave


def _read_all(fd: int) -> str:
    out = b""
    while True:
        try:
            chunk = os.read(fd, 65536)
        except OSError:  # EIO: the other side is closed
            break
        if not chunk:
            break
        out += chunk
    os.close(fd)
    return out.decode("utf-8", "replace")


def _run(args: list[str], tty: bool, **env: str) -> tuple[int, str, str]:
    """shadergen ARGS with stderr on a pseudo-terminal (``tty``) or a pipe."""
    environ = {k: v for k, v in os.environ.items() if k != "CI"} | env
    if not tty:
        done = subprocess.run([sys.executable, "-m", "shadergen", *args], capture_output=True,
                              text=True, env=environ)
        return done.returncode, done.stdout, done.stderr
    master, slave = _terminal()
    child = subprocess.Popen([sys.executable, "-m", "shadergen", *args], stdout=subprocess.PIPE,
                             stderr=slave, env=environ, text=True)
    os.close(slave)
    err = _read_all(master)
    out = child.stdout.read() if child.stdout else ""
    return child.wait(), out, err


def test_validate_all_shows_a_bar_on_a_terminal():
    code, out, err = _run(SMALL, tty=True)
    assert code == 0, err
    assert "validate" in err and "pair" in err and "%|" in err, err
    assert "<" in err  # tqdm's [elapsed<remaining]: the ETA
    assert out.startswith("validate --all --diffuse none") and "%|" not in out


@pytest.mark.parametrize("how", ["pipe", "no-progress", "CI"])
def test_validate_all_is_quiet_elsewhere(how):
    args = SMALL + (["--no-progress"] if how == "no-progress" else [])
    env = {"CI": "true"} if how == "CI" else {}
    code, out, err = _run(args, tty=how != "pipe", **env)
    assert code == 0, err
    assert err.strip() == "", err
    assert out.count("\n") == 1


def test_steps_count_and_name_each_step_on_a_terminal(monkeypatch):
    """accuracy's bar (commands/_progress.Steps): a step per call of the measuring
    function's progress(), the one under way named, all of them done at the end."""
    monkeypatch.delenv("CI", raising=False)  # a CI runner sets it, which hides every bar
    master, slave = _terminal()
    stream = os.fdopen(slave, "w", buffering=1)
    saved = sys.stderr
    sys.stderr = stream
    try:
        assert wanted(False)
        with Steps(3, "accuracy area", True) as step:
            for what in ("sphere lambert [highp]", "sphere phong [highp]", "timing"):
                step(what)
    finally:
        sys.stderr = saved
        stream.close()
    err = _read_all(master)
    # the count with the step under way (the last redraw may fall within mininterval)
    assert "accuracy area" in err and "1/3" in err and "sphere phong [highp]" in err, err


def test_wanted_needs_a_terminal_no_ci_and_no_flag(monkeypatch, tmp_path):
    monkeypatch.delenv("CI", raising=False)
    master, slave = _terminal()
    with os.fdopen(slave, "w") as tty, open(tmp_path / "log", "w") as log:
        assert wanted(False, tty) and not wanted(True, tty) and not wanted(False, log)
        monkeypatch.setenv("CI", "true")
        assert not wanted(False, tty)
        monkeypatch.setenv("CI", "false")
        assert wanted(False, tty)
    os.close(master)
