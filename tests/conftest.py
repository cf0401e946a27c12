from __future__ import annotations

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
