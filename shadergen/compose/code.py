"""The fragment shader's code as data: the expressions, snippets, terms, lights and blocks
that :mod:`.fragment` builds from a plan and ``templates/fragment.glsl.j2`` spells, and the
layout of the long lines the template writes (:func:`wrap`).

Nothing here writes GLSL syntax but :func:`wrap`, which only moves line breaks: calls are
:class:`Expr` trees of names.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from ..glsl import Library


@dataclass(frozen=True)
class Expr:
    """A name (``index``: ``name[index]``) or, with ``args``, a call ``name(args...)``."""

    name: str
    args: tuple[Expr, ...] | None = None
    index: int | str | None = None

    def substitute(self, name: str, by: Expr) -> Expr:
        if self.args is None:
            return by if self.name == name and self.index is None else self
        return replace(self, args=tuple(a.substitute(name, by) for a in self.args))

    def names(self) -> set[str]:
        """Every name the expression reads (functions called included)."""
        return {self.name}.union(*(a.names() for a in self.args or ()))


def ref(name: str, index: int | str | None = None) -> Expr:
    return Expr(name, None, index)


def call(function: str, *args: Expr) -> Expr:
    return Expr(function, tuple(args))


@dataclass(frozen=True)
class Snippet:
    title: str
    origin: str
    source: str


@dataclass(frozen=True)
class Term:
    """``colour * value`` in the sum the BRDF returns (``value`` alone without a colour:
    a term that returns its own, BrdfModule.returns)."""

    colour: Expr | None
    value: Expr
    what: str  # "Lambert diffuse"


@dataclass(frozen=True)
class Brdf:
    terms: tuple[Term, ...]
    half_vector: bool
    #: shade()'s parameters as (GLSL type, name); empty when the BRDF is inlined
    params: tuple[tuple[str, str], ...] = ()
    title: str = ""


@dataclass(frozen=True)
class Light:
    """One evaluation of a light in main (a loop body evaluates it for every index)."""

    to_light: Expr | None  # None: L is a uniform, used as it is
    L: Expr  # what stands for L in the BRDF: ``L`` or that uniform
    radiance: Expr
    shade: Expr | None  # the call of shade(), or None when the BRDF is inlined
    #: the BRDF written in place, with L standing for what it is (inlined only)
    terms: tuple[Term, ...] = ()
    half: bool = False  # the terms read H
    samples: int = 0  # > 0: a loop over k sums this many evaluations
    #: ``vec3 L = ...`` (True) or ``L = ...``, the name declared before; the same for H
    declares_L: bool = True
    declares_H: bool = True
    #: how the value reaches the colour: "declare" (``vec3 color = ...``), "add"
    #: (``color += ...``) or "output" (the pair's one contribution, straight out)
    into: str = "add"
    #: a sum over samples: ``vec3 color = vec3(0.0);`` first, where none is declared yet
    declares_color: bool = False


@dataclass(frozen=True)
class Block:
    title: str
    ambient: tuple[Expr, ...] = ()  # radiances added once, times Ka
    loop: int = 0  # a for loop over this many lights
    step: int = 1  # lights per pass of the loop: ``lights`` are i, i + 1, ...
    lights: tuple[Light, ...] = ()
    into: str = "add"  # how the ambient sum reaches the colour (as Light.into)
    declares_color: bool = False  # a loop: ``vec3 color = vec3(0.0);`` before it
    #: what a coloured term reflects of the ambient sum per unit (BrdfModule.
    #: ambient_function): ``Ka + sum * response``, Ka its emission (added in the first
    #: ambient block alone); None: the course's ``Ka * sum``
    response: Expr | None = None
    emits: bool = False
    #: an occlusion map's ``occlusion`` (main's local) scales the ambient sum's term
    occluded: bool = False


@dataclass(frozen=True)
class View:
    type: str
    var: str
    value: Expr
    what: str


@dataclass(frozen=True)
class Fragment:
    library: Library
    snippets: tuple[Snippet, ...]
    brdf: Brdf | None
    views: tuple[View, ...]  # computed in main before the lights (light loops only)
    blocks: tuple[Block, ...]
    #: where main's ``vec3 Kd`` comes from: "texture", "vertex", "texture_vertex", or None
    #: (uKd or no Kd)
    kd: str | None
    #: main ends by writing ``color`` out (False: the one contribution was written out)
    writes_color: bool = True
    #: the material's maps main reads (shadergen/maps.py), with the uniforms that the
    #: metallic-roughness map turns into main's locals (uniform, local)
    maps: tuple[str, ...] = ()
    map_locals: tuple[tuple[str, str], ...] = ()
    #: the material's alpha mode (material.ALPHA_MODES), and whether alpha is read from
    #: Kd's texture too
    alpha: str = "opaque"
    alpha_texture: bool = False
    #: the normal map's frame is the mesh's (tangents, bitangents), not the derivatives'
    tangent_frame: bool = False
    #: the varying each map reads its texcoords from, by map name (vTexcoord, vTexcoord1)
    map_texcoords: tuple[tuple[str, str], ...] = ()

    def uv(self, name: str) -> str:
        """The texcoord varying map ``name`` reads."""
        return dict(self.map_texcoords).get(name, "vTexcoord")

    @staticmethod
    def wrap(line: str) -> str:
        """``line`` broken where it is longer than :data:`WIDTH` (:func:`wrap`)."""
        return wrap(line)


#: the longest line main and shade() are written in before :func:`wrap` breaks it
WIDTH = 100
_BREAKS = re.compile(r", | \* | \+ ")
_RANK = {" + ": 0, " * ": 1, ", ": 2}


def wrap(line: str, width: int = WIDTH) -> str:
    """``line`` (one statement or signature, with its indent) broken into lines of at most
    ``width`` characters where it can be: before a ``+``, before a ``*`` or after a comma,
    at the shallowest parenthesis depth that fits (the lowest precedence first), never
    inside an array index nor leaving a stub; a continuation is indented 8 more than the
    line, and 4 more per parenthesis it is inside (indents stay steps of 4). A line with a
    ``//`` comment is left whole. Layout only: the tokens stay."""
    if len(line) <= width or "//" in line:
        return line
    indent = len(line) - len(line.lstrip())
    depth, index = 0, 0
    where = []  # per character: parenthesis depth, inside an array index
    for ch in line:
        where.append((depth, index > 0))
        depth += (ch == "(") - (ch == ")")
        index += (ch == "[") - (ch == "]")
    rows, start, lead = [], 0, 0  # the row being laid out starts at line[start], at column lead
    while lead + len(line) - start > width:
        cuts = []
        for m in _BREAKS.finditer(line, start):
            end = m.start() + (m.group() == ", ")
            level, inside = where[m.start()]
            # neither row a stub: 8 characters on the row, 16 left after it
            if (not inside and start + 8 < m.start() < len(line) - 16
                    and lead + end - start <= width):
                cuts.append((level, _RANK[m.group()], -m.start(), m))
        if not cuts:
            break
        level, _, _, m = min(cuts)
        end = m.start() + (m.group() == ", ")
        rows.append(" " * lead + line[start:end] if rows else line[:end])
        start = m.end() if m.group() == ", " else m.start() + 1
        lead = indent + 8 + 4 * min(level, 4)
    rows.append(" " * lead + line[start:] if rows else line)
    return "\n".join(rows)
