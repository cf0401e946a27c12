"""The command line as a user runs it: real processes, real files (the matrix of
modules and targets through the same ``main`` in this process)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from shadergen.registry import DEFAULT_REGISTRY
from shadergen.targets import TARGETS


def shadergen(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "shadergen", *args], capture_output=True,
                          text=True, cwd=cwd)


MODULE_FLAGS = (
    [["--diffuse", d] for d in DEFAULT_REGISTRY.diffuse]
    + [["--diffuse", "none", "--specular", sp] for sp in DEFAULT_REGISTRY.specular]
    + [["--specular", "phong", "--toon"]]
)


def in_process(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shadergen ARGS`` through :func:`shadergen.cli.main` in this process: the same
    parser and commands as the real process (which the other tests here start), without
    a second of interpreter start-up per call."""
    from shadergen.cli import main

    capsys.readouterr()
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("target", sorted(TARGETS))
@pytest.mark.parametrize("flags", MODULE_FLAGS, ids=lambda f: "-".join(f).replace("--", ""))
def test_generate_from_flags_every_module_and_target(tmp_path, capsys, flags, target):
    code, out, err = in_process(capsys, "generate", *flags, "--light", "spot=2", "--light",
                                "ambient", "--target", target, "-o", str(tmp_path))
    assert code == 0, err
    written = [Path(line) for line in out.split()]
    assert sorted(p.suffix for p in written) == [".frag", ".json", ".vert"]
    assert all(p.is_file() for p in written)
    code, out, err = in_process(capsys, "validate",
                                *[str(p) for p in written if p.suffix != ".json"])
    assert code == 0, out + err
    manifest = json.loads(next(p for p in written if p.suffix == ".json").read_text())
    assert manifest["target"] == target and manifest["lights"] == {"ambient": 1, "spot": 2}


SCENE = """
name = "two"
target = "es300"

[[lights]]
kind = "directional"
direction = [1, 1, 1]

[[lights]]
kind = "spot"
angle_min = 10
angle_max = 12

[[objects]]
mesh = "sphere"
[objects.material]
diffuse = "oren_nayar"
sigma2 = 0.5
specular = "cook_torrance"
roughness = 0.2
variants = { fresnel = "exact" }

[[objects]]
mesh = "cube"
[objects.material]
diffuse = "lambert"
toon = true
diffuse_step1 = 0.3

[[objects]]
mesh = "torus"
[objects.material]
diffuse = "lambert"
toon = true
kd = [0.1, 0.9, 0.2]
"""


def test_generate_from_scene_file(tmp_path):
    scene = tmp_path / "two.toml"
    scene.write_text(SCENE)
    done = shadergen("generate", str(scene), "-o", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    written = sorted(Path(line).name for line in done.stdout.split())
    # two distinct material structures (the last two objects share one)
    assert written == sorted([
        "lambert+nospecular+toon__directional1+spot1__es300.frag",
        "lambert+nospecular+toon__directional1+spot1__es300.json",
        "lambert+nospecular+toon__directional1+spot1__es300.vert",
        "oren_nayar+cook_torrance-exact__directional1+spot1__es300.frag",
        "oren_nayar+cook_torrance-exact__directional1+spot1__es300.json",
        "oren_nayar+cook_torrance-exact__directional1+spot1__es300.vert",
    ])
    frag = (tmp_path / "out" / "oren_nayar+cook_torrance-exact__directional1+spot1__es300.frag")
    assert "#version 300 es" in frag.read_text()
    assert "Fresnel, the exact dielectric equation" in frag.read_text()


def test_list_shows_every_module_parameter_variant_and_target():
    done = shadergen("list")
    assert done.returncode == 0
    out = done.stdout
    tables = (DEFAULT_REGISTRY.lights, DEFAULT_REGISTRY.diffuse, DEFAULT_REGISTRY.specular,
              DEFAULT_REGISTRY.quantizers)
    for table in tables:
        for name, module in table.items():
            assert f"  {name} " in out
            for p in module.params:
                assert p.name in out and p.range_text() in out
            for axis, options in module.options.items():
                assert f"variant {axis}: {' | '.join(options)}" in out
    for target in TARGETS:
        assert f"  {target} " in out


# The full catalogue of bad inputs runs in-process in test_troubleshooting.py; these
# few go through a real process: the installed entry point, its exit status, no traceback.
BAD_INPUT = [
    (["generate", "--diffuse", "lamber", "--light", "spot"], "did you mean 'lambert'"),
    (["generate", "--specular", "phong", "--param", "ns=-1", "--light", "spot"],
     "phong.ns = -1 is outside [0, 1e+06]"),
    (["validate", "nothere.frag"], "no such file: nothere.frag"),
]


@pytest.mark.parametrize("args,message", BAD_INPUT, ids=lambda v: str(v)[:40])
def test_bad_input_is_one_line_and_status_2(tmp_path, args, message):
    done = shadergen(*args, "-o", str(tmp_path / "out")) if args[0] == "generate" \
        else shadergen(*args)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert message in lines[0]
    assert not (tmp_path / "out").exists()


def test_validate_reports_glslang_errors_with_status_1(tmp_path):
    bad = tmp_path / "bad.frag"
    bad.write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(x); }\n")
    good = tmp_path / "good.vert"
    good.write_text("#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n")
    done = shadergen("validate", str(bad), str(good))
    assert done.returncode == 1
    assert "FAIL" in done.stdout and "ok" in done.stdout
    assert "'x' : undeclared identifier" in done.stderr


