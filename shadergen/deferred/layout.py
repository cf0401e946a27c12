"""The G-buffer's layout: which values a scene's materials need, packed into attachments.

A value is stored only when some lighting pass of some material reads it (the
leave-out rule of forward pairs, applied to the G-buffer): Ks and the specular
parameters only with a specular term, Minnaert's m only for Minnaert, Ka only under
an ambient light, a material id only when the scene has more than one material
structure. Kd is sampled from its texture by the geometry pass, so texture
coordinates never reach the G-buffer. Values are packed into RGBA (or RG, R)
attachments, largest first; the normal is two numbers (octahedral map).

Two formats: ``precise`` (32-bit float channels, the camera-space position stored)
and ``compact`` (16-bit channels: half floats, the normal in 16-bit unorm, the
position rebuilt from the depth buffer).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import Any

from ..errors import UserError, unknown_name

FORMATS = ("precise", "compact")
#: colour attachments and draw buffers GL 3.3 guarantees (GL_MAX_DRAW_BUFFERS >= 8)
MAX_ATTACHMENTS = 8

#: GL name, moderngl dtype and bytes per channel of each channel kind, per format
_CHANNELS = {
    ("precise", "float"): ("32F", "f4", 4),
    ("precise", "normal"): ("32F", "f4", 4),
    ("compact", "float"): ("16F", "f2", 2),
    # unsigned: GL 3.3 renders to RG16 but not necessarily to RG16_SNORM
    ("compact", "normal"): ("16", "nu2", 2),
}
_PREFIX = {1: "R", 2: "RG", 4: "RGBA"}  # RGB is not colour-renderable in GL 3.3
#: the depth attachment moderngl makes (24-bit depth in a 32-bit word)
DEPTH_FORMAT, DEPTH_BYTES = "DEPTH_COMPONENT24", 4

#: what each component count reads as in GLSL
GLSL_TYPES = {1: "float", 2: "vec2", 3: "vec3", 4: "vec4"}


@dataclass(frozen=True)
class Field:
    """One value a material writes: ``name`` is the local the lighting pass declares."""

    name: str
    glsl_type: str  # "vec3", "float", "vec2" for the octahedral normal
    meaning: str
    channel: str = "float"  # or "normal"

    @property
    def size(self) -> int:
        return {"float": 1, "vec2": 2, "vec3": 3}[self.glsl_type]


@dataclass(frozen=True)
class Slot:
    """Where a field lies: attachment ``index``, components from ``offset``."""

    field: Field
    index: int
    offset: int

    @property
    def swizzle(self) -> str:
        return "xyzw"[self.offset:self.offset + self.field.size]


@dataclass(frozen=True)
class Attachment:
    index: int
    components: int  # 1, 2 or 4
    channel: str
    format: str  # "precise" or "compact"

    @property
    def gl_format(self) -> str:
        return _PREFIX[self.components] + _CHANNELS[(self.format, self.channel)][0]

    @property
    def dtype(self) -> str:
        return _CHANNELS[(self.format, self.channel)][1]

    @property
    def bytes(self) -> int:
        return self.components * _CHANNELS[(self.format, self.channel)][2]

    @property
    def sampler(self) -> str:
        return f"uGBuffer{self.index}"

    @property
    def output(self) -> str:
        return f"gBuffer{self.index}"


@dataclass(frozen=True)
class Layout:
    format: str
    attachments: tuple[Attachment, ...]
    slots: tuple[Slot, ...]
    #: material structures (by index, the material id) -> their parameter fields, in
    #: the order of the shared parameter slots ``param0``, ``param1``...
    params: tuple[tuple[Field, ...], ...]
    #: the lighting rebuilds the position from the depth buffer (compact, P needed)
    rebuilt: bool = False

    @property
    def stores_position(self) -> bool:
        return self.has("P")

    @property
    def material_id(self) -> bool:
        return self.has("materialId")

    def has(self, name: str) -> bool:
        return any(s.field.name == name for s in self.slots)

    def slot(self, name: str) -> Slot:
        return next(s for s in self.slots if s.field.name == name)

    @property
    def bytes_per_pixel(self) -> int:
        return sum(a.bytes for a in self.attachments) + DEPTH_BYTES

    @property
    def key(self) -> str:
        canonical = json.dumps(self.describe(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canonical.encode()).hexdigest()[:16]

    def contents(self, attachment: Attachment) -> list[Slot]:
        return sorted((s for s in self.slots if s.index == attachment.index),
                      key=lambda s: s.offset)

    def describe(self) -> dict[str, Any]:
        """The manifest's ``gbuffer``: attachments, what each component holds, bytes."""
        return {
            "format": self.format,
            "attachments": [
                {"index": a.index, "format": a.gl_format, "bytes": a.bytes,
                 "contents": [{"name": s.field.name, "type": s.field.glsl_type,
                               "components": s.swizzle, "meaning": s.field.meaning}
                              for s in self.contents(a)]}
                for a in self.attachments],
            "depth": {"format": DEPTH_FORMAT, "bytes": DEPTH_BYTES,
                      "meaning": "window depth" + ("; the position is rebuilt from it"
                                                   if self.rebuilt else "")},
            "material_parameters": [[f.name for f in fields] for fields in self.params],
            "bytes_per_pixel": self.bytes_per_pixel,
        }

    def summary(self) -> str:
        """One line per attachment, and the total (what the CLI prints)."""
        lines = [f"G-buffer ({self.format}), {self.bytes_per_pixel} bytes per pixel:"]
        for a in self.attachments:
            held = ", ".join(f"{s.field.name}.{s.swizzle}" for s in self.contents(a))
            lines.append(f"  {a.sampler} {a.gl_format} ({a.bytes} B): {held}")
        lines.append(f"  depth {DEPTH_FORMAT} ({DEPTH_BYTES} B)" +
                     (": the position is rebuilt from it" if self.rebuilt else ""))
        return "\n".join(lines)


def check_format(name: str) -> str:
    if name not in FORMATS:
        raise unknown_name("G-buffer format", name, FORMATS)
    return name


def pack(format: str, shared: list[Field], params: list[tuple[Field, ...]],
         rebuilt: bool = False) -> Layout:
    """``shared`` fields (one meaning for every material) and per-material parameter
    fields, which share slots: material ``i``'s ``j``-th parameter is in ``param j``
    (a pixel holds one material, whose id says how to read its slots)."""
    check_format(format)
    width = max((len(p) for p in params), default=0)
    fields = list(shared) + [Field(f"param{j}", "float",
                                   "material parameter " + " / ".join(
                                       p[j].name for p in params if len(p) > j))
                             for j in range(width)]
    # first fit, largest first; a normal in the compact format gets its own attachment
    bins: list[tuple[str, list[Field]]] = []
    for f in sorted(fields, key=lambda f: -f.size):
        channel = f.channel if format == "compact" else "float"
        for ch, content in bins:
            if ch == channel and sum(x.size for x in content) + f.size <= 4:
                content.append(f)
                break
        else:
            bins.append((channel, [f]))
    if len(bins) > MAX_ATTACHMENTS:
        raise UserError(f"the G-buffer would need {len(bins)} attachments, more than the "
                        f"{MAX_ATTACHMENTS} render targets GL 3.3 guarantees; draw these "
                        "materials with the forward pipeline")
    attachments, slots = [], []
    for i, (channel, content) in enumerate(bins):
        offset = 0
        for f in content:
            slots.append(Slot(f, i, offset))
            offset += f.size
        attachments.append(Attachment(i, 4 if offset == 3 else offset, channel, format))
    return Layout(format, tuple(attachments), tuple(slots), tuple(params), rebuilt)
