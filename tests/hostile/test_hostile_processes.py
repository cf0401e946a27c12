"""The hostile cases that need a real process: Ctrl-C at several moments, C libraries
writing to file descriptor 2 (libEGL, Xlib through glfw), no display, and eight
concurrent runs writing the same pair."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from .cases import TEMP_PREFIX

SCRIPT = Path(sys.executable).with_name("shadergen")  # the console script, as users run it
COMMAND = [str(SCRIPT)] if SCRIPT.is_file() else [sys.executable, "-m", "shadergen"]


def shadergen(*args: str, cwd: Path, env: dict[str, str] | None = None,
              timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*COMMAND, *args], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=timeout, check=False)


def one_line(done: subprocess.CompletedProcess[str]) -> str:
    lines = done.stderr.splitlines()
    assert "Traceback" not in done.stderr, done.stderr
    assert done.returncode == 2, done.stderr
    assert len(lines) == 1, done.stderr
    return lines[0]


# -- Ctrl-C ------------------------------------------------------------------------------

RENDER = ["render"]  # the showcase: seven programs, 960x1200 with 4 samples
VALIDATE = ["validate", "--all", "--no-progress"]


@pytest.mark.parametrize("command, delay, group, sig", [
    (RENDER, 0.1, True, signal.SIGINT), (RENDER, 0.5, True, signal.SIGINT),
    (RENDER, 1.5, True, signal.SIGINT),
    (VALIDATE, 0.5, True, signal.SIGINT), (VALIDATE, 1.5, True, signal.SIGINT),
    (VALIDATE, 1.5, False, signal.SIGINT),  # the pool's workers do not get it: stopped
    # SIGTERM to the process alone, as `timeout` and CI runners send it: its default
    # action left validate's folder of shaders in the temporary directory
    (VALIDATE, 1.5, False, signal.SIGTERM), (RENDER, 0.5, False, signal.SIGTERM),
], ids=["render-0.1s", "render-0.5s", "render-1.5s", "validate-0.5s", "validate-1.5s",
        "validate-1.5s-pid-only", "validate-1.5s-sigterm", "render-0.5s-sigterm"])
def test_ctrl_c_at_any_moment(tmp_path, command, delay, group, sig):
    """SIGINT at several moments, to the process group (a terminal's Ctrl-C reaches the
    pool's workers too) or to the process alone, and SIGTERM: exit 130 (143) with at most
    one line, quickly, and no file left, in the working folder or the temporary one
    (validate's workers left their folders of shaders in it when they were stopped
    mid-chunk); Python's own start-up (before any line of shadergen) is exempt."""
    work, temp = tmp_path / "work", tmp_path / "temp"
    work.mkdir()
    temp.mkdir()
    proc = subprocess.Popen([*COMMAND, *command], cwd=work, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            env={**os.environ, "TMPDIR": str(temp)})
    time.sleep(delay)
    sent = time.monotonic()
    if group:
        os.killpg(proc.pid, sig)
    else:
        proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    waited = time.monotonic() - sent
    if proc.returncode == 0:
        pytest.skip(f"{command[0]} finished within {delay} s, before the signal")
    if "Traceback" in err and not re.search(r'File "[^"]*/shadergen/[^"]*\.py"', err):
        # Python's own start-up (site, the import system finding the package): no line
        # of shadergen has run yet, nothing of ours can handle it
        pytest.skip("the signal came during Python's start-up, before shadergen's first line")
    assert "Traceback" not in err, err
    assert len(err.splitlines()) <= 1, err
    if proc.returncode == -sig:  # before shadergen installed its handler: silent
        assert err == ""
    else:
        assert proc.returncode == 128 + sig, err
        assert ("terminated" if sig == signal.SIGTERM else "interrupted") in err
    assert waited < 20, f"{waited:.1f} s to stop"
    assert list(temp.iterdir()) == []
    # nothing half-written: a signal after the output was renamed into place (the last
    # step but the path's print) leaves that whole file, which must read back complete
    for left in work.iterdir():
        assert command == RENDER and left.name == "showcase.png", left
        from PIL import Image

        with Image.open(left) as img:
            img.load()  # a truncated PNG raises here


# -- C libraries' stderr -------------------------------------------------------------------

#: Ctrl-C while an import makes a class: Python 3.11 wraps the handler's KeyboardInterrupt,
#: raised in a dataclass field's __set_name__ (pygltflib's import, which every command
#: runs), in a RuntimeError; that was a traceback (seen once in CI, validate at 0.5 s)
WRAPPED = """
import os, signal, shadergen.cli as cli

class Field:
    def __set_name__(self, owner, name):
        os.kill(os.getpid(), signal.{sig})  # the handler runs here, inside the class's making

def build_parser():
    class Made:
        field = Field()

cli.build_parser = build_parser
cli.script()
"""


@pytest.mark.parametrize("sig, status, said", [("SIGINT", 130, "interrupted"),
                                                ("SIGTERM", 143, "terminated")])
def test_a_signal_while_a_class_is_made_is_one_line(tmp_path, sig, status, said):
    done = subprocess.run([sys.executable, "-c", WRAPPED.format(sig=sig)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60, check=False)
    assert "Traceback" not in done.stderr, done.stderr
    assert (done.returncode, done.stderr) == (status, f"shadergen: {said}\n")


def test_a_broken_egl_driver_is_one_line(tmp_path):
    env = {**os.environ, "LIBGL_DRIVERS_PATH": "/nonexistent"}
    done = shadergen("render", "--size", "16x16", "-o", "x.png", cwd=tmp_path, env=env)
    if done.returncode == 0:
        pytest.skip("this EGL does not load Mesa's DRI drivers (LIBGL_DRIVERS_PATH)")
    line = one_line(done)
    assert "no OpenGL context could be made through EGL" in line
    assert "the driver said: libEGL warning" in line  # quoted in the line, not beside it
    assert list(tmp_path.iterdir()) == []


def test_egl_chatter_on_success_stays_off_stderr(tmp_path):
    env = {**os.environ, "EGL_LOG_LEVEL": "debug"}  # libEGL writes pages to fd 2
    done = shadergen("render", "--size", "16x16", "-o", "x.png", cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert (tmp_path / "x.png").is_file()


def test_view_without_a_display_is_one_line(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    line = one_line(shadergen("view", "--frames", "1", cwd=tmp_path, env=env))
    assert "cannot open a window: no display" in line
    assert "GLFWError" not in line


def test_view_samples_past_the_window_system_is_one_line(tmp_path, xvfb_display):
    env = {**os.environ, "DISPLAY": xvfb_display}
    line = one_line(shadergen("view", "--samples", "32", "--frames", "1", "--size", "32x32",
                              cwd=tmp_path, env=env))
    assert "--samples 32" in line
    assert list(tmp_path.iterdir()) == []


# -- concurrency ---------------------------------------------------------------------------

def _spots(text: str) -> int:
    found = re.search(r"lights: (\d+) spot", text)
    assert found, text[:300]
    return int(found.group(1))


@pytest.mark.full  # eight generate processes at once (15 s)
def test_eight_concurrent_runs_leave_one_consistent_pair(tmp_path):
    """Eight processes write `same` with 1 to 8 spots: whichever wins, its .vert, .frag
    and .json describe the same pair (the folder lock makes the three renames one unit)."""
    out = tmp_path / "out"
    for _ in range(1):  # one round of eight cold processes; the threads below do many
        procs = [subprocess.Popen([*COMMAND, "generate", "--name", "same", "--light",
                                   f"spot={n}", "-o", str(out)], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, text=True) for n in range(1, 9)]
        for proc in procs:
            _, err = proc.communicate(timeout=120)
            assert proc.returncode == 0, err
        manifest = json.loads((out / "same.json").read_text())
        count = manifest["lights"]["spot"]
        assert _spots((out / "same.frag").read_text()) == count
        assert _spots((out / "same.vert").read_text()) == count
        assert sorted(p.name for p in out.iterdir()) == ["same.frag", "same.json", "same.vert"]
        assert not any(p.name.startswith(TEMP_PREFIX) for p in out.iterdir())


def test_concurrent_writers_never_mix_their_files(tmp_path):
    """write_all from eight threads at once, many rounds: after each round the three files
    come from one writer (each thread's flock is on its own descriptor of the folder)."""
    import threading

    from shadergen.files import write_all

    for round_ in range(20):
        def writer(n: int) -> None:
            text = f"{round_}-{n}\n" * (50 + 37 * n)  # sizes differ: a mix would show
            write_all(tmp_path, {"same.vert": text, "same.frag": text, "same.json": text})
        threads = [threading.Thread(target=writer, args=(n,)) for n in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        texts = {(tmp_path / name).read_text() for name in ("same.vert", "same.frag",
                                                            "same.json")}
        assert len(texts) == 1
        assert sorted(p.name for p in tmp_path.iterdir()) == ["same.frag", "same.json",
                                                              "same.vert"]


# -- standard output that cannot be written ----------------------------------------------

@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full (Linux only)")
@pytest.mark.parametrize("command, prefix", [
    (["list"], "shadergen list"), (["--help"], "shadergen"), (["--version"], "shadergen"),
    (["generate", "--help"], "shadergen"),  # argparse's help runs before the command is known
    (["generate", "--light", "spot", "-o", "out"], "shadergen generate"),
], ids=["list", "help", "version", "generate-help", "generate"])
def test_a_full_standard_output_is_one_line(tmp_path, command, prefix):
    """A hostile-input find: `shadergen list > /dev/full` ended in a traceback, and
    `--help > /dev/full` exited 0 having printed nothing (argparse swallows the OSError)."""
    with open("/dev/full", "w") as full:
        done = subprocess.run([*COMMAND, *command], stdout=full, stderr=subprocess.PIPE,
                              text=True, cwd=tmp_path, timeout=120, check=False)
    assert done.returncode == 2, done.stderr
    assert done.stderr.splitlines() == [
        f"{prefix}: error: cannot write to standard output: No space left on device"]


# -- a folder this process cannot look into ------------------------------------------------

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "area.toml"


def _unprivileged() -> list[str] | None:
    """The prefix that runs a command without root's file-access override (root reads
    and writes a mode-000 folder), or None where that is not possible."""
    if os.geteuid() != 0:
        return []
    setpriv = "/usr/bin/setpriv"
    if not os.path.exists(setpriv):
        return None
    return [setpriv, "--inh-caps=-all",
            "--bounding-set=-dac_override,-dac_read_search,-fowner"]


@pytest.mark.parametrize("args", [
    ["render", "--size", "8x8", "-o", "closed/x.png"],
    ["generate", "--light", "spot", "-o", "closed"],
    ["generate", "--light", "spot", "-o", "closed/sub"],
    ["web", str(EXAMPLE), "-o", "closed/w"],
    ["accuracy", "--json", "closed/x.json"],
    ["bench", "--smoke", "--json", "closed/b.json"],
], ids=["render", "generate-into", "generate-below", "web", "accuracy", "bench"])
def test_an_output_folder_without_search_permission(tmp_path, args):
    """A folder of mode 000 as (or above) the output: os.stat raised PermissionError out
    of the output checks (a traceback, exit 1); now one line naming the path, exit 2."""
    prefix = _unprivileged()
    if prefix is None:
        pytest.skip("running as root without setpriv: a mode-000 folder stays readable")
    closed = tmp_path / "closed"
    closed.mkdir()
    closed.chmod(0)
    try:
        done = subprocess.run([*prefix, *COMMAND, *args], capture_output=True, text=True,
                              cwd=tmp_path, timeout=120, check=False)
    finally:
        closed.chmod(0o755)
    line = one_line(done)
    assert "closed" in line and "Permission denied" in line, line
    assert list(closed.iterdir()) == []


def test_a_closed_standard_output_is_one_line(tmp_path):
    """Started without descriptor 1 (`shadergen list >&-`), Python sets sys.stdout to
    None and print() drops every line: exit 0, having printed nothing."""
    script = " ".join(f"'{part}'" for part in COMMAND)
    done = subprocess.run(["bash", "-c", f"exec >&-; {script} list"], capture_output=False,
                          stderr=subprocess.PIPE, text=True, cwd=tmp_path, timeout=120,
                          check=False)
    line = one_line(done)
    assert "cannot write to standard output" in line and "closed" in line, line
