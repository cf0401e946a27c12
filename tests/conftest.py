from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator

import pytest


@pytest.fixture(scope="session")
def gl():
    """One headless GL context (Mesa llvmpipe through EGL) for the whole session."""
    from shadergen.runtime.context import shared_headless

    return shared_headless()


# Hypothesis: one seeded profile, so a failure found in CI reproduces here as is.
from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile("ci", derandomize=True, max_examples=200, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow], print_blob=True)
settings.load_profile("ci")


class ComposedMatrix:
    """The variant matrix (shadergen.matrix), composed once per session and shared by
    the tests that read it: the GL link checks, the manifest schema check. Each list
    holds the pairs that compose; the specs refused as unlit are counted apart."""

    def __init__(self) -> None:
        self._lists: dict[tuple[str, str], tuple[list, int]] = {}

    def _compose(self, kind: str, target: str) -> tuple[list, int]:
        from shadergen.compose import compose
        from shadergen.errors import UserError
        from shadergen.matrix import loop_specs, mediump_specs, specs

        source = {"highp": lambda: specs(targets=[target]),
                  "mediump": lambda: mediump_specs(targets=[target]),
                  "loops": lambda: loop_specs(targets=[target])}[kind]
        pairs, refused = [], 0
        for spec in source():
            try:
                pairs.append(compose(spec.material, dict(spec.lights), spec.target,
                                     spec.precision, light_loops=spec.light_loops,
                                     allow_over_limits=True))
            except UserError:
                refused += 1
        return pairs, refused

    def pairs(self, target: str, kind: str = "highp") -> list:
        key = (kind, target)
        if key not in self._lists:
            self._lists[key] = self._compose(kind, target)
        return self._lists[key][0]

    def refused(self, target: str, kind: str = "highp") -> int:
        self.pairs(target, kind)
        return self._lists[(kind, target)][1]


@pytest.fixture(scope="session")
def composed_matrix() -> ComposedMatrix:
    return ComposedMatrix()


@pytest.fixture(autouse=True)
def _default_registry_restored():
    """A test that loads user modules into the default registry (the CLI's --module, a
    scene's modules = [...], run in-process) leaves it as it found it."""
    from shadergen.registry import DEFAULT_REGISTRY as r

    tables = [dict(t) for t in (r.lights, r.forms, r.diffuse, r.specular, r.quantizers)]
    yield
    for table, saved in zip((r.lights, r.forms, r.diffuse, r.specular, r.quantizers), tables):
        if table != saved:
            table.clear()
            table.update(saved)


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


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Under pytest-xdist (``--dist loadgroup``), the tests that read one target's composed
    matrix (the leave-out and manifest checks) run in one worker, which composes it once;
    the targets spread over the workers."""
    for item in items:
        target = getattr(item, "callspec", None) and item.callspec.params.get("target")
        if "composed_matrix" in getattr(item, "fixturenames", ()) and target:
            item.add_marker(pytest.mark.xdist_group(f"matrix-{target}"))
