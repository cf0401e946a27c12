"""Budgets (shadergen.compose.limits): the GLSL ES 1.00 Appendix A packing, the
guarantees per target, the manifest's ``limits`` and the refusals.

No driver here enforces the ES minimums (llvmpipe offers 4096 fragment uniform vectors)
and glslang checks no resource limit, so the counts are checked against the spec's
algorithm only: each expected number below is derived by hand in its comment.
"""

from __future__ import annotations

import importlib.util
import time
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from shadergen.compose.interface import Interface, Variable, interface
from shadergen.compose.light_budget import check_light_counts, light_vectors
from shadergen.compose.limits import (
    BUDGETS, DEVICE_CEILING_VECTORS, GUARANTEED, _blocks, _fits, attribute_slots,
    check_limits, fits, limits, packing_shape, uniform_vectors)
from shadergen.compose.plan import plan
from shadergen.compose.spec import spec_of
from shadergen.errors import UserError
from shadergen.material import material
from shadergen.registry import DEFAULT_REGISTRY as REG
from shadergen.targets import TARGETS

ROOT = Path(__file__).resolve().parents[1]


def var(glsl_type: str, array: int = 0) -> Variable:
    return Variable("x", glsl_type, "", array=array)


def naive_rows(variables: list[Variable]) -> int:
    """One row per variable element (matrices: one per column): the count it replaces."""
    return sum(max(v.array, 1) * (int(v.glsl_type[3]) if v.glsl_type.startswith("mat") else 1)
               for v in variables)


def io_of(diffuse, specular, lights, target="es100", light_loops=False, **kw) -> Interface:
    mat = material(diffuse, specular, **kw)
    return interface(plan(spec_of(mat, lights, target, "highp", REG, light_loops), REG))


# -- the packing, by hand --------------------------------------------------------------

# The appendix's own example, 8 rows (its table; a..h as declared):
#   a vec4      -> row 0                       aaaa
#   b mat3      -> rows 1-3, columns x-z       bbbf
#   c vec2[3]   -> rows 4-6, x-y               bbbf
#   d vec2[2]   -> no spare rows below c: the  bbbf
#                  switch, highest row and     ccgh
#                  lowest column: rows 6-7, z  ccg.
#   e vec2      -> row 7, x                    ccdd
#   f float[3]  -> w, rows 1-3 (z has 2 free)  eedd
#   g float[2]  -> z and w both leave 0: z, rows 4-5
#   h float     -> w, row 4; one cell (row 5, w) is left
EXAMPLE = [var("vec4"), var("mat3"), var("vec2", 3), var("vec2", 2), var("vec2"),
           var("float", 3), var("float", 2), var("float")]


def test_the_appendix_example_fills_eight_rows_but_one_cell():
    assert fits(EXAMPLE, 8) and not fits(EXAMPLE, 7)
    assert uniform_vectors(EXAMPLE) == 8
    assert uniform_vectors(EXAMPLE + [var("float")]) == 8  # the last cell
    assert uniform_vectors(EXAMPLE + [var("float")] * 2) == 9
    assert uniform_vectors(EXAMPLE + [var("vec2")]) == 9  # no two cells side by side left
    assert uniform_vectors(list(reversed(EXAMPLE))) == 8  # independent of declaration order


@pytest.mark.parametrize("variables,rows", [
    ([], 0),
    ([var("float")] * 4, 1),  # four floats share a row, one column each
    ([var("float")] * 5, 2),
    ([var("vec3"), var("float")], 1),  # the float takes the vec3 row's w
    ([var("vec2"), var("vec2")], 1),  # the second: no spare row, switch: row 0, column z
    ([var("mat2")], 2),  # two complete rows
    ([var("mat2"), var("vec2")], 3),  # ... so a vec2 cannot sit beside it
    ([var("mat3"), var("float", 3)], 3),  # float[3] is the mat3's w column
    ([var("mat3"), var("vec2")], 4),  # a vec2 needs two columns: never beside a mat3
    ([var("mat4"), var("float")], 5),
    ([var("float", 8)], 8),  # an array is one column: its elements in different rows
    ([var("float", 3)] * 4 + [var("float")], 4),  # 13 cells: each float[3] takes a column
    # (rows 0-2), the float the first column left with a free cell (row 3, x)
    ([var("vec3", 4), var("vec2", 4)], 8),  # an array is not split: vec2[4] below
    ([var("ivec3"), var("bvec2"), var("bool"), var("uint")], 2),  # like vec3, vec2, floats
    ([var("sampler2D"), var("float")], 1),  # samplers are not packed (texture units)
])
def test_hand_checked_counts(variables, rows):
    assert uniform_vectors(variables) == rows
    assert rows == 0 or (fits(variables, rows) and not fits(variables, rows - 1))


