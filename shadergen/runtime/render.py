"""Offscreen rendering: a multisampled float framebuffer, resolved, read back.

The shaders write linear RGB, unclamped. The framebuffer is RGBA32F so the
values survive untouched until :func:`to_8bit` clamps them to [0, 1] and, on
request, applies the sRGB transfer function (gamma-correct output) before
rounding to 8 bits.
"""

from __future__ import annotations

import io

import moderngl
import numpy as np

from ..errors import UserError, show
from .scene import Scene


class Offscreen:
    """Colour (RGBA32F) and depth attachments of ``size``, with ``samples`` MSAA
    samples (0 or 1: none). :meth:`read` resolves and returns linear RGB."""

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], samples: int = 4) -> None:
        check_size(ctx, size)
        if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)):
            raise UserError(f"samples = {show(samples)} must be a whole number of samples "
                            "per pixel")
        if samples < 0 or samples > ctx.max_samples:
            raise UserError(f"--samples {samples}: this GL driver takes 0 to "
                            f"{ctx.max_samples} samples")
        if samples > 1 and samples & (samples - 1):  # moderngl's rule
            raise UserError(f"--samples {samples} must be 0, 1 or a power of two")
        self.ctx, self.size = ctx, size
        self.samples = samples if samples > 1 else 0
        self.fbo = ctx.framebuffer(
            ctx.renderbuffer(size, 4, samples=self.samples, dtype="f4"),
            ctx.depth_renderbuffer(size, samples=self.samples))
        self.resolved = (ctx.framebuffer(ctx.renderbuffer(size, 4, dtype="f4"))
                         if self.samples else self.fbo)

    def use(self) -> None:
        self.fbo.use()
        self.ctx.viewport = (0, 0, *self.size)

    def read(self) -> np.ndarray:
        """Linear RGB, float32, shape (height, width, 3), first row at the top."""
        if self.samples:
            self.ctx.copy_framebuffer(self.resolved, self.fbo)  # the MSAA resolve
        data = self.resolved.read(components=3, dtype="f4")
        w, h = self.size
        return np.frombuffer(data, dtype=np.float32).reshape(h, w, 3)[::-1].copy()

    def release(self) -> None:
        for fbo in {self.fbo, self.resolved}:
            for attachment in (*fbo.color_attachments, fbo.depth_attachment):
                if attachment is not None:
                    attachment.release()
            fbo.release()


def check_size(ctx: moderngl.Context, size: tuple[int, int]) -> None:
    limit = int(ctx.info["GL_MAX_RENDERBUFFER_SIZE"])
    if isinstance(size, (str, bytes)) or not isinstance(size, (tuple, list)) or len(size) != 2 \
            or not all(isinstance(n, (int, np.integer)) and not isinstance(n, bool)
                       for n in size):
        raise UserError(f"size = {show(size)} must be (width, height), two whole numbers "
                        "of pixels")
    w, h = size
    if not (1 <= w <= limit and 1 <= h <= limit):
        raise UserError(f"--size {w}x{h}: each side must be 1 to {limit} pixels")


def render_linear(scene: Scene, size: tuple[int, int], samples: int = 4) -> np.ndarray:
    """One frame of ``scene`` as linear RGB floats, (height, width, 3)."""
    target = Offscreen(scene.ctx, size, samples)
    try:
        target.use()
        scene.draw(size[0] / size[1])
        return target.read()
    finally:
        target.release()


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB transfer function (IEC 61966-2-1) on values in [0, 1]."""
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)


def to_8bit(linear: np.ndarray, gamma: bool = False) -> np.ndarray:
    """Clamp to [0, 1], optionally sRGB-encode, round to the nearest of 256 levels."""
    x = srgb_encode(linear) if gamma else np.clip(linear, 0.0, 1.0)
    return np.rint(x * 255.0).astype(np.uint8)


def png_bytes(rgb8: np.ndarray) -> bytes:
    from PIL import Image

    out = io.BytesIO()
    Image.fromarray(rgb8, "RGB").save(out, format="PNG")
    return out.getvalue()
