"""A scene reload in the viewer frees what the old scene made.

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

    VS = "#version 330 core\\nin vec3 a;\\nvoid main() { gl_Position = vec4(a, 1.0); }\\n"
    FS = "#version 330 core\\nout vec4 c;\\nvoid main() { c = vec4(1.0); }\\n"

    def live(ctx):
        # the newest name of each namespace bounds all (Mesa never reuses names)
        buf = ctx.buffer(reserve=12)
        tex = ctx.texture((1, 1), 4)
        prog = ctx.program(vertex_shader=VS, fragment_shader=FS)
        vao = ctx.vertex_array(prog, [(buf, "3f", "a")])
        tops = {"glIsBuffer": buf.glo, "glIsTexture": tex.glo, "glIsProgram": prog.glo + 2,
                "glIsVertexArray": vao.glo}
        for obj in (vao, prog, tex, buf):
            obj.release()
        lib = ctypes.CDLL("libGL.so.1")
        out = {}
        for fn, top in tops.items():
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


MINIMISED = textwrap.dedent("""
    from shadergen.runtime.view import Viewer
    from shadergen.runtime.showcase import description

    viewer = Viewer(description(), (32, 32), samples=0)
    try:
        viewer.glfw.get_framebuffer_size = lambda window: (0, 0)  # as when minimised
        viewer.frame()
        print("drew nothing, raised nothing")
    finally:
        viewer.close()
""")


def test_a_minimised_window_skips_its_frames(xvfb_display):
    """A minimised window's framebuffer is 0 x 0: its aspect, 0, is refused by Scene.draw,
    so the viewer skips the frame instead of stopping with an error."""
    done = subprocess.run([sys.executable, "-c", MINIMISED], capture_output=True, text=True,
                          env={**os.environ, "DISPLAY": xvfb_display}, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "drew nothing, raised nothing"
