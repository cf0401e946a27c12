"""Fixtures of the runtime tests: one headless GL context, one Xvfb display."""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator

import moderngl
import pytest


@pytest.fixture(scope="session")
def ctx() -> moderngl.Context:
    """The process's headless context (Mesa llvmpipe through EGL), shared by every test."""
    from shadergen.runtime.context import shared_headless

    return shared_headless()


@pytest.fixture(scope="session")
def xvfb_display() -> Iterator[str]:
    """A private X display served by Xvfb, started here and stopped at the end."""
    binary = shutil.which("Xvfb")
    if binary is None:
        pytest.skip("Xvfb is not installed (Debian/Ubuntu: apt-get install xvfb); "
                    "scripts/test.sh installs it")
    read_fd, write_fd = os.pipe()
    # -displayfd: Xvfb picks a free display number and writes it once it is ready
    proc = subprocess.Popen([binary, "-displayfd", str(write_fd), "-screen", "0", "640x480x24",
                             "-nolisten", "tcp"], pass_fds=(write_fd,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        number = pipe.readline().strip()
    if not number:
        proc.kill()
        proc.wait()
        pytest.fail("Xvfb started but reported no display number")
    try:
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)
