"""The deferred pipeline from the command line: render, generate, and view's live switch."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np

from shadergen.cli import main
from shadergen.glslang import validate_sources

ROOT = Path(__file__).resolve().parents[2]
COURSE = ROOT / "examples" / "course.toml"


def _png(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def test_render_deferred_matches_forward_and_prints_the_layout(tmp_path, capsys):
    flags = ["--size", "160x120", "--samples", "0"]
    assert main(["render", str(COURSE), *flags, "-o", str(tmp_path / "f.png")]) == 0
    for gbuffer in ("precise", "compact"):
        out = tmp_path / f"{gbuffer}.png"
        capsys.readouterr()
        assert main(["render", str(COURSE), *flags, "--pipeline", "deferred",
                     "--gbuffer", gbuffer, "-o", str(out)]) == 0
        printed = capsys.readouterr().out
        assert f"G-buffer ({gbuffer})" in printed and "bytes per pixel" in printed
        diff = np.abs(_png(out) - _png(tmp_path / "f.png"))
        if gbuffer == "precise":
            # within 2e-5 of forward (test_deferred.py): 8-bit rounding flips one level
            assert diff.max() <= 1
        else:
            # within the compact bound; toon-free scene: few pixels move a level or two
            assert (diff > 1).mean() < 0.01 and diff.max() <= 8
        assert _png(out).max() > 100


def test_generate_deferred_writes_valid_programs_and_manifests(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["generate", str(COURSE), "--pipeline", "deferred", "--gbuffer", "compact",
                 "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "G-buffer (compact)" in printed
    manifests = sorted(out.glob("*.json"))
    roles = [json.loads(p.read_text())["role"] for p in manifests]
    from shadergen import scene_file

    d = scene_file.load(COURSE)
    structures = {o.material.structure for o in d.objects}
    # one geometry program per material structure, one full-screen lighting program each
    assert roles.count("geometry") == len(structures)
    assert roles.count("lighting") == len(structures)
    for m in manifests:
        data = json.loads(m.read_text())
        g = data["gbuffer"]
        assert g["bytes_per_pixel"] == sum(a["bytes"] for a in g["attachments"]) + \
            g["depth"]["bytes"]
        results = validate_sources([(p.name, p.read_text())
                                    for p in (m.with_suffix(".vert"), m.with_suffix(".frag"))])
        assert all(r.ok for r in results), [r for r in results if not r.ok]



def test_generate_reads_the_material_flags_alike_in_both_pipelines(tmp_path, capsys):
    """One reading of SCENE and the flags for both pipelines: the deferred one wrote a
    scene's programs without toon under --toon (exit 0), where forward refuses the flag,
    and took --param diffuse=... over --diffuse, where forward says to use --diffuse."""
    scene = tmp_path / "plain.toml"
    scene.write_text('[[lights]]\nkind = "positional"\nposition = [0, 2, 2]\n'
                     '[[objects]]\nmesh = "sphere"\n')
    for pipeline in ("forward", "deferred"):
        out = tmp_path / pipeline
        capsys.readouterr()
        assert main(["generate", str(scene), "--toon", "--pipeline", pipeline,
                     "-o", str(out)]) == 2
        err = capsys.readouterr().err
        assert "--toon cannot be combined with a scene file" in err and err.count("\n") == 1
        assert not out.exists()
        assert main(["generate", "--light", "positional", "--param", "diffuse=minnaert",
                     "--pipeline", pipeline, "-o", str(out)]) == 2
        assert "--param diffuse: use --diffuse instead" in capsys.readouterr().err
        assert not out.exists()
        # from flags, both pipelines shade toon: every program's structure says so
        assert main(["generate", "--light", "positional", "--toon", "--pipeline", pipeline,
                     "-o", str(out)]) == 0
        written = sorted(p.name for p in out.iterdir())
        assert written and all("+toon" in name for name in written), written


VIEW = textwrap.dedent("""
    import json, sys
    import numpy as np
    from shadergen import scene_file
    from shadergen.runtime.view import Viewer
    viewer = Viewer(scene_file.load(sys.argv[1]), (80, 60), samples=0)
    g = viewer.glfw
    frames, titles = [], []
    try:
        for key in (None, g.KEY_D, g.KEY_G, g.KEY_D):
            if key is not None:
                viewer._on_key(viewer.window, key, 0, g.PRESS, 0)
            frames.append(viewer.run(frames=1).astype(int))
            titles.append(g.get_window_title(viewer.window) if hasattr(g, "get_window_title")
                          else viewer.scene.pipeline + " " + viewer.scene.deferred.gbuffer)
    finally:
        viewer.close()
    print(json.dumps({"titles": titles,
                      "diff": [int(np.abs(f - frames[0]).max()) for f in frames],
                      "far": [float((np.abs(f - frames[0]) > 1).mean()) for f in frames],
                      "bright": int(frames[1].max())}))
""")


def test_view_switches_pipeline_and_gbuffer_live(tmp_path, xvfb_display):
    script = tmp_path / "view.py"
    script.write_text(VIEW)
    done = subprocess.run([sys.executable, str(script), str(COURSE)], capture_output=True,
                          text=True, env={**os.environ, "DISPLAY": xvfb_display}, timeout=300)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    forward, deferred, compact, back = result["titles"]
    assert "forward" in forward and "deferred" in deferred and "precise" in deferred
    assert "compact" in compact and "forward" in back
    assert result["diff"][1] <= 1 and result["diff"][3] == 0  # precise deferred; forward again
    assert result["far"][2] < 0.01  # compact: within its bound, a level or two here and there
    assert result["bright"] > 100
