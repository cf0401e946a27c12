"""The output stage at run time (docs/output.md): the exposure uniform written, the
background cleared to what the stage makes of it, and the 8-bit read-back.

A forward pair with a stage, or the deferred copy with one, declares ``uExposure``;
writing it is all a change of exposure costs (no program is compiled). The
background is no pair's output, so it is cleared to the stage's float64 value of the
background colour (``Output.apply``), the value a surface of that radiance would get.
"""

from __future__ import annotations

from typing import Any

import moderngl
import numpy as np

from ..output import EXPOSURE_UNIFORM, Output, template_stage

__all__ = ["display_background", "output_stage", "write_exposure"]

#: the template's stage (shadergen.output.template_stage)
output_stage = template_stage


def write_exposure(prog: moderngl.Program, output: Output | None) -> None:
    """``uExposure`` of ``prog``, where it has one (a pair without a stage has none)."""
    if output is not None and EXPOSURE_UNIFORM in prog:
        prog[EXPOSURE_UNIFORM].write(np.float32(output.exposure).tobytes())


def display_background(scene: Any) -> tuple[float, float, float]:
    """The colour a frame of ``scene`` clears to: its background through its stage."""
    output = getattr(scene, "output", None)
    if output is None:
        return tuple(scene.background)
    r, g, b = (float(x) for x in output.apply(np.asarray(scene.background)))
    return (r, g, b)
