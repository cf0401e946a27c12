from __future__ import annotations

from typing import ClassVar

from shadergen.modules import LightModule
from shadergen.params import Param

from ._geometry import INF


class Ambient(LightModule):
    """A constant colour added once; no occlusion (course 4.2)."""

    name = "ambient"
    title = "Ambient"
    summary = "constant colour x Ka, added once (indirect light, no occlusion)"
    ambient: ClassVar[bool] = True
    function = "ambientLight"
    params = (
        Param("color", "vec3", (0.2, 0.2, 0.2), 0.0, INF, "ambient light colour (linear RGB)"),
    )
