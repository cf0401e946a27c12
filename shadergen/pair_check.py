"""Checking a module inside a composed pair, after its snippets passed on their own.

A snippet compiled with an empty ``main`` can still fail once composed: a function
that takes fewer arguments than the declaration's parameters pass, a helper whose
name the composer also writes. Registration composes one pair that uses the module,
with built-in partners, and has glslang validate both stages.
"""

from __future__ import annotations

from .compose import compose
from .errors import UserError
from .glslang import validate_sources
from .material import material
from .modules import BrdfModule, LightModule, Module
from .registry import DEFAULT_REGISTRY


def check_composed(module: type[Module]) -> None:
    """Raise UserError naming the module and glslang's first error in a pair that uses
    it: under one light of its own kind (a light), under one directional light (a BRDF
    or quantizer), in the default target."""
    registry = DEFAULT_REGISTRY.copy()
    registry.register(module, check_glsl=False)
    try:
        if issubclass(module, LightModule):
            mat = material("lambert", "blinn_phong", registry=registry)
            lights = {module.name: 1}
        elif issubclass(module, BrdfModule):
            pair_of = (module.name, None) if module.role == "diffuse" else ("lambert", module.name)
            mat = material(*pair_of, registry=registry)
            lights = {"directional": 1}
        else:
            mat = material("lambert", "phong", toon=module.name, registry=registry)
            lights = {"directional": 1}
        pair = compose(mat, lights, registry=registry)
    except UserError as exc:
        raise UserError(f"module {module.name}: composing a pair with it: {exc}") from None
    results = validate_sources([(f"{pair.name}.vert", pair.vertex),
                                (f"{pair.name}.frag", pair.fragment)])
    for result in results:
        if not result.ok:
            errors = [ln.strip() for ln in result.messages.splitlines()
                      if ln.strip().startswith("ERROR:") and "compilation terminated" not in ln
                      and "compilation errors" not in ln]
            first = errors[0] if errors else result.messages.strip().splitlines()[0]
            raise UserError(f"module {module.name}: its snippets compile alone, but the pair "
                            f"{pair.name} does not: {first}")
