"""The stiff catalogue (shadergen.accuracy.cases) through the deferred pipeline: no NaN
or Inf in the lit colour, for both G-buffer formats.

Each sample of a case is one point drawn at its own pixel into the G-buffer (the
accuracy probe's vertex shader feeding the geometry program), then every lighting
program of the case's material and lights runs over the whole target, added as the
runtime adds them (ONE + ONE, a float target). The compact format rebuilds P from the
point's depth, not the sample's: its colours there are not the case's, but every guard
on what the G-buffer stored (half floats of 1e30, exponents past 65504, zero normals)
is still exercised, and must keep the sum finite.
"""

from __future__ import annotations

from types import SimpleNamespace

import moderngl
import numpy as np
import pytest

from shadergen.accuracy.budget import HIGHP
from shadergen.accuracy.cases import catalogue
from shadergen.accuracy.probe import ROW, probe_vertex_source
from shadergen.deferred import compose_deferred, light_range
from shadergen.errors import UserError
from shadergen.lightset import LightSet
from shadergen.runtime.binding import write_uniforms
from shadergen.runtime.transforms import gl_bytes, normal_matrix
from shadergen.targets import get_target


def _draw(ctx, group, gbuffer: str) -> np.ndarray | None:
    """The deferred colour of every sample of ``group`` (n, 3); None where the probe
    cannot feed the material (a texture or vertex colours)."""
    lights = LightSet(group.lights, group.material.registry)
    programs = compose_deferred([group.material.structure], lights, "glsl330", gbuffer)
    geometry = programs.geometry[0]
    try:
        # the probe reads a pair's varyings and target: the geometry program's
        vertex = probe_vertex_source(SimpleNamespace(  # type: ignore[arg-type]
            varyings=geometry.varyings, target=get_target("glsl330")))
    except UserError:
        return None
    n = len(group)
    width, height = min(n, ROW), -(-n // ROW)
    index = np.arange(n)
    pixels = np.stack([index % ROW, index // ROW], axis=1).astype(np.float32)
    data = np.hstack([group.positions, group.normals, pixels]).astype(np.float32)
    layout = programs.layout
    colour = [ctx.texture((width, height), a.components, dtype=a.dtype)
              for a in layout.attachments]
    depth = ctx.depth_texture((width, height))
    depth.compare_func = ""
    target = ctx.texture((width, height), 4, dtype="f4" if gbuffer == "precise" else "f2")
    gfbo, lfbo = ctx.framebuffer(colour, depth), ctx.framebuffer([target])
    buf = ctx.buffer(data.tobytes())
    made = [buf, gfbo, lfbo, target, depth, *colour]
    try:
        prog = ctx.program(vertex_shader=vertex, fragment_shader=geometry.fragment)
        made.append(prog)
        names = [k for k in ("aPosition", "aNormal", "aPixel") if k in prog]
        fmt = " ".join(f if k in prog else f"{f[0]}x4" for k, f in
                       (("aPosition", "3f"), ("aNormal", "3f"), ("aPixel", "2f")))
        vao = ctx.vertex_array(prog, [(buf, fmt, *names)])
        made.append(vao)
        gfbo.use()
        gfbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.disable(moderngl.BLEND | moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        prog["uViewport"].value = (float(width), float(height))
        if "uMatVM" in prog:
            prog["uMatVM"].write(gl_bytes(group.model_view))
        if "uMatN" in prog:
            prog["uMatN"].write(gl_bytes(normal_matrix(group.model_view)))
        write_uniforms(prog, group.material.uniform_values())
        vao.render(moderngl.POINTS, vertices=n)
        lfbo.use()
        lfbo.clear(0.0, 0.0, 0.0, 0.0)
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = moderngl.ONE, moderngl.ONE
        for i, t in enumerate(colour):
            t.use(i)
        depth.use(len(colour))
        passes = [(p, lights) for p in programs.screen if p is not None] if any(
            light_range(item) is None for item in group.lights) else []
        screen = LightSet(tuple(item for item in group.lights if light_range(item) is None),
                          lights.registry) if passes else None
        passes = [(p, screen) for p, _ in passes]
        for item in group.lights:
            if light_range(item) is not None:
                one = LightSet((item,), lights.registry)
                passes += [(p, one) for p in programs.volumes[item.kind] if p is not None]
        for p, values in passes:
            lp = ctx.program(vertex_shader=p.vertex, fragment_shader=p.fragment)
            made.append(lp)
            for i in range(len(colour)):
                if f"uGBuffer{i}" in lp:
                    lp[f"uGBuffer{i}"].value = i
            if "uGDepth" in lp:
                lp["uGDepth"].value = len(colour)
            write_uniforms(lp, {"uInvMatP": np.eye(4, dtype=np.float32),
                                 "uViewportSize": (float(width), float(height))})
            write_uniforms(lp, values.uniform_values(None))
            empty = ctx.vertex_array(lp, [])
            made.append(empty)
            empty.render(moderngl.TRIANGLES, vertices=3)
        ctx.disable(moderngl.BLEND)
        raw = np.frombuffer(target.read(), dtype=np.float32 if gbuffer == "precise"
                            else np.float16).astype(np.float32)
        return raw.reshape(height, width, 4).reshape(-1, 4)[:n, :3]
    finally:
        for obj in reversed(made):
            obj.release()


CASES = catalogue()


def _bad_cases(gl, gbuffer: str, cases) -> tuple[int, list[str]]:
    drawn = 0
    bad = []
    for case in cases:
        for group in case.groups(HIGHP):
            try:
                out = _draw(gl, group, gbuffer)
            except UserError:
                continue  # a material the deferred pipeline refuses (a tangent BRDF)
            if out is None:
                continue
            drawn += len(out)
            if not np.isfinite(out).all():
                bad.append(case.name)
    return drawn, bad


@pytest.mark.full  # the whole catalogue through both G-buffers (15-30 s each on llvmpipe)
@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
def test_the_stiff_catalogue_stays_finite_deferred(gl, gbuffer):
    drawn, bad = _bad_cases(gl, gbuffer, CASES)
    assert drawn > 0
    assert bad == []
