"""Budgets: how much of its target's guaranteed resources a pair uses, and the refusal
when it uses more (docs/manifest.md, ``limits``).

Uniforms and varyings are counted in vec4 rows by the packing algorithm of the OpenGL
ES Shading Language 1.00 (revision 17), Appendix A, section 7, "Counting of Varyings and
Uniforms". That appendix states a test (do these variables fit a grid of R rows of four
columns?); ``used`` is the smallest R for which it succeeds. Its rules, as applied here:

* every variable occupies one contiguous rectangle, in a fixed orientation: a vector is
  one row, the elements of an array are in different rows (float[8] is one column);
  mat2 takes two complete rows, mat3 three rows of three columns, mat4 four full rows;
* variables are placed by kind: mat4, mat2, vec4, mat3, vec3, vec2, float, and within a
  kind arrays by size, largest first (an array of one and a plain variable are equal);
* 4-, 3- and 2-component variables start at column 0 of the first free row and go to
  successive rows; when a 2-component variable finds no spare rows the strategy switches
  to the highest numbered row and the lowest numbered column where it fits;
* 1-component variables go to the column that leaves the least space in it (the lower
  column on a tie), at the lowest free rows of that column.

The appendix names float types only; int, uint and bool take the float type of their
width (OpenGL ES 2.0 counts uniform storage in "four-element floating-point, integer, or
boolean vectors"), and a non-square matCxR takes matN, N = max(C, R) (GLSL ES 3.00,
"Counting of Inputs and Outputs"). **Samplers are not packed**: the appendix's list has
no opaque type, and ES 2.0 counts sampler uniforms against the texture image units; they
are ``fragment_samplers`` here. ANGLE, the translator that enforces the packing for
WebGL, counts each sampler as one float: for a textured pair whose w column is full that
is one row more (56 of 14,904 textured built-in pairs of 1 to 69 lights);
``SAMPLERS_PACKED = True`` counts as ANGLE does.
Not counted either: literal constants (the appendix also asks implementations to count
distinct literals as uniforms; no implementation we know does, and it needs the source),
and gl_FragCoord/gl_FrontFacing/gl_PointCoord, which no template reads.

ES 1.00 is the only target whose guarantee is stated in packed rows. ES 3.00 and desktop
GL state components (1024 per stage, 60 varying components): a pair of R packed rows uses
at most 4R components, so R within ``guaranteed`` = components / 4 is enough there too.

The count is checked against the spec's algorithm only: no driver here enforces the ES
minimums (Mesa llvmpipe offers 4096 fragment uniform vectors, 256 times ES 2.0's 16).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..errors import UserError
from ..targets import TARGETS, Target, get_target

if TYPE_CHECKING:
    from .interface import Interface, Variable

# -- the packing algorithm -------------------------------------------------------------


@dataclass(frozen=True)
class Shape:
    """The rectangle one element of a type occupies, and its place in the packing order."""

    rows: int
    columns: int
    order: int  # 0 mat4, 1 mat2, 2 vec4, 3 mat3, 4 vec3, 5 vec2, 6 float


_MAT4, _MAT2, _MAT3 = Shape(4, 4, 0), Shape(2, 4, 1), Shape(3, 3, 3)
_VECTORS = {4: Shape(1, 4, 2), 3: Shape(1, 3, 4), 2: Shape(1, 2, 5), 1: Shape(1, 1, 6)}
_VECTOR = re.compile(r"^[ibu]?vec([234])$")
_MATRIX = re.compile(r"^mat([234])(?:x([234]))?$")
_SCALARS = ("float", "int", "uint", "bool")


def packing_shape(glsl_type: str) -> Shape | None:
    """The shape of one element of ``glsl_type``; None for a sampler (not packed)."""
    if glsl_type in _SCALARS:
        return _VECTORS[1]
    if m := _VECTOR.match(glsl_type):
        return _VECTORS[int(m.group(1))]
    if m := _MATRIX.match(glsl_type):
        n = max(int(m.group(1)), int(m.group(2) or m.group(1)))
        return {2: _MAT2, 3: _MAT3, 4: _MAT4}[n]
    if "sampler" in glsl_type:
        return None
    raise ValueError(f"no packing rule for the GLSL type {glsl_type!r}")


def _elements(v: Variable) -> int:
    return max(v.array, 1)  # 0/1: a plain variable; n > 1: an array of n


#: Count each sampler as one float, as ANGLE does (see above); False: the spec's types.
SAMPLERS_PACKED = False


def _blocks(variables: Iterable[Variable]) -> list[tuple[Shape, int]]:
    """(shape, rows of the whole variable) in the appendix's order; stable for ties."""
    blocks: list[tuple[Shape, int]] = []
    for v in variables:
        shape = packing_shape(v.glsl_type)
        if shape is None and SAMPLERS_PACKED:
            shape = _VECTORS[1]
        if shape is not None:
            blocks.append((shape, shape.rows * _elements(v)))
    return sorted(blocks, key=lambda b: (b[0].order, -b[1]))


