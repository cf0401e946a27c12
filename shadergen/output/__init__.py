"""The output stage: exposure, tone mapping and encoding, the last thing a pair for the
screen does (docs/output.md).

``Output(tone_map, encoding, exposure)`` is the chosen stage. Its tone map and
encoding are part of a pair's key (``Output.form``); its exposure is the uniform
``uExposure`` (changing it compiles nothing). A pair that writes into a float target
for a later pass (the deferred G-buffer and lighting passes, the accuracy probe)
carries no stage: ``output=None`` everywhere, which is also the default, so that a
pair nobody asked to encode writes linear unclamped radiance as it always did.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError, show, unknown_name
from ..glsl import library_for
from ..templating import read_snippet
from .stages import DITHERS, ENCODINGS, TONE_MAPS, Dither, Encoding, StageModule, ToneMap, \
    srgb_exact

__all__ = ["DITHERS", "Dither", "ENCODINGS", "EXPOSURE_UNIFORM", "Encoding", "MAX_EXPOSURE",
           "Output", "StageModule", "TONE_MAPS", "ToneMap", "check_output", "ev100_exposure",
           "output_from_table", "srgb_exact"]

#: the uniform a pair with a stage declares; a runtime writes the exposure there
EXPOSURE_UNIFORM = "uExposure"
#: the largest exposure taken: 2^16 (16 stops up); above it fp16's 65504 is one unit
MAX_EXPOSURE = 65536.0

#: a pair's form of the stage in its key: (tone map, encoding, dither)
Form = tuple[str, str, str]


def ev100_exposure(ev100: float) -> float:
    """The exposure of a camera at EV100 (Lagarde and de Rousiers 2014, the
    saturation-based sensitivity): 1 / (1.2 * 2^EV100). EV100 = 0 is 1 / 1.2; each EV
    up halves it."""
    return 1.0 / (1.2 * 2.0 ** ev100)


@dataclass(frozen=True)
class Output:
    """The chosen output stage. ``exposure`` scales the linear radiance first (the
    camera's: 1 shows the shading values as they are); ``dither`` ends it, after the
    encoding (none, or bayer: ordered dithering before the 8-bit write)."""

    tone_map: str = "none"
    encoding: str = "linear"
    exposure: float = 1.0
    dither: str = "none"

    def __post_init__(self) -> None:
        if not isinstance(self.tone_map, str) or self.tone_map not in TONE_MAPS:
            raise unknown_name("tone map", self.tone_map, TONE_MAPS)
        if not isinstance(self.encoding, str) or self.encoding not in ENCODINGS:
            raise unknown_name("encoding", self.encoding, ENCODINGS)
        if not isinstance(self.dither, str) or self.dither not in DITHERS:
            raise unknown_name("dither", self.dither, DITHERS)
        object.__setattr__(self, "exposure", check_exposure(self.exposure))

    @property
    def form(self) -> Form:
        """What the key holds: the exposure is a uniform, not a form."""
        return (self.tone_map, self.encoding, self.dither)

    @classmethod
    def of_form(cls, form: Form, exposure: float = 1.0) -> Output:
        tone_map, encoding, dither = form
        return cls(tone_map, encoding, exposure, dither)

    @property
    def modules(self) -> tuple[type[StageModule], type[StageModule], type[StageModule]]:
        return TONE_MAPS[self.tone_map], ENCODINGS[self.encoding], DITHERS[self.dither]

    def apply(self, linear: np.ndarray | tuple[float, ...]) -> np.ndarray:
        """The stage in float64 (its modules' references): what the pair writes for
        ``linear`` (..., 3), before any dither (a pixel's offset, Dither.reference). The
        background, which no pair draws, is cleared to this: a flat colour has no bands."""
        tone, encoding, _ = self.modules
        x = np.minimum(np.asarray(linear, dtype=np.float64) * self.exposure, 3.4e38)
        return encoding.reference(tone.reference(x))

    def describe(self) -> str:
        dither = f", dither {DITHERS[self.dither].title}" if self.dither != "none" else ""
        return (f"exposure {self.exposure:g}, tone map {TONE_MAPS[self.tone_map].title}, "
                f"encoding {ENCODINGS[self.encoding].title}{dither}")


def check_exposure(value: object, where: str = "exposure") -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.number)):
        raise UserError(f"{where} = {show(value)} must be a number (a linear scale, 1: as "
                        "shaded)")
    x = float(value)
    if not (math.isfinite(x) and 0.0 < x <= MAX_EXPOSURE):
        raise UserError(f"{where} = {show(value)} must be above 0 and at most "
                        f"{MAX_EXPOSURE:g} (a linear scale; 0 would make every pixel black)")
    return x


def check_output(output: object, where: str = "output") -> Output | None:
    """An API argument: an Output, or None (no stage: linear unclamped radiance)."""
    if output is None or isinstance(output, Output):
        return output
    raise UserError(f"{where} = {show(output)} must be Output(tone_map, encoding, exposure) "
                    f"or None, not a {type(output).__name__}")


#: the keys of a scene file's [output] table
OUTPUT_KEYS = ("exposure", "ev100", "tone_map", "encoding", "dither")


def output_from_table(table: object, where: str = "[output]") -> Output:
    """A scene file's ``[output]``: exposure (or ev100), tone_map, encoding, dither."""
    if not isinstance(table, Mapping):
        raise UserError(f"{where} must be a table (exposure, tone_map, encoding), not "
                        f"{show(table)}")
    for key in table:
        if key not in OUTPUT_KEYS:
            raise unknown_name("key", key, OUTPUT_KEYS, where)
    if "exposure" in table and "ev100" in table:
        raise UserError(f"{where}: give exposure or ev100, not both")
    exposure: Any = table.get("exposure", 1.0)
    if "ev100" in table:
        ev = table["ev100"]
        if isinstance(ev, bool) or not isinstance(ev, (int, float)) or not -30 <= ev <= 30:
            raise UserError(f"{where}: ev100 = {show(ev)} must be a number from -30 to 30")
        exposure = ev100_exposure(float(ev))
    for key in ("tone_map", "encoding", "dither"):
        if key in table and not isinstance(table[key], str):
            raise UserError(f"{where}: {key} = {show(table[key])} must be a name")
    try:
        return Output(table.get("tone_map", "none"), table.get("encoding", "linear"),
                      exposure, table.get("dither", "none"))
    except UserError as exc:
        raise UserError(f"{where}: {exc}") from None


def snippet_paths(form: Form) -> list[Path]:
    """The stage's files, tone map first, then the encoding's and the dither's (the
    linear encoding and no dither have none)."""
    return [p for m in Output.of_form(form).modules if (p := m.path()) is not None]


def template_stage(form: Form | None) -> dict[str, Any] | None:
    """What a template spells of the stage ``form`` (None: no stage): the exposure
    uniform, the functions innermost first, the snippets (title, file, source), their
    sources (the library names them too), the constants they name and a title."""
    if form is None:
        return None
    modules = [m for m in Output.of_form(form).modules if m.function]
    paths = snippet_paths(form)
    sources = [read_snippet(path) for path in paths]
    tone, encoding, dither = Output.of_form(form).modules
    title = f"{tone.title}, {encoding.title}" + (
        f", {dither.title}" if dither.function else "")
    return {"exposure": EXPOSURE_UNIFORM,
            "functions": [m.function for m in modules],
            "snippets": [(f"output stage: {m.title}", path.name, source)
                         for m, path, source in zip(modules, paths, sources)],
            "sources": sources, "constants": library_for(sources, "highp").constants,
            "title": title}


def manifest_section(form: Form | None) -> dict[str, Any]:
    """The manifest's ``output``: whether the pair ends in a stage, so that an engine
    knows whether to tone map and encode again (docs/output.md)."""
    if form is None:
        return {"stage": False, "writes": "linear RGB, not clamped (HDR): tone map and "
                "encode after (or render into a GL_SRGB8_ALPHA8 target)"}
    tone, encoding, dither = Output.of_form(form).modules
    writes = ("sRGB-encoded display values in [0, 1]: write into a UNORM8 target, not an "
              "sRGB one (it would encode twice)" if encoding.name != "linear" else
              "linear display values in [0, 1]: encode after (or render into a "
              "GL_SRGB8_ALPHA8 target)")
    return {"stage": True, "tone_map": tone.name, "encoding": encoding.name,
            "dither": dither.name, "exposure_uniform": EXPOSURE_UNIFORM, "writes": writes}
