"""Install truth: the tool's failures are told apart from the user's.

`validate` on awkward files (a Latin-1 byte, an empty file, a name that looks like an
option, a folder), a validator that cannot run (exit status 3), an unreadable HOME or a
broken cmeel config, a missing optional extra (one line naming it), a binary mesh file,
and `bench` outside a checkout. Every CLI call is a real process.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

import pytest

from shadergen.errors import UserError
from shadergen.glslang import validate_sources, validator

VALID = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n"
INVALID = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0) + x; }\n"


def run_cli(*args: str, cwd: Path | None = None, env: dict[str, str] | None = None,
            prelude: str = "") -> subprocess.CompletedProcess[str]:
    """``shadergen ARGS`` in a fresh interpreter, after ``prelude`` (Python run first)."""
    code = f"{prelude}\nimport sys\nfrom shadergen.cli import main\nsys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=300)


def one_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert "Traceback" not in stderr
    return lines[0]


def write(path: Path, data: str | bytes) -> Path:
    if isinstance(data, bytes):
        path.write_bytes(data)
    else:
        path.write_text(data, encoding="utf-8")
    return path


# --- validate on awkward files ----------------------------------------------------------

def test_latin1_byte_in_a_source_is_a_glslang_error_not_a_decoding_traceback(tmp_path):
    bad = write(tmp_path / "latin1.frag",
                VALID.encode().replace(b"vec4(1.0);", b"vec4(1.0) + caf\xe9;"))
    ok = write(tmp_path / "ok.frag", VALID)
    done = run_cli("validate", str(bad), str(ok))
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr and "UnicodeDecodeError" not in done.stderr
    assert f"FAIL {bad}" in done.stdout and f"ok   {ok}" in done.stdout
    assert "undeclared identifier" in done.stderr


def test_empty_file_and_file_without_main_fail(tmp_path):
    empty = write(tmp_path / "empty.frag", "")
    no_main = write(tmp_path / "no_main.vert", "#version 330 core\nin vec3 aPosition;\n")
    ok = write(tmp_path / "ok.frag", VALID)
    done = run_cli("validate", str(empty), str(no_main), str(ok))
    assert done.returncode == 1, done.stdout + done.stderr
    assert f"FAIL {empty}" in done.stdout and f"FAIL {no_main}" in done.stdout
    assert f"ok   {ok}" in done.stdout
    assert "1 valid, 2 failed" in done.stdout
    assert "no main()" in done.stderr


def test_main_in_a_comment_only_is_no_main(tmp_path):
    f = write(tmp_path / "comment.frag", "#version 330 core\n// void main() {}\n")
    assert validate_sources([("comment.frag", f.read_text())])[0].ok is False


def test_file_names_that_look_like_options_are_files(tmp_path):
    write(tmp_path / "-V.frag", VALID)
    write(tmp_path / "-o.frag", INVALID)
    write(tmp_path / "ok.frag", VALID)
    done = run_cli("validate", "--", "-V.frag", "./-o.frag", "ok.frag", cwd=tmp_path)
    assert done.returncode == 1, done.stdout + done.stderr
    assert done.stdout.splitlines()[:3] == ["ok   -V.frag", "FAIL ./-o.frag", "ok   ok.frag"]
    assert "2 valid, 1 failed" in done.stdout


def test_each_file_gets_its_own_verdict(tmp_path):
    """Names are matched exactly and in order: ' a.frag' (a leading space) is not
    'a.frag', and a file given twice gets two verdicts."""
    write(tmp_path / " a.frag", INVALID)
    write(tmp_path / "a.frag", VALID)
    done = run_cli("validate", " a.frag", "a.frag", " a.frag", cwd=tmp_path)
    assert done.returncode == 1
    assert done.stdout.splitlines() == ["FAIL  a.frag", "ok   a.frag", "FAIL  a.frag",
                                        "3 files: 1 valid, 2 failed"]


def test_sources_of_the_same_name_stay_apart():
    results = validate_sources([("p.frag", INVALID), ("p.frag", VALID)])
    assert [r.ok for r in results] == [False, True]
    assert [r.path for r in results] == ["p.frag", "p.frag"]


def test_a_folder_is_not_a_file(tmp_path):
    (tmp_path / "shaders.frag").mkdir()
    done = run_cli("validate", str(tmp_path / "shaders.frag"))
    assert done.returncode == 2
    line = one_line(done.stderr)
    assert "not a file" in line and "no such file" not in line


# --- a validator that cannot run: exit status 3 ------------------------------------------

def _prefix_patch(prefix: Path | None) -> str:
    """Make the CLI look for glslangValidator in ``prefix`` only (None: nowhere), with
    PATH and LD_LIBRARY_PATH emptied, so that only that copy can be found and loaded."""
    found = f"[__import__('pathlib').Path({str(prefix)!r})]" if prefix else "[]"
    return textwrap.dedent(f"""
        import os
        os.environ["PATH"] = "/nonexistent"
        os.environ.pop("LD_LIBRARY_PATH", None)
        import shadergen.glslang as g
        g.cmeel_prefixes = lambda: {found}
    """)


def test_validator_not_found_exits_3(tmp_path):
    ok = write(tmp_path / "ok.frag", VALID)
    done = run_cli("validate", str(ok), prelude=_prefix_patch(None))
    assert done.returncode == 3, done.stdout + done.stderr
    assert "glslangValidator not found" in one_line(done.stderr)
    assert "FAIL" not in done.stdout


def test_validator_missing_its_shared_library_exits_3(tmp_path):
    """The base-install bug: glslangValidator without libSPIRV-Tools-shared.so. A copy of
    the binary in a prefix whose lib/ is empty cannot start: that is no shader's fault."""
    real = validator()
    prefix = tmp_path / "site" / "cmeel.prefix"
    (prefix / "bin").mkdir(parents=True)
    (prefix / "lib").mkdir()
    shutil.copy2(real.argv0, prefix / "bin" / "glslangValidator")
    ok = write(tmp_path / "ok.frag", VALID)
    for args in ([str(ok)], ["--all", "--no-progress"]):
        done = run_cli("validate", *args, prelude=_prefix_patch(prefix))
        assert done.returncode == 3, done.stdout + done.stderr
        line = one_line(done.stderr)
        assert "error while loading shared libraries" in line and "pip install" in line
        assert "FAIL" not in done.stdout