def fits(variables: Iterable[Variable], rows: int) -> bool:
    """Whether ``variables`` pack into ``rows`` rows of four columns by the algorithm."""
    return _fits(_blocks(variables), rows)


def _fits(blocks: Sequence[tuple[Shape, int]], rows: int) -> bool:
    grid = [0] * rows  # bit c of grid[r]: column c of row r is taken
    top = 0  # the first row the left-aligned placements have not reached
    switched = False  # the 2-component rule's second strategy is in force
    for shape, h in blocks:
        w = shape.columns
        if h > rows:
            return False
        if w >= 3 or (w == 2 and not switched and top + h <= rows):
            if top + h > rows:
                return False
            _take(grid, top, h, (1 << w) - 1)
            top += h
        elif w == 2:
            switched = True
            at = _bottom_placement(grid, h)
            if at is None:
                return False
            _take(grid, at[0], h, 0b11 << at[1])
        else:
            spot = _float_column(grid, h)
            if spot is None:
                return False
            _take(grid, spot[0], h, 1 << spot[1])
    return True


def _take(grid: list[int], row: int, h: int, mask: int) -> None:
    for r in range(row, row + h):
        grid[r] |= mask


def _bottom_placement(grid: list[int], h: int) -> tuple[int, int] | None:
    """(row, column) of a 2-column block of h rows: highest row first, then lowest column."""
    best: tuple[int, int] | None = None
    for c in range(3):
        mask, run = 0b11 << c, 0
        for r in range(len(grid) - 1, -1, -1):  # from the bottom: the first run is the highest
            run = run + 1 if not grid[r] & mask else 0
            if run == h:
                if best is None or r > best[0]:  # equal rows keep the lower column
                    best = (r, c)
                break
    return best


def _float_column(grid: list[int], h: int) -> tuple[int, int] | None:
    """(row, column) for a column of h cells: the column left with the least free space
    (the lower on a tie), at its lowest free run of h rows."""
    best: tuple[int, int, int] | None = None  # (space left, row, column)
    for c in range(4):
        bit = 1 << c
        free = sum(1 for cell in grid if not cell & bit)
        if free < h or (best is not None and free - h >= best[0]):
            continue
        run = 0
        for r, cell in enumerate(grid):
            run = run + 1 if not cell & bit else 0
            if run == h:
                best = (free - h, r - h + 1, c)
                break
    return None if best is None else (best[1], best[2])


def _lower_bound(blocks: Sequence[tuple[Shape, int]]) -> int:
    """Rows no packing can do with less: a row holding part of a 3- or 4-column block has
    at most one free cell (no room for a vec2), any other row holds two vec2 at most; four
    cells a row; the tallest block."""
    wide = sum(h for shape, h in blocks if shape.columns >= 3)
    pairs = sum(h for shape, h in blocks if shape.columns == 2)
    cells = sum(h * shape.columns for shape, h in blocks)
    tallest = max((h for _, h in blocks), default=0)
    return max(wide + math.ceil(pairs / 2), math.ceil(cells / 4), tallest)


def uniform_vectors(variables: Iterable[Variable]) -> int:
    """The vec4 rows ``variables`` occupy: the fewest rows they pack into by the
    algorithm (the same count for varyings). Samplers take none."""
    return _min_rows(_blocks(variables))


