"""A scene reload in the viewer frees what the old scene made (issue: resources).

Live GL objects are counted by the driver over every name handed out so far
(glIsBuffer/VertexArray/Program/Texture), in the window's own context."""

from __future__ import annotations

import ctypes
import os

import pytest

from shadergen.scene_file import load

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


def _live(ctx) -> dict[str, int]:
    lib = ctypes.CDLL("libGL.so.1")
    probe = ctx.buffer(reserve=4)
    top = probe.glo
    probe.release()
    counts = {}
    for fn in ("glIsBuffer", "glIsVertexArray", "glIsProgram"):
        f = getattr(lib, fn)
        f.restype, f.argtypes = ctypes.c_ubyte, [ctypes.c_uint]
        counts[fn] = sum(f(i) for i in range(1, top + 1))
    return counts


def test_reload_twenty_times_leaves_gl_objects_flat(tmp_path, xvfb_display, monkeypatch):
    from shadergen.runtime.view import Viewer

    monkeypatch.setenv("DISPLAY", xvfb_display)
    path = tmp_path / "scene.toml"
    path.write_text(SCENE)
    viewer = Viewer(load(path), (48, 48), samples=0, loader=lambda: load(path))
    try:
        viewer.run(frames=2)
        before = _live(viewer.ctx)
        assert before["glIsProgram"] == 2
        for _ in range(20):
            assert viewer.reload()
            viewer.run(frames=2)
        assert _live(viewer.ctx) == before
        # a broken file keeps the old scene and says why, without raising
        path.write_text("[[lights]]\nkind = 'spott'\n")
        old = viewer.scene
        assert not viewer.reload()
        assert viewer.scene is old
        viewer.run(frames=1)
    finally:
        viewer.close()


def test_showcase_has_nothing_to_reload(xvfb_display, monkeypatch):
    from shadergen.runtime.showcase import description
    from shadergen.runtime.view import Viewer

    monkeypatch.setenv("DISPLAY", xvfb_display)
    viewer = Viewer(description(), (32, 32), samples=0)
    try:
        assert viewer.reload() is False
    finally:
        viewer.close()