def test_the_counter_bites_both_ways():
    """A one-row-per-variable count refuses what the spec accepts, and a components/4
    count accepts what it refuses."""
    # WebGL1, Lambert + Blinn-Phong + toon, 1 ambient + 4 spots: vec3 Ka Kd Ks, the
    # ambient colour, spot position/direction/colour[4] = 16 rows (x-z); the cone's
    # scale[4] and offset[4] and the six floats (Ns, 5 toon steps), 14 floats, go in the
    # w column of those rows. 16 rows; the naive count says 4 + 12 + 6 + 8 = 30.
    io = io_of("lambert", "blinn_phong", {"ambient": 1, "spot": 4}, toon=True)
    assert uniform_vectors(io.fragment_uniforms) == 16
    assert naive_rows(list(io.fragment_uniforms)) == 30
    check_limits(io, "es100", "toon")  # fits WebGL1's 16 exactly
    # 5 spots, no toon: vec3 15 + Kd Ks = 17 rows, the 11 floats in w: 17 rows.
    # Components: 15*3 + 2*3 + 10 + 1 = 62, i.e. 16 vec4: a components/4 count accepts it.
    io = io_of("lambert", "blinn_phong", {"spot": 5})
    assert uniform_vectors(io.fragment_uniforms) == 17 > 16
    components = sum(max(v.array, 1) * {"vec3": 3, "vec2": 2, "float": 1}[v.glsl_type]
                     for v in io.fragment_uniforms)
    assert -(-components // 4) == 16


def test_types():
    assert packing_shape("mat2x3") == packing_shape("mat3")  # matN, N = max(C, R)
    assert packing_shape("mat4x2") == packing_shape("mat4")
    assert packing_shape("samplerCube") is None
    with pytest.raises(ValueError, match="struct"):
        packing_shape("struct")
    assert attribute_slots([var("vec3"), var("mat4"), var("float", 2)]) == 1 + 4 + 2


def test_samplers_as_angle_counts_them(monkeypatch):
    """ANGLE (WebGL) packs a sampler as one float: with the w column full, one row more.
    Lambert + toon, texture, 2 directional: direction[2], colour[2] = 4 vec3 rows, the
    four toon floats fill w; the sampler as a fifth float needs row 4."""
    from shadergen.compose import limits as module

    io = io_of("lambert", None, {"directional": 2}, toon=True, texture="kd.png")
    assert uniform_vectors(io.fragment_uniforms) == 4
    monkeypatch.setattr(module, "SAMPLERS_PACKED", True)
    assert uniform_vectors(io.fragment_uniforms) == 5


TYPES = st.sampled_from(["float", "vec2", "vec3", "vec4", "mat2", "mat3", "mat4"])
VARS = st.lists(st.builds(var, TYPES, st.sampled_from([0, 0, 2, 3, 5, 8])), max_size=8)


@given(VARS, st.data())
def test_fitting_is_monotone_in_height_and_in_the_set(variables, data):
    """What uniform_vectors' search and the light pre-check rely on: a set that fits R
    rows fits R + 1, and a set never needs fewer rows than a subset of it."""
    blocks = _blocks(variables)
    heights = [_fits(blocks, r) for r in range(sum(h for _, h in blocks) + 1)]
    first = heights.index(True)
    assert all(heights[first:]) and uniform_vectors(variables) == first
    keep = data.draw(st.lists(st.booleans(), min_size=len(variables),
                              max_size=len(variables)))
    subset = [v for v, k in zip(variables, keep) if k]
    assert uniform_vectors(subset) <= first


# -- guarantees and the manifest's limits ------------------------------------------------


def test_every_target_has_guarantees():
    assert set(GUARANTEED) == set(TARGETS)
    for g in GUARANTEED.values():
        assert list(g) == list(BUDGETS)
    assert GUARANTEED["es100"] == {"vertex_uniform_vectors": 128,
                                   "fragment_uniform_vectors": 16, "varying_vectors": 8,
                                   "vertex_attributes": 8, "fragment_samplers": 8}


def test_limits_of_real_pairs():
    # Lambert, 1 directional: vertex matP, matVM (4 rows each) + matN (3) = 11; fragment
    # Kd, direction, colour: 3 vec3; the normal is the only varying (no V); 2 attributes
    io = io_of("lambert", None, {"directional": 1}, "glsl330")
    assert limits(io, "glsl330") == {
        "vertex_uniform_vectors": {"used": 11, "guaranteed": 256},
        "fragment_uniform_vectors": {"used": 3, "guaranteed": 256},
        "varying_vectors": {"used": 1, "guaranteed": 15},
        "vertex_attributes": {"used": 2, "guaranteed": 16},
        "fragment_samplers": {"used": 0, "guaranteed": 16}}
    # Lambert (texture) + Cook-Torrance, 1 ambient + 2 positional: vec3 Ka Ks, ambient
    # colour, position[2], colour[2] = 7 rows, roughness and F0 in w; the sampler is a
    # texture unit; varyings position, normal (vec3) and texcoord (vec2): 3 rows
    io = io_of("lambert", "cook_torrance", {"ambient": 1, "positional": 2}, "es300",
               texture="kd.png")
    assert limits(io, "es300") == {
        "vertex_uniform_vectors": {"used": 11, "guaranteed": 256},
        "fragment_uniform_vectors": {"used": 7, "guaranteed": 224},
        "varying_vectors": {"used": 3, "guaranteed": 15},
        "vertex_attributes": {"used": 3, "guaranteed": 16},
        "fragment_samplers": {"used": 1, "guaranteed": 16}}


def test_light_loops_do_not_shrink_uniforms():
    lights = {"ambient": 2, "directional": 3, "spot": 4}
    loops = io_of("oren_nayar", "phong", lights, light_loops=True)
    assert loops.fragment_uniforms == io_of("oren_nayar", "phong", lights).fragment_uniforms
    # vec3: Ka Kd Ks, ambient colour[2], directional 2 x [3], spot 3 x [4] = 23 rows;
    # sigma2, Ns and the cone's scale[4] and offset[4] in w
    assert limits(loops, "es100")["fragment_uniform_vectors"]["used"] == 23


# -- refusals ------------------------------------------------------------------------------


def test_five_spots_on_webgl1_are_refused():
    io = io_of("lambert", "blinn_phong", {"spot": 5})
    with pytest.raises(UserError) as e:
        check_limits(io, "es100", "Lambert + Blinn-Phong under 5 spot")
    assert str(e.value) == ("es100 guarantees 16 fragment uniform vectors; Lambert + "
                            "Blinn-Phong under 5 spot needs 17: use fewer lights (every light "
                            "form declares the same uniforms), or target es300 (224)")
    check_limits(io, "es100", "x", allow_over=True)  # a device known to hold it
    check_limits(io, "es300", "x")
    check_limits(io_of("lambert", "blinn_phong", {"spot": 4}), "es100", "x")


def test_past_every_target_no_target_is_offered():
    io = io_of("lambert", None, {"spot": 86}, "glsl330")  # 3 * 86 + Kd = 259 rows
    with pytest.raises(UserError, match=r"glsl330 guarantees 256 .* needs 259: .*; no target "
                                        r"guarantees more than 256$"):
        check_limits(io, "glsl330", "x")


def test_the_light_pre_check():
    # 5 spots alone: 15 vec3 rows, the cone's floats in w: passes; the pair (17) does not
    check_light_counts({"spot": 5}, REG, "es100")
    assert light_vectors({"spot": 6}, REG) == 18
    with pytest.raises(UserError, match="es100 guarantees 16 .* lights 6 spot need at "
                                        "least 18: .* or target es300"):
        check_light_counts({"spot": 6}, REG, "es100")
    check_light_counts({"spot": 6}, REG, "es100", allow_over=True)
    check_light_counts({"ambient": 1, "spot": 100}, REG, "es100", lit=False)  # unlit: dropped
    start = time.perf_counter()
    with pytest.raises(UserError, match="no GL implementation offers more than 4096"):
        check_light_counts({"spot": 10**7}, REG, "glsl330", allow_over=True)
    assert time.perf_counter() - start < 0.5  # the bound: no grid of 40 million rows
    assert light_vectors({"spot": 1024}, REG) == 3 * 1024 < DEVICE_CEILING_VECTORS


@pytest.mark.parametrize("target", ["es100", "es300", "glsl330"])
def test_the_pre_check_never_refuses_what_the_pair_would_hold(target):
    """Lambert with vertex colours declares no material uniform: the closest a pair
    comes to its lights alone."""
    for kind in ("directional", "positional", "spot"):
        for n in range(1, 140, 3):
            try:
                check_light_counts({kind: n}, REG, target)
            except UserError:
                with pytest.raises(UserError):
                    check_limits(io_of("lambert", None, {kind: n}, target,
                                       kd_source="vertex"), target, "x")


# -- the README's table ----------------------------------------------------------------------


def _script():
    spec = importlib.util.spec_from_file_location("light_budget_table",
                                                  ROOT / "scripts" / "light_budget_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_table_search():
    table = _script()
    assert table.largest(lambda n: n <= 37) == 37
    assert table.largest(lambda n: False) == 0
    assert table.largest(lambda n: True, ceiling=100) == 100
    # Lambert, 1 ambient + n directional on WebGL1: Ka, Kd, ambient colour + 2 per light
    # = 2n + 3 rows <= 16: 6. Spots: 3n + 3 (the cone's floats in the w column): 4
    mat = material("lambert")
    assert table.largest(lambda n: table.fits(mat, "directional", n, "es100")) == 6
    assert table.largest(lambda n: table.fits(mat, "spot", n, "es100")) == 4
