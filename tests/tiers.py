"""The tiers' parametrisations (the ``full`` marker, pyproject.toml; scripts/test.sh).

The fast tier checks each concern once on the default target; the full tier walks every
target. A test parametrised over targets takes ``targets()`` and so says which of its cases
are exhaustive, instead of a list of files kept somewhere else.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import pytest

from shadergen.targets import DEFAULT_TARGET, TARGETS

FULL = pytest.mark.full


def full(*values: Any) -> Any:
    """One parametrisation case in the full tier only."""
    return pytest.param(*values, marks=FULL)


def fast_first(cases: Iterable[Any], fast: Any) -> list[Any]:
    """``cases`` with every one but ``fast`` in the full tier (``fast`` stays unmarked)."""
    return [case if case == fast else full(*(case if isinstance(case, tuple) else (case,)))
            for case in cases]


def targets() -> list[Any]:
    """Every target, sorted; all but the default target (the CLI's) are in the full tier."""
    return fast_first(sorted(TARGETS), DEFAULT_TARGET)
