"""A GL context: headless EGL (Mesa llvmpipe runs it with no GPU), or the user's own."""

from __future__ import annotations

from functools import lru_cache

import moderngl

from ..errors import UserError

EGL_HELP = ("no OpenGL context could be made through EGL: install Mesa's EGL and DRI "
            "drivers (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri; "
            "Fedora: dnf install mesa-libEGL mesa-dri-drivers)")


def create_headless(require: int = 330) -> moderngl.Context:
    """A standalone context through EGL; a clear error naming the packages if none."""
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl", require=require)
    except Exception as exc:  # moderngl raises plain Exception for a missing EGL/driver
        raise UserError(f"{EGL_HELP} ({exc})") from None
    return ctx


@lru_cache(maxsize=1)
def shared_headless() -> moderngl.Context:
    """One headless context per process, for tools and tests that do not bring one."""
    return create_headless()


def attach_current() -> moderngl.Context:
    """A moderngl context over the GL context current on this thread (the user's own
    window, e.g. glfw's); it needs OpenGL 3.3 core."""
    try:
        return moderngl.create_context(require=330)
    except Exception as exc:  # moderngl raises plain Exception when no context is current
        raise UserError(f"no usable OpenGL 3.3 context is current ({exc})") from None
