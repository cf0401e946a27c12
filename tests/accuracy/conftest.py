from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def gl():
    """One headless GL context (Mesa llvmpipe through EGL) for the whole session."""
    from shadergen.runtime.context import shared_headless

    return shared_headless()


@pytest.fixture(scope="session")
def probes(gl):
    """Compiled probes, shared by every accuracy test (one compile per program)."""
    from shadergen.accuracy.probe import ProbeCache

    return ProbeCache(gl)


@pytest.fixture(scope="session")
def catalogue(probes):
    """The stiff catalogue's runner: references and tolerances made once per precision."""
    from shadergen.accuracy.check import Catalogue

    return Catalogue(probes)
