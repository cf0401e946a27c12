"""Frame time of composed pairs on a full-frame render, variants interleaved.

GPU timer queries mean nothing on llvmpipe (it runs on the CPU), so a frame is
the wall time around draw + ctx.finish(). Machines are shared and noisy: every
program is drawn a few times first (llvmpipe compiles shaders lazily, at their
first draw), then the variants take turns frame after frame, each round in a new
(seeded) order: a draw is slower right after a heavy one, and in a fixed cyclic
order a variant would always follow the same neighbour (measured: +30 % for the
one behind the heaviest). Each variant gets the median of its frames.
"""

from __future__ import annotations

import random
import statistics
import time
from collections.abc import Sequence
from typing import Self

import moderngl
import numpy as np

from .inputs import Group
from .probe import Probe, _write, _write_matrices, uniform

DEFAULT_SIZE = 1024
DEFAULT_FRAMES = 25
WARMUP = 3


def _quad(size: int) -> np.ndarray:
    """A full-frame quad facing the eye at z = -3, its normals tilted towards the
    corners so that N, L, V and H vary over the frame (aPosition, aNormal, aPixel)."""
    rows = []
    for x, y in ((0, 0), (1, 0), (0, 1), (1, 1)):
        px, py = x * size - 0.5, y * size - 0.5
        sx, sy = 2 * x - 1, 2 * y - 1
        rows.append([1.5 * sx, 1.5 * sy, -3.0, 0.5 * sx, 0.5 * sy, 1.0, px, py])
    return np.array(rows, dtype=np.float32)


class FrameTimer:
    """Several probes drawn full-frame into one RGBA32F target."""

    def __init__(self, ctx: moderngl.Context, size: int = DEFAULT_SIZE) -> None:
        self.ctx = ctx
        self.size = size
        self.tex = ctx.texture((size, size), 4, dtype="f4")
        self.fbo = ctx.framebuffer(color_attachments=[self.tex])
        self.buf = ctx.buffer(_quad(size).tobytes())
        self._draws: list[tuple[Probe, moderngl.VertexArray, Group]] = []

    def add(self, probe: Probe, group: Group) -> int:
        """Draw ``probe`` with ``group``'s material and lights (its samples are unused)."""
        prog = probe.program
        names = [n for n in ("aPosition", "aNormal", "aPixel") if n in prog]
        fmt = " ".join(f if n in prog else f"{f[0]}x4"
                       for n, f in (("aPosition", "3f"), ("aNormal", "3f"), ("aPixel", "2f")))
        vao = self.ctx.vertex_array(prog, [(self.buf, fmt, *names)])
        self._draws.append((probe, vao, group))
        return len(self._draws) - 1

    def _draw(self, i: int) -> None:
        probe, vao, g = self._draws[i]
        prog = probe.program
        uniform(prog, "uViewport").value = (float(self.size), float(self.size))
        _write_matrices(prog, g)
        _write(prog, g.material.uniform_values())
        _write(prog, g.light_set.uniform_values(None))
        vao.render(moderngl.TRIANGLE_STRIP)

    def measure(self, frames: int = DEFAULT_FRAMES, warmup: int = WARMUP) -> list[float]:
        """Median seconds per frame of every added draw, interleaved."""
        ctx = self.ctx
        self.fbo.use()
        ctx.disable(moderngl.BLEND | moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        n = len(self._draws)
        times: list[list[float]] = [[] for _ in range(n)]
        order = list(range(n))
        shuffle = random.Random(n).shuffle
        for round_ in range(warmup + frames):
            shuffle(order)
            for i in order:
                start = time.perf_counter()
                self._draw(i)
                ctx.finish()
                if round_ >= warmup:
                    times[i].append(time.perf_counter() - start)
        return [statistics.median(t) for t in times]

    def release(self) -> None:
        for _, vao, _ in self._draws:
            vao.release()
        self.buf.release()
        self.fbo.release()
        self.tex.release()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def frame_times(ctx: moderngl.Context, draws: Sequence[tuple[Probe, Group]],
                size: int = DEFAULT_SIZE, frames: int = DEFAULT_FRAMES) -> list[float]:
    with FrameTimer(ctx, size) as timer:
        for probe, group in draws:
            timer.add(probe, group)
        return timer.measure(frames)