def _min_rows(blocks: Sequence[tuple[Shape, int]]) -> int:
    """The smallest grid the blocks fit. Fitting is monotone in the height (tests/
    test_limits.py checks it on random sets), so: gallop up from the bound, then halve."""
    low = _lower_bound(blocks)
    high = sum(h for _, h in blocks)  # one block under another always fits (column w)
    if low >= high or _fits(blocks, low):
        return low
    step = 1
    while low + step < high and not _fits(blocks, low + step):
        low, step = low + step, step * 2
    high = min(low + step, high)  # low does not fit, high does
    while high - low > 1:
        mid = (low + high) // 2
        low, high = (low, mid) if _fits(blocks, mid) else (mid, high)
    return high


def attribute_slots(variables: Iterable[Variable]) -> int:
    """Generic vertex attribute locations: one per vector or scalar, N per matN."""
    total = 0
    for v in variables:
        m = _MATRIX.match(v.glsl_type)
        total += (int(m.group(1)) if m else 1) * _elements(v)
    return total


def sampler_count(variables: Iterable[Variable]) -> int:
    """Texture image units the samplers among ``variables`` take (one per element)."""
    return sum(_elements(v) for v in variables if packing_shape(v.glsl_type) is None)


# -- the guarantees ----------------------------------------------------------------------

BUDGETS = ("vertex_uniform_vectors", "fragment_uniform_vectors", "varying_vectors",
           "vertex_attributes", "fragment_samplers")

_LABELS = {"vertex_uniform_vectors": "vertex uniform vectors",
           "fragment_uniform_vectors": "fragment uniform vectors",
           "varying_vectors": "varying vectors", "vertex_attributes": "vertex attributes",
           "fragment_samplers": "fragment texture units"}

#: the order check_limits tests them in: the one lights fill first
_CHECK_ORDER = ("fragment_uniform_vectors", "vertex_uniform_vectors", "varying_vectors",
                "vertex_attributes", "fragment_samplers")

_DESKTOP = dict(zip(BUDGETS, (256, 256, 15, 16, 16)))

#: The least every implementation of a target offers, in BUDGETS order.
#: es100: GLSL ES 1.00, section 7.4 "Built-In Constants" (= OpenGL ES 2.0's minimums):
#:   gl_MaxVertexUniformVectors 128, gl_MaxFragmentUniformVectors 16,
#:   gl_MaxVaryingVectors 8, gl_MaxVertexAttribs 8, gl_MaxTextureImageUnits 8.
#: es300: GLSL ES 3.00, section 7.3 "Built-In Constants" and OpenGL ES 3.0's
#:   implementation-dependent values: MAX_VERTEX_UNIFORM_VECTORS 256,
#:   MAX_FRAGMENT_UNIFORM_VECTORS 224 (896 components), MAX_VARYING_VECTORS 15
#:   (gl_MaxFragmentInputVectors 15; the vertex side offers 16), MAX_VERTEX_ATTRIBS 16,
#:   MAX_TEXTURE_IMAGE_UNITS 16.
#: glsl330, glsl410, glsl450: the OpenGL 3.3 core specification's table of
#:   implementation-dependent minimums (section 6.2, the same in 4.1 and 4.5):
#:   MAX_VERTEX_UNIFORM_COMPONENTS 1024 and MAX_FRAGMENT_UNIFORM_COMPONENTS 1024 (256
#:   vec4 each; 4.1 names them MAX_*_UNIFORM_VECTORS 256), MAX_VARYING_COMPONENTS 60
#:   (15 vec4; 4.1's MAX_VARYING_VECTORS), MAX_VERTEX_ATTRIBS 16, MAX_TEXTURE_IMAGE_UNITS 16.
GUARANTEED: dict[str, dict[str, int]] = {
    "es100": dict(zip(BUDGETS, (128, 16, 8, 8, 8))),
    "es300": dict(zip(BUDGETS, (256, 224, 15, 16, 16))),
    "glsl330": _DESKTOP,
    "glsl410": _DESKTOP,
    "glsl450": _DESKTOP,
}