# --- HOME and cmeel's config --------------------------------------------------------------

def test_broken_cmeel_config_does_not_stop_validate(tmp_path):
    """Importing cmeel reads ~/.config/cmeel/cmeel.toml; the validator is found without it."""
    home = tmp_path / "home"
    (home / ".config" / "cmeel").mkdir(parents=True)
    (home / ".config" / "cmeel" / "cmeel.toml").write_text("jobs = [[[\n")
    ok = write(tmp_path / "ok.frag", VALID)
    env = {k: v for k, v in os.environ.items() if k != "XDG_CONFIG_HOME"} | {"HOME": str(home)}
    done = run_cli("validate", str(ok), env=env)
    assert done.returncode == 0, done.stderr
    assert f"ok   {ok}" in done.stdout


def test_unreadable_home_does_not_stop_validate():
    """HOME with mode 000. Root reads it anyway: as root the CLI runs without the
    capabilities that let root pass mode bits (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH),
    and where they cannot be dropped the test is skipped, saying why."""
    base = Path(tempfile.mkdtemp(prefix="shadergen-home-"))
    home = base / "home"
    home.mkdir()
    try:
        ok = write(base / "ok.frag", VALID)
        home.chmod(0o000)
        preexec = _drop_dac_capabilities if os.geteuid() == 0 else None
        probe = subprocess.run([sys.executable, "-c", "import os, sys; "
                                f"sys.exit(os.access({str(home)!r}, os.R_OK))"],
                               preexec_fn=preexec)
        if probe.returncode != 0:
            pytest.skip("a folder of mode 000 stays readable here (root, and its "
                        "capabilities could not be dropped)")
        env = {k: v for k, v in os.environ.items() if k != "XDG_CONFIG_HOME"}
        env["HOME"] = str(home)
        code = "import sys\nfrom shadergen.cli import main\nsys.exit(main(sys.argv[1:]))"
        done = subprocess.run([sys.executable, "-c", code, "validate", str(ok)],
                              capture_output=True, text=True, env=env, preexec_fn=preexec,
                              timeout=300)
        assert done.returncode == 0, done.stderr
        assert "PermissionError" not in done.stderr
        assert f"ok   {ok}" in done.stdout
    finally:
        home.chmod(0o700)
        shutil.rmtree(base)


