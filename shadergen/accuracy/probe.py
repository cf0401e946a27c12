"""Evaluate a composed fragment shader on the GPU at chosen samples.

Each sample is one point drawn at its own pixel of an RGBA32F render target, so
the fragment shader's output is read back as the float32 it computed (no 8-bit
rounding, no blending, no interpolation: a point's varyings are its vertex's).
A small probe vertex shader (templates/probe_vertex.glsl.j2, in the pair's own
dialect so that ES sources link) computes vPosition and vNormal from per-sample
attributes with the composed vertex shader's own expressions, and vTangent where
a BRDF needs the tangent (each sample's tangent is perpendicular to its normal).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import moderngl
import numpy as np

from shadergen.compose import ShaderPair, compose
from shadergen.errors import UserError
from shadergen.glsl import library_for
from shadergen.templating import read_snippet, render

from .inputs import Group, normal_matrix

#: pixels per row of the probe's render target
ROW = 256
#: what a pixel holds when no sample was drawn there
UNDRAWN = -1.0e30
#: varyings the probe can feed
FED = ("vPosition", "vNormal", "vTangent")
#: what brings in each varyings it cannot: a material's kd_source or a module's need
UNFED = {"vTexcoord": "texture coordinates (kd_source = 'texture' or a module that needs "
         "Need.TEXCOORD)", "vTexcoord1": "second texture coordinates (a map on texcoords1)",
         "vColor": "vertex colours (kd_source = 'vertex' or "
         "'texture_vertex')"}


def probe_vertex_source(pair: ShaderPair) -> str:
    varyings = pair.varyings
    missing = [v.name for v in varyings if v.name not in FED]
    if missing:
        why = "; ".join(f"{name}: {UNFED.get(name, 'a stream it has no samples of')}"
                        for name in missing)
        raise UserError(f"the accuracy probe cannot feed {', '.join(missing)} ({why}): it "
                        "samples positions, normals and tangents only")
    t = pair.target
    unit = {"vNormal", "vTangent"}
    names = "unitVector" if any(v.name in unit for v in varyings) else ""
    return render("probe_vertex.glsl.j2", {"version_line": t.version_line, "es": t.es,
                                           "legacy": t.legacy, "varyings": varyings,
                                           "library": library_for([names], "highp"),
                                           "read": read_snippet})


def uniform(prog: moderngl.Program, name: str) -> moderngl.Uniform:
    member = prog[name]
    assert isinstance(member, moderngl.Uniform), name
    return member


def _write(prog: moderngl.Program, values: Mapping[str, Any]) -> None:
    for name, value in values.items():
        if name in prog:
            uniform(prog, name).write(np.asarray(value, dtype=np.float32).tobytes())


def _matrix_bytes(m: np.ndarray) -> bytes:
    return np.ascontiguousarray(np.asarray(m, dtype=np.float64).T, dtype=np.float32).tobytes()


def _write_matrices(prog: moderngl.Program, g: Group) -> None:
    if "uMatVM" in prog:
        uniform(prog, "uMatVM").write(_matrix_bytes(g.model_view))
    if "uMatN" in prog:
        uniform(prog, "uMatN").write(_matrix_bytes(normal_matrix(g.model_view)))


class Probe:
    """One composed pair, compiled with the probe vertex shader."""

    def __init__(self, ctx: moderngl.Context, pair: ShaderPair) -> None:
        self.ctx = ctx
        self.pair = pair
        self.program = ctx.program(vertex_shader=probe_vertex_source(pair),
                                   fragment_shader=pair.fragment)

    def evaluate(self, groups: Sequence[Group]) -> np.ndarray:
        """The float32 colours of every sample of ``groups``, in order: (n, 3)."""
        n = sum(len(g) for g in groups)
        if n == 0:
            return np.zeros((0, 3), dtype=np.float32)
        width, height = min(n, ROW), -(-n // ROW)
        index = np.arange(n)
        pixels = np.stack([index % ROW, index // ROW], axis=1).astype(np.float32)
        positions = np.concatenate([g.positions for g in groups]).astype(np.float32)
        normals = np.concatenate([g.normals for g in groups]).astype(np.float32)
        # every group has its tangents (Group sets them): the filter is for the type
        tangents = np.concatenate([g.tangents for g in groups if g.tangents is not None]
                                  ).astype(np.float32)
        ctx, prog = self.ctx, self.program
        data = np.hstack([positions, normals, tangents, pixels]).astype(np.float32)
        buf = ctx.buffer(data.tobytes())
        layout = [("aPosition", "3f"), ("aNormal", "3f"), ("aTangent", "3f"), ("aPixel", "2f")]
        used = [(name, fmt) for name, fmt in layout if name in prog]
        fmt = " ".join(f if name in prog else f"{f[0]}x4" for name, f in layout)
        vao = ctx.vertex_array(prog, [(buf, fmt, *[name for name, _ in used])])
        tex = ctx.texture((width, height), 4, dtype="f4")
        fbo = ctx.framebuffer(color_attachments=[tex])
        try:
            fbo.use()
            ctx.disable(moderngl.BLEND | moderngl.DEPTH_TEST | moderngl.CULL_FACE)
            fbo.clear(UNDRAWN, UNDRAWN, UNDRAWN, UNDRAWN)
            uniform(prog, "uViewport").value = (float(width), float(height))
            first = 0
            for g in groups:
                _write_matrices(prog, g)
                _write(prog, g.material.uniform_values())
                _write(prog, g.light_set.uniform_values(None))
                vao.render(moderngl.POINTS, vertices=len(g), first=first)
                first += len(g)
            raw = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32)
        finally:
            vao.release()
            buf.release()
            fbo.release()
            tex.release()
        out = raw.reshape(height, width, 4).reshape(-1, 4)[:n, :3]
        if np.any(out == UNDRAWN):
            raise RuntimeError("the probe left samples undrawn")
        return out.copy()


class ProbeCache:
    """Probes by (structure, lights, target, precision, registry): one compile each per
    process. The registry is part of the key (held, so never mistaken for a later one
    at the same address): two registries' same-named modules may differ."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self._probes: dict[str, Probe] = {}

    def pair(self, group: Group, target: str, precision: str) -> ShaderPair:
        # compose caches per registry, by a key that changes with any module's files
        return compose(group.material, group.light_set, target, precision)

    def probe(self, group: Group, target: str, precision: str) -> Probe:
        pair = self.pair(group, target, precision)
        probe = self._probes.get(pair.key)
        if probe is None:
            probe = self._probes[pair.key] = Probe(self.ctx, pair)
        return probe

    def evaluate(self, groups: Sequence[Group], target: str, precision: str) -> list[np.ndarray]:
        """GPU colours per group; groups that share a program are drawn together."""
        by_key: dict[str, list[int]] = {}
        for i, g in enumerate(groups):
            by_key.setdefault(self.pair(g, target, precision).key, []).append(i)
        out: list[np.ndarray | None] = [None] * len(groups)
        for indices in by_key.values():
            chosen = [groups[i] for i in indices]
            values = self.probe(chosen[0], target, precision).evaluate(chosen)
            start = 0
            for i, g in zip(indices, chosen):
                out[i] = values[start:start + len(g)]
                start += len(g)
        return [o for o in out if o is not None]
