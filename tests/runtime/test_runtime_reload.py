"""A scene reload in the viewer frees what the old scene made (issue: resources).

Live GL objects are counted by the driver over every name handed out so far
(glIsBuffer/VertexArray/Program/Texture), in the window's own context. The
viewer runs in a child process: a GLX window context cannot be made current in
a process whose thread already has the tests' EGL context (X error BadAccess)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

SCENE = """
[[lights]]
kind = "directional"
direction = [1, 1, 1]

[[lights]]
kind = "spot"

[[objects]]
mesh = "sphere"
material = { diffuse = "oren_nayar", specular = "blinn_phong" }

[[objects]]
mesh = "torus"
translate = [2, 0, 0]
material = { diffuse = "lambert", toon = true }
"""

CHILD = textwrap.dedent("""
    import ctypes, json, sys
    from pathlib import Path
    from shadergen.scene_file import load
    from shadergen.runtime.view import Viewer
    from shadergen.runtime.showcase import description

    def live(ctx):
        lib = ctypes.CDLL("libGL.so.1")
        probe = ctx.buffer(reserve=4)
        top = probe.glo
        probe.release()
        out = {}
        for fn in ("glIsBuffer", "glIsVertexArray", "glIsProgram", "glIsTexture"):
            f = getattr(lib, fn)
            f.restype, f.argtypes = ctypes.c_ubyte, [ctypes.c_uint]
            out[fn] = sum(f(i) for i in range(1, top + 1))
        return out

    path = Path(sys.argv[1])
    viewer = Viewer(load(path), (48, 48), samples=0, loader=lambda: load(path))
    result = {}
    try:
        viewer.run(frames=2)
        result["before"] = live(viewer.ctx)
        result["reloads"] = sum(bool(viewer.reload()) for _ in range(20)
                                if viewer.run(frames=2) is not None)
        viewer.run(frames=2)
        result["after"] = live(viewer.ctx)
        path.write_text("[[lights]]\\nkind = 'spott'\\n")  # broken: keeps the old scene
        old = viewer.scene
        result["broken_reload"] = viewer.reload()
        result["kept_old_scene"] = viewer.scene is old
        viewer.run(frames=1)
    finally:
        viewer.close()
    viewer = Viewer(description(), (32, 32), samples=0)  # the showcase: no file to reload
    try:
        result["showcase_reload"] = viewer.reload()
    finally:
        viewer.close()
    print(json.dumps(result))
""")


def test_reload_twenty_times_leaves_gl_objects_flat(tmp_path, xvfb_display):
    path = tmp_path / "scene.toml"
    path.write_text(SCENE)
    done = subprocess.run([sys.executable, "-c", CHILD, str(path)], capture_output=True,
                          text=True, env={**os.environ, "DISPLAY": xvfb_display}, timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["reloads"] == 20
    assert result["before"]["glIsProgram"] == 2  # one program per material structure
    assert result["after"] == result["before"]
    assert result["broken_reload"] is False and result["kept_old_scene"] is True
    assert "reload: " in done.stderr and "spott" in done.stderr
    assert result["showcase_reload"] is False
