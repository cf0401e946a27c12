from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def gl():
    """One headless GL context (Mesa llvmpipe through EGL) for the whole session."""
    from shadergen.runtime.context import shared_headless

    return shared_headless()
