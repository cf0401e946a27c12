"""Property tests (hypothesis, seeded profile 'ci' in conftest.py).

Examples per property in CI: 200 for compose + glslang (in batches), 200 for each
invalid-input property. The profile is derandomized: a failure reproduces as is.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

import shadergen as s
from shadergen.errors import UserError
from shadergen.glslang import validate_sources
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.scene_file import material_from_table, parse
from shadergen.targets import PRECISIONS, TARGETS

R = DEFAULT_REGISTRY


@st.composite
def materials(draw):
    diffuse = draw(st.sampled_from([None, *R.diffuse]))
    specular = draw(st.sampled_from([None, *R.specular]))
    options = {}
    for role, name in (("diffuse", diffuse), ("specular", specular)):
        if name is None:
            continue
        module = R.brdf(role, name)
        options[role] = {axis: draw(st.sampled_from(opts)) for axis, opts in module.options.items()}
    # toon steps a float S: never a coloured term (material() refuses it)
    toon = draw(st.booleans()) and not (specular and R.specular[specular].coloured())
    return s.material(diffuse, specular, toon=toon,
                      kd_source=draw(st.sampled_from(["uniform", "texture", "vertex"]))
                      if diffuse else "uniform",
                      diffuse_options=options.get("diffuse"),
                      specular_options=options.get("specular"))


light_counts = st.dictionaries(st.sampled_from(list(R.light_forms())), st.integers(1, 9),
                               min_size=1)


@pytest.mark.full  # 200 random pairs through glslang (40 s); every module's set: test_every_module
@given(mat=materials(), counts=light_counts, target=st.sampled_from(list(TARGETS)),
       precision=st.sampled_from(PRECISIONS))
def test_random_structures_compose_and_glslang_accepts_them(mat, counts, target, precision):
    try:
        pair = s.compose(mat, counts, target, precision)
    except UserError as exc:  # the two refusals the composer makes of a valid material
        if "guarantees" in str(exc):  # over the target's budget: the pair is still valid
            pair = s.compose(mat, counts, target, precision, allow_over_limits=True)
            assert any(b["used"] > b["guaranteed"] for b in pair.limits.values())
        else:
            assert "nothing would be lit" in str(exc)
            assert mat.diffuse is None and mat.specular is None and "ambient" not in counts
            return
    results = validate_sources([("p.vert", pair.vertex), ("p.frag", pair.fragment)])
    assert all(r.ok for r in results), [r.messages for r in results]
    assert pair.key == s.compose(mat.with_params(), counts, target, precision,
                                 allow_over_limits=True).key


junk = st.one_of(st.text(max_size=12), st.integers(-10**9, 10**9), st.floats(allow_nan=True),
                 st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
                 st.booleans(), st.none(), st.dictionaries(st.text(max_size=4), st.integers(),
                                                          max_size=2))


@given(kind=st.sampled_from(list(R.light_forms())), key=st.sampled_from(
    ["color", "position", "direction", "angle_min", "angle_max", "bogus"]), value=junk)
def test_random_light_values_give_a_user_error_or_a_valid_light(kind, key, value):
    try:
        item = s.light(kind, **{key: value})
    except UserError as exc:
        message = str(exc)
        assert "\n" not in message and message
        return
    for v in item.params.values():  # accepted: every number is finite and in range
        for x in (v if isinstance(v, tuple) else (v,)):
            assert math.isfinite(x)


@given(table=st.dictionaries(
    st.sampled_from(["diffuse", "specular", "toon", "kd", "ks", "ns", "sigma2", "m", "roughness",
                     "f0", "variants", "texture", "kd_source", "typo"]), junk, max_size=5))
def test_random_material_tables_give_a_user_error_or_a_material(table):
    try:
        mat = material_from_table(table)
    except UserError as exc:
        assert "\n" not in str(exc)
        return
    assert isinstance(mat, s.Material)


@given(data=st.dictionaries(st.sampled_from(["name", "target", "camera", "lights", "objects",
                                             "extra"]), junk, max_size=4))
def test_random_scene_documents_give_a_user_error_or_a_scene(data):
    try:
        parse(data)
    except UserError as exc:
        assert "\n" not in str(exc)


def test_numpy_values_are_accepted_like_lists():
    import numpy as np

    a = s.light("spot", direction=np.array([0.0, -1.0, 0.2]), angle_min=np.float32(12.5))
    b = s.light("spot", direction=[0.0, -1.0, 0.2], angle_min=12.5)
    assert a.params == b.params
