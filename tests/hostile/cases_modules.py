"""Hostile API cases of a newcomer's own module and the values it feeds (issue 23, "Your
own module, as a newcomer writes one")."""

from __future__ import annotations

import tempfile
from pathlib import Path

from .cases import ApiCase


def _renamed_module() -> object:
    """A module renamed to ``lambert`` in a folder that holds wrap.glsl: registering it
    looked for lambert.glsl without saying why."""
    import shadergen as s

    with tempfile.TemporaryDirectory(prefix=".shadergen-") as name:
        folder = Path(name)
        (folder / "wrap.glsl").write_text("float wrapDiffuse(vec3 N, vec3 L) { return 1.0; }\n")
        module = type("Wrap", (s.BrdfModule,), {
            "snippet_dir": folder, "name": "lambert", "title": "Wrap", "role": "diffuse",
            "function": "wrapDiffuse", "needs": frozenset({s.Need.N, s.Need.L})})
        return s.Registry().register(module)


def _far_light_through_a_scaling_view() -> object:
    import numpy as np

    import shadergen as s

    view = np.diag([1e10, 1e10, 1e10, 1.0])
    lights = s.LightSet((s.light("ambient"), s.light("positional", position=(3e29, 0, 0))))
    return lights.uniform_values(view)


def _api() -> list[ApiCase]:
    import numpy as np

    import shadergen as s

    return [
        ApiCase("LightSet.uniform_values(view) past float32",
                _far_light_through_a_scaling_view,
                "LightSet.lights[1] (positional): position = [3e+29, 0, 0] moved into camera "
                "space by uniform_values(view) is [3e+39, 0, 0], past float32's largest"),
        ApiCase("Light.uniform_values(view) past float32",
                lambda: s.light("spot", position=(0, 0, -3e38)).uniform_values(
                    np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -1e38], [0, 0, 0, 1.0]])),
                "light 'spot': position = [0, 0, -3e+38] moved into camera space"),
        ApiCase("a module renamed to lambert beside wrap.glsl", _renamed_module,
                "no snippet file lambert.glsl in"),
        ApiCase("... and it says why and what to declare", _renamed_module,
                "(a snippet is named after the module's name = 'lambert', or its stem, not "
                "after the Python file; wrap.glsl is there: declare stem = 'wrap')"),
    ]


API_CASES: list[ApiCase] = _api()