def _drop_dac_capabilities() -> None:
    """In the child, before exec: drop the capabilities by which root reads any file from
    the bounding set, so that the exec'd interpreter is held to mode bits like anyone."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    for cap in (1, 2):  # CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH
        libc.prctl(24, cap, 0, 0, 0)  # PR_CAPBSET_DROP; a failure shows in the probe


# --- missing optional extras and commands -------------------------------------------------

def test_plot_without_matplotlib_is_one_line_naming_the_extra(tmp_path):
    """matplotlib hidden; and the GL context poisoned, so that the check must come first."""
    prelude = textwrap.dedent("""
        import sys
        sys.modules["matplotlib"] = None  # import matplotlib -> ImportError, as if absent
        import shadergen.runtime.context as context
        def no_gl(*args, **kwargs):
            raise SystemExit("reached the GL context before checking for matplotlib")
        context.shared_headless = no_gl
    """)
    done = run_cli("accuracy", "--plot", str(tmp_path / "x.png"), prelude=prelude)
    assert done.returncode == 2, done.stderr
    line = one_line(done.stderr)
    assert "matplotlib" in line and "pip install 'shadergen[plot]'" in line
    assert not (tmp_path / "x.png").exists()


def test_binary_obj_is_reported_as_binary(tmp_path):
    pytest.importorskip("trimesh", reason="the meshes extra (trimesh) is not installed")
    from shadergen.runtime.loading import load_mesh

    f = write(tmp_path / "model.obj", bytes(range(256)) * 8)
    with pytest.raises(UserError, match="binary") as err:
        load_mesh(f)
    assert "charset_normalizer" not in str(err.value)


def test_non_utf8_obj_is_reported_as_such(tmp_path):
    pytest.importorskip("trimesh", reason="the meshes extra (trimesh) is not installed")
    try:
        import charset_normalizer  # noqa: F401
    except ImportError:
        pass
    else:
        pytest.skip("charset_normalizer is installed: trimesh guesses the encoding itself")
    from shadergen.runtime.loading import load_mesh

    f = write(tmp_path / "latin1.obj", b"# caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(UserError, match=r"not UTF-8 text \(byte 0xe9 at offset 5\)") as err:
        load_mesh(f)
    assert "charset_normalizer" not in str(err.value)


@pytest.mark.parametrize("args", [["--help"], ["--smoke", "--frames", "3"]])
def test_bench_outside_a_checkout_says_so_in_one_line(args):
    prelude = textwrap.dedent("""
        from pathlib import Path
        import shadergen.commands.bench as bench
        bench.CHECKOUT = Path("/nonexistent")  # as in an installed package
    """)
    done = run_cli("bench", *args, prelude=prelude)
    assert done.returncode == 2, done.stdout + done.stderr
    assert "source checkout" in one_line(done.stderr)
    assert done.stdout == ""


def test_every_package_folder_is_in_pyproject():
    """A plain `pip install .` ships only the packages pyproject.toml lists: a new
    subpackage left out (shadergen/deferred was) installs a shadergen that cannot
    import it."""
    import tomllib

    root = Path(__file__).resolve().parents[1]
    listed = set(tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))
                 ["tool"]["setuptools"]["packages"])
    folders = {"shadergen." + p.parent.name for p in (root / "shadergen").glob("*/__init__.py")}
    assert folders and folders <= listed, sorted(folders - listed)