#: The most fragment uniform vectors any driver we know offers (Mesa llvmpipe:
#: GL_MAX_FRAGMENT_UNIFORM_VECTORS 4096, i.e. 16384 components): past it, not even
#: ``allow_over`` helps.
DEVICE_CEILING_VECTORS = 4096


def guaranteed(target: str | Target) -> dict[str, int]:
    """The target's guarantees by budget name (a copy)."""
    name = target if isinstance(target, str) else target.name
    get_target(name)  # an unknown name: the usual UserError
    return dict(GUARANTEED[name])


# -- the manifest's limits, and the refusal --------------------------------------------


def used(io: Interface) -> dict[str, int]:
    """What the pair uses of each budget (the same for every target)."""
    return {"vertex_uniform_vectors": uniform_vectors(io.vertex_uniforms),
            "fragment_uniform_vectors": uniform_vectors(io.fragment_uniforms),
            "varying_vectors": uniform_vectors(io.varyings),
            "vertex_attributes": attribute_slots(io.attributes),
            "fragment_samplers": sampler_count(io.fragment_uniforms)}


def limits(io: Interface, target: str | Target) -> dict[str, dict[str, int]]:
    """The manifest's ``limits`` object: ``{budget: {"used": n, "guaranteed": m}}``."""
    have = guaranteed(target)
    return {name: {"used": n, "guaranteed": have[name]} for name, n in used(io).items()}


def check_limits(io: Interface, target: str | Target, pair_title: str,
                 allow_over: bool = False) -> None:
    """Refuse (UserError, one line) a pair that uses more of a budget than ``target``
    guarantees, unless ``allow_over`` (the opt-in for a device known to offer more).
    Uniforms and varyings are tested by the algorithm itself on the guaranteed rows."""
    if allow_over:
        return
    name = target if isinstance(target, str) else target.name
    have = guaranteed(name)
    packed = {"vertex_uniform_vectors": io.vertex_uniforms,
              "fragment_uniform_vectors": io.fragment_uniforms, "varying_vectors": io.varyings}
    for budget in _CHECK_ORDER:
        limit = have[budget]
        if budget in packed:  # one run of the algorithm on the guaranteed rows
            if fits(packed[budget], limit):
                continue
            n = uniform_vectors(packed[budget])  # only for the message
        else:
            n = (attribute_slots(io.attributes) if budget == "vertex_attributes"
                 else sampler_count(io.fragment_uniforms))
            if n <= limit:
                continue
        raise UserError(f"{name} guarantees {limit} {_LABELS[budget]}; {pair_title} "
                        f"needs {n}: {_remedy(budget, n, name)}")


def _remedy(budget: str, n: int, target: str) -> str:
    first = {"vertex_uniform_vectors": "use fewer vertex uniforms",
             "fragment_uniform_vectors": "use fewer lights (every light form declares the "
                                         "same uniforms)",
             "varying_vectors": "use fewer vertex streams (texture, vertex colours, tangents)",
             "vertex_attributes": "use fewer vertex streams (texture, vertex colours, "
                                  "tangents)",
             "fragment_samplers": "use fewer textures"}[budget]
    larger = _larger_target(budget, n, target)
    if larger is None:
        return f"{first}; no target guarantees more than {_most(budget)}"
    return f"{first}, or target {larger} ({GUARANTEED[larger][budget]})"


def _larger_target(budget: str, n: int, target: str) -> str | None:
    """The target with the smallest guarantee that holds ``n`` (ES first on a tie)."""
    holding = [t for t in TARGETS if t != target and GUARANTEED[t][budget] >= n]
    order = list(TARGETS)
    holding.sort(key=lambda t: (GUARANTEED[t][budget], not TARGETS[t].es, order.index(t)))
    return holding[0] if holding else None


def _most(budget: str) -> int:
    return max(g[budget] for g in GUARANTEED.values())


__all__ = ["BUDGETS", "DEVICE_CEILING_VECTORS", "GUARANTEED", "SAMPLERS_PACKED", "Shape",
           "attribute_slots", "check_limits", "fits", "guaranteed", "limits", "packing_shape",
           "sampler_count", "uniform_vectors", "used"]