def test_debug_shows_the_traceback():
    done = shadergen("--debug", "generate", "--light", "nope")
    assert done.returncode != 0 and "Traceback" in done.stderr


@pytest.mark.full  # the whole variant matrix on every target: about 45,000 pairs (7 min)
def test_validate_all_passes_and_counts(capsys):
    # in this process (the real process's start is covered by the other commands here):
    # its forked workers find in the registry's cache whatever pairs this process composed
    code, out, err = in_process(capsys, "validate", "--all", "--no-progress")
    assert code == 0, out[-2000:] + err[-2000:]
    line = out.strip().splitlines()[-1]
    # the counts follow from the registry, not from literals: every structure x light
    # set x target, the loop pairs, the output stage's pairs; refused are the structures
    # with no BRDF under light sets with no ambient light
    from shadergen.matrix import kd_source_specs, light_subsets, loop_specs, output_specs, specs
    from shadergen.registry import DEFAULT_REGISTRY as r
    from shadergen.targets import TARGETS

    every = len(list(specs())) + len(list(loop_specs())) + len(list(output_specs())) + \
        len(list(kd_source_specs()))
    dark = [ls for ls in light_subsets(r) if not any(r.light(k).ambient for k, _ in ls)]
    refused = (1 + len(r.quantizers)) * len(dark) * len(TARGETS)
    lit = every - refused
    assert line.startswith(f"validate --all: {every} pairs, {2 * lit} sources checked by "
                           f"glslang: {lit} valid, 0 failed, {refused} refused as unlit"), line


@pytest.mark.parametrize("pipeline", ["forward", "deferred"])
def test_no_lights_names_every_light_kind(tmp_path, pipeline):
    """generate without a light names every kind the registry holds (the area lights too:
    the message listed only the four point kinds), in one line."""
    done = shadergen("generate", "--pipeline", pipeline, "-o", str(tmp_path / "out"))
    assert done.returncode == 2
    line, = done.stderr.strip().splitlines()
    kinds = line.split("(KIND: ", 1)[1].rstrip(")").split(", ")
    assert kinds == list(DEFAULT_REGISTRY.light_forms())


def test_top_level_help_is_for_users(capsys):
    """`shadergen --help` said "one sub-command per module of ``shadergen.commands``"."""
    from shadergen.cli import main

    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert "``" not in text and "shadergen.commands" not in text
    assert "GLSL vertex/fragment shader pairs" in text and "Exit status" in text


def test_accuracy_plot_help_names_every_format_it_writes(capsys):
    """--plot said "scatter plot PNG"; --cases area writes SVG."""
    from shadergen.cli import main

    with pytest.raises(SystemExit):
        main(["accuracy", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    plot = text.split("--plot FILE ", 1)[1]  # the option's line, not the usage's "FILE]".split(" --", 1)[0]
    assert ".png" in plot and ".svg" in plot and "SVG for --cases area" in plot
