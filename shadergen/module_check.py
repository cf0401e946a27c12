"""What registration checks in a module's GLSL, above the registry and the composer.

The registry (registry.py) knows declarations only; a module's GLSL is checked by
services that compile it (snippet_check.py: each snippet alone, with glslang) and
compose with it (pair_check.py: one pair that uses the module). This module joins the
two and installs them as the registry's GLSL check, so that ``Registry.register``,
``shadergen.register`` and ``load_modules`` run them without the registry importing
the layers above it. The package's ``__init__`` imports this module.
"""

from __future__ import annotations

from .modules import Module
from .pair_check import check_composed, check_definitions
from .registry import install_glsl_check
from .snippet_check import check_module


def check_glsl(module: type[Module]) -> None:
    """The module's snippets compiled alone, no function another module or the library
    defines too, then one pair composed with it."""
    check_module(module)
    check_definitions(module)
    check_composed(module)


install_glsl_check(check_glsl)
