"""An interactive glfw window over a scene: orbit and zoom, live BRDF edits.

Mouse: drag with the left button to orbit around the camera's look-at point,
scroll to zoom. Keys: Tab / Shift+Tab select the next / previous object, B /
Shift+B cycle its BRDF, Left / Right pick a parameter, Up / Down change it (a
uniform write: no recompilation), R resets the camera, F5 reloads the scene
file, D switches between forward and deferred shading, G between the precise and
compact G-buffers, Esc or Q quits. The title shows the selection, the pipeline and
the frame time.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from ..errors import UserError
from ..output import Output
from ..scene_checks import MAX_DEPTH_RANGE
from ..scene_file import Camera, SceneDescription
from .assemble import build_scene
from .context import attach_current, captured_stderr, check_gl_limits, driver_said
from .controls import Controls


HELP = ("drag: orbit   scroll: zoom   Tab: next object   B: cycle BRDF   "
        "Left/Right: pick parameter   Up/Down: change it   R: reset view   F5: reload   "
        "D: forward/deferred   G: G-buffer precise/compact   Esc/Q: quit")


class Orbit:
    """The camera on a sphere around its look-at point: yaw, pitch, distance."""

    def __init__(self, camera: Camera) -> None:
        self.home = camera
        self.reset()

    def reset(self) -> None:
        offset = np.subtract(self.home.position, self.home.look_at)
        self.distance = float(np.linalg.norm(offset))
        self.yaw = math.atan2(offset[0], offset[2])
        self.pitch = math.asin(max(-1.0, min(1.0, offset[1] / self.distance)))

    def rotate(self, dx: float, dy: float) -> None:
        self.yaw -= dx * 0.01
        limit = math.radians(89.0)  # short of the pole, where "up" is undefined
        self.pitch = max(-limit, min(limit, self.pitch + dy * 0.01))

    def zoom(self, steps: float) -> None:
        # nearest: past the near plane, and far enough from a look-at point at 1e20 that
        # the camera is not taken for at it (Camera's check, 1e-12 of the coordinates)
        scale = float(np.abs([*self.home.look_at]).max())
        near = max(self.home.near * 1.5, 1e-11 * scale)
        # far follows the distance (camera()); it stops where the depth buffer still resolves
        # the look-at point, and the distance long before float64 overflows
        home = float(np.linalg.norm(np.subtract(self.home.position, self.home.look_at)))
        farthest = max(self.home.near * MAX_DEPTH_RANGE / 4.0, home)
        if not math.isfinite(steps):
            return
        factor = 0.9 ** max(-100.0, min(100.0, steps))  # one event: at most 100 wheel steps
        self.distance = min(max(near, self.distance * factor), farthest)

    def camera(self) -> Camera:
        cp = math.cos(self.pitch)
        offset = self.distance * np.array([cp * math.sin(self.yaw), math.sin(self.pitch),
                                           cp * math.cos(self.yaw)])
        x, y, z = (float(v) for v in np.add(self.home.look_at, offset))
        far = max(self.home.far, min(self.distance * 4.0, self.home.near * MAX_DEPTH_RANGE))
        return replace(self.home, position=(x, y, z), up=(0.0, 1.0, 0.0), far=far)


def _glfw() -> Any:
    import glfw

    # while the window is made, errors raise GLFWError from the call that failed (the
    # message says why), instead of a warning on stderr; afterwards they are warnings
    glfw.ERROR_REPORTING = "raise"
    return glfw


def _glfw_message(exc: BaseException) -> str:
    """``(65550) b'X11: The DISPLAY environment variable is missing'`` -> the text."""
    text = str(exc)
    if "b'" in text:
        text = text.split("b'", 1)[1].rstrip("'")
    return text


class Viewer:
    def __init__(self, description: SceneDescription, size: tuple[int, int],
                 samples: int = 4, gamma: bool = False,
                 loader: Callable[[], SceneDescription] | None = None,
                 pipeline: str = "forward", gbuffer: str = "precise",
                 output: Output | None = None) -> None:
        # gamma, the older spelling: the sRGB encoding in the shader, as `render --gamma`
        # (the window is never sRGB-capable: the stage encodes, GL must not again)
        if gamma and output is None:
            output = Output(encoding="srgb")
        #: the output stage (docs/output.md), kept across reloads
        self.output = output
        #: reads the scene file again (F5); None for the showcase
        self.loader = loader
        glfw = _glfw()
        self.window = None
        failure: BaseException | None = None
        with captured_stderr() as said:  # Xlib and the GL driver write to fd 2 directly
            try:
                ok = glfw.init()
            except glfw.GLFWError as exc:
                ok, failure = False, exc
        if not ok:
            reason = f" ({_glfw_message(failure)}{driver_said(said)})" if failure else ""
            raise UserError("cannot open a window: no display (set DISPLAY, or run under "
                            f"xvfb-run); `shadergen render` needs none{reason}")
        self.glfw = glfw
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        glfw.window_hint(glfw.SAMPLES, samples)
        glfw.window_hint(glfw.SRGB_CAPABLE, False)
        self.name = description.name
        with captured_stderr() as said:
            try:
                self.window = glfw.create_window(size[0], size[1],
                                                 f"shadergen view: {self.name}", None, None)
                if self.window:
                    glfw.make_context_current(self.window)
                    glfw.swap_interval(0)
            except glfw.GLFWError as exc:
                failure = exc
        if not self.window or failure is not None:
            if self.window:
                glfw.destroy_window(self.window)
            glfw.terminate()
            reason = _glfw_message(failure) if failure else "no window"
            raise UserError(f"cannot open an OpenGL 3.3 core window of {size[0]}x{size[1]} "
                            f"with --samples {samples} on this display ({reason}"
                            f"{driver_said(said)})")
        glfw.ERROR_REPORTING = "warn"
        try:
            self.ctx = attach_current()
            check_gl_limits(self.ctx, size, samples)
        except UserError:
            glfw.destroy_window(self.window)
            glfw.terminate()
            raise
        self.scene = build_scene(self.ctx, description, pipeline=pipeline, gbuffer=gbuffer,
                                 output=output)
        self.controls = Controls(self.scene)
        self.orbit = Orbit(description.camera)
        self._drag: tuple[float, float] | None = None
        self._frame_ms = 0.0
        glfw.set_key_callback(self.window, self._on_key)
        glfw.set_mouse_button_callback(self.window, self._on_button)
        glfw.set_cursor_pos_callback(self.window, self._on_cursor)
        glfw.set_scroll_callback(self.window, self._on_scroll)

    # -- input --------------------------------------------------------------------------

    def _on_key(self, window: Any, key: int, scancode: int, action: int, mods: int) -> None:
        g = self.glfw
        if action not in (g.PRESS, g.REPEAT):
            return
        back = -1 if mods & g.MOD_SHIFT else 1
        if key in (g.KEY_ESCAPE, g.KEY_Q):
            g.set_window_should_close(window, True)
        elif key == g.KEY_TAB:
            self.controls.next_object(back)
        elif key == g.KEY_B:
            self.controls.cycle_brdf(back)
        elif key in (g.KEY_LEFT, g.KEY_RIGHT):
            self.controls.select_param(1 if key == g.KEY_RIGHT else -1)
        elif key in (g.KEY_UP, g.KEY_DOWN):
            self.controls.adjust(1 if key == g.KEY_UP else -1)
        elif key == g.KEY_R:
            self.orbit.reset()
        elif key == g.KEY_F5:
            self.reload()
        elif key == g.KEY_D:
            self.switch_pipeline()
        elif key == g.KEY_G:
            self.switch_gbuffer()

    def switch_pipeline(self) -> None:
        """Forward <-> deferred: the same scene, its programs compiled on first use."""
        self.scene.pipeline = "deferred" if self.scene.pipeline == "forward" else "forward"

    def switch_gbuffer(self) -> None:
        """The deferred G-buffer's format: precise <-> compact."""
        d = self.scene.deferred
        d.gbuffer = "compact" if d.gbuffer == "precise" else "precise"

    def _on_button(self, window: Any, button: int, action: int, mods: int) -> None:
        if button == self.glfw.MOUSE_BUTTON_LEFT:
            self._drag = self.glfw.get_cursor_pos(window) if action == self.glfw.PRESS else None

    def _on_cursor(self, window: Any, x: float, y: float) -> None:
        if self._drag is not None:
            self.orbit.rotate(x - self._drag[0], y - self._drag[1])
            self._drag = (x, y)

    def _on_scroll(self, window: Any, dx: float, dy: float) -> None:
        self.orbit.zoom(dy)

    def reload(self) -> bool:
        """Read the scene file again and draw it instead, freeing the old scene's GPU
        objects. A file that no longer reads keeps the old scene and says why."""
        if self.loader is None:
            return False
        try:
            description = self.loader()
            scene = build_scene(self.ctx, description, pipeline=self.scene.pipeline,
                                gbuffer=self.scene.deferred.gbuffer, output=self.output)
        except UserError as exc:
            print(f"shadergen view: reload: {exc}", file=sys.stderr)
            return False
        self.scene.release()
        self.scene = scene
        self.controls = Controls(scene)
        self.name = description.name
        return True

    # -- frames -------------------------------------------------------------------------

    def frame(self) -> None:
        """Draw one frame into the window's back buffer."""
        start = time.perf_counter()
        w, h = self.glfw.get_framebuffer_size(self.window)
        if w <= 0 or h <= 0:  # a minimised window: nothing to draw into (aspect 0)
            return
        self.ctx.screen.use()
        self.ctx.viewport = (0, 0, w, h)
        self.scene.camera = self.orbit.camera()
        self.scene.draw(w / h)
        self.ctx.finish()
        ms = (time.perf_counter() - start) * 1000.0
        # a running average: the title stays readable while frames vary
        self._frame_ms = ms if self._frame_ms == 0.0 else 0.9 * self._frame_ms + 0.1 * ms
        pipeline = self.scene.pipeline + (f" ({self.scene.deferred.gbuffer})"
                                          if self.scene.pipeline == "deferred" else "")
        self.glfw.set_window_title(
            self.window, f"shadergen view: {self.name} | {self.controls.status()} | "
            f"{pipeline} | {self._frame_ms:.1f} ms/frame, {self.scene.compilations} programs")

    def read_framebuffer(self) -> np.ndarray:
        """The back buffer just drawn, 8-bit RGB, (height, width, 3), top row first."""
        w, h = self.glfw.get_framebuffer_size(self.window)
        data = self.ctx.screen.read(viewport=(0, 0, w, h), components=3)
        return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 3)[::-1].copy()

    def run(self, frames: int | None = None) -> np.ndarray | None:
        """Until the window closes, or for ``frames`` frames; returns the last frame
        read back when ``frames`` is given."""
        g = self.glfw
        last = None
        count = 0
        while not g.window_should_close(self.window):
            self.frame()
            count += 1
            if frames is not None and count >= frames:
                last = self.read_framebuffer()
                g.swap_buffers(self.window)
                break
            g.swap_buffers(self.window)
            g.poll_events()
        return last

    def close(self) -> None:
        self.scene.release()
        self.glfw.destroy_window(self.window)
        self.glfw.terminate()
