"""The output stage (issue 24, docs/output.md): every tone map x encoding composes and
passes glslang on every target; the stage's form is in the key and its exposure is a
uniform; a pair with no stage is the pair it always was; pairs for a later pass (the
deferred G-buffer and lights) carry none and the deferred copy carries it once; GL
runs each module within float32 rounding of its float64 reference."""

from __future__ import annotations

import re

import numpy as np
import pytest

import shadergen as s
from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.glslang import validate_sources
from shadergen.output import DITHERS, ENCODINGS, TONE_MAPS, Output, output_from_table
from tiers import targets

MATERIAL = ("lambert", "blinn_phong")
LIGHTS = [s.light("directional"), s.light("positional")]
#: every tone map x encoding, and each dither after each encoding (as validate --all's)
FORMS = [(t, e, "none") for t in TONE_MAPS for e in ENCODINGS] + [
    ("none", e, d) for e in ENCODINGS for d in DITHERS if d != "none"]


def _pair(target="glsl330", precision="highp", output=None):
    return compose(s.material(*MATERIAL), LIGHTS, target, precision, output=output)


@pytest.mark.parametrize("target", targets())
def test_every_stage_on_every_target_passes_glslang(target):
    """Each tone map x encoding, both precisions, through glslang; ES 1.00 has no uint
    and no round(), so the stage's code uses neither."""
    sources = []
    for precision in ("highp", "mediump"):
        for form in FORMS:
            pair = _pair(target, precision, Output.of_form(form))
            assert "uExposure" in pair.fragment
            assert not re.search(r"\buint\b|\bround\s*\(", pair.fragment)
            tag = f"{pair.name}-{precision}"
            sources += [(f"{tag}.vert", pair.vertex), (f"{tag}.frag", pair.fragment)]
    bad = [(r.name, r.messages) for r in validate_sources(sources) if not r.ok]
    assert bad == []


def test_no_stage_is_the_pair_as_it_was():
    """output=None (the default) adds nothing to the key, the source or the uniforms."""
    plain, none = _pair(), _pair(output=None)
    assert plain.key == none.key and plain.fragment == none.fragment
    assert "uExposure" not in plain.fragment and "toneMap" not in plain.fragment
    assert "min(color, MAX_VALUE)" in plain.fragment
    assert all(u.name != "uExposure" for u in plain.uniforms)


def test_form_is_in_the_key_and_exposure_is_not():
    keys = {_pair(output=Output.of_form(form)).key for form in FORMS}
    assert len(keys) == len(FORMS) and _pair().key not in keys
    dim, bright = _pair(output=Output("aces", "srgb", 0.25)), _pair(output=Output("aces", "srgb", 8))
    assert dim.key == bright.key and dim.fragment == bright.fragment


def test_pair_carries_exactly_the_chosen_stage():
    pair = _pair(output=Output("agx", "srgb_sqrt"))
    f = pair.fragment
    assert "encodeSrgbSqrt(toneMapAgx(min(color * uExposure, MAX_VALUE)))" in f
    for other in ("toneMapAces(", "toneMapReinhard(", "toneMapNeutral(", "encodeSrgb(",
                  "encodeGamma22(", "toneMapClamp("):
        assert other not in f
    linear = _pair(output=Output("reinhard", "linear")).fragment
    assert "encode" not in linear and "toneMapReinhard(min(color * uExposure" in linear
    assert "dither" not in f.lower() and "gl_FragCoord" not in f  # no dither unless asked
    dithered = _pair(output=Output("agx", "srgb", dither="bayer"))
    assert "ditherBayer(encodeSrgb(toneMapAgx(min(color * uExposure, MAX_VALUE))))" in \
        dithered.fragment
    assert dithered.name.endswith("__agx-srgb-bayer") and dithered.key != pair.key
    assert _pair(output=Output("agx", "srgb")).name.endswith("__agx-srgb")
    uniform = next(u for u in pair.uniforms if u.name == "uExposure")
    assert uniform.feed == {"source": "output", "field": "exposure", "how": "value"}
    assert pair.defaults["uExposure"] == 1.0


def test_deferred_passes_carry_no_stage_and_the_copy_carries_it_once():
    from shadergen.deferred import compose_deferred
    from shadergen.runtime.deferred import copy_sources

    d = compose_deferred([s.material(*MATERIAL).structure], s.LightSet(tuple(LIGHTS)),
                         "glsl330", "precise")
    texts = [p.fragment for p in (*d.geometry, *d.screen) if p is not None]
    assert texts and not any("uExposure" in t or "toneMap" in t for t in texts)
    _, plain = copy_sources("precise")
    _, staged = copy_sources("precise", ("neutral", "srgb", "none"))
    assert "uExposure" not in plain
    assert staged.count("toneMapNeutral(") == 2  # its definition and its one call
    assert "encodeSrgb(toneMapNeutral(min(texelFetch(uImage, texel, 0).rgb * uExposure" \
        in staged
    _, dithered = copy_sources("precise", ("neutral", "srgb", "bayer"))
    assert "ditherBayer(encodeSrgb(toneMapNeutral(" in dithered and "ditherBayer" not in staged


def test_scene_file_output_table():
    assert output_from_table({"tone_map": "aces", "encoding": "srgb", "exposure": 2}) == \
        Output("aces", "srgb", 2.0)
    assert output_from_table({"ev100": 0}).exposure == pytest.approx(1 / 1.2)
    assert output_from_table({"encoding": "srgb", "dither": "bayer"}) == \
        Output("none", "srgb", dither="bayer")
    assert output_from_table({}).dither == "none"
    for table, said in (({"tone_map": "acse"}, "did you mean 'aces'"),
                        ({"exposure": 0}, "above 0"), ({"exposure": 1, "ev100": 1}, "not both"),
                        ({"gain": 1}, "unknown key 'gain'"), ({"encoding": 3}, "a name"),
                        ({"dither": "bayr"}, r"unknown dither 'bayr' \(did you mean 'bayer'\?\)"),
                        ({"dither": True}, "dither = true must be a name")):
        with pytest.raises(UserError, match=said):
            output_from_table(table)


def test_gamma_is_encoding_srgb_and_refuses_another():
    import argparse

    from shadergen.commands._output import add_output_flags, output_of

    p = argparse.ArgumentParser()
    add_output_flags(p)
    assert output_of(p.parse_args(["--gamma"])) == Output("none", "srgb")
    assert output_of(p.parse_args([])) is None
    assert output_of(p.parse_args([]), Output("agx")) == Output("agx")
    assert output_of(p.parse_args(["--exposure", "2"]), Output("agx")) == Output("agx",
                                                                               exposure=2)
    with pytest.raises(UserError, match="contradicts --encoding gamma22"):
        output_of(p.parse_args(["--gamma", "--encoding", "gamma22"]))
    assert "same as --encoding srgb" in p.format_help().replace("\n", " ").replace("  ", " ")


# -- on GL (llvmpipe) ---------------------------------------------------------------------


#: float32 evaluation of a formula of a few dozen operations: relative error ~1e-6 of its
#: terms; 0.05 levels of 255 leaves 100x margin over the 1e-4 .. 7e-3 levels measured, far
#: below the 8-bit step, and a wrong constant or matrix moves a value by levels
MAX_MODULE_LEVELS = 0.05


def test_each_module_on_gl_is_its_reference(gl):
    from shadergen.runtime.output import measure

    rows = {(r["kind"], r["name"]): r for r in measure(gl)}
    assert set(rows) == {*(("tone map", n) for n in TONE_MAPS),
                         *(("encoding", n) for n in ENCODINGS), *(("dither", n) for n in DITHERS)}
    for name, row in rows.items():
        assert row["vs_reference"] <= MAX_MODULE_LEVELS, row
    assert rows["encoding", "srgb"]["vs_srgb"] <= MAX_MODULE_LEVELS  # the exact one is exact
    assert rows["encoding", "gamma22"]["vs_srgb"] > 5 and rows["encoding", "srgb_sqrt"]["vs_srgb"] > 1


def test_a_wrong_module_fails_its_reference(gl):
    """The sabotage of the measurement: a module run against another's reference (Hill's
    fit for Narkowicz's, pow 1/2.2 for exact sRGB) is many levels off."""
    from shadergen.runtime.output import module_inputs, run_module

    for got, want, encoding in ((TONE_MAPS["aces"], TONE_MAPS["aces_hill"], False),
                                (ENCODINGS["gamma22"], ENCODINGS["srgb"], True)):
        x = module_inputs(want, encoding)
        error = np.abs(run_module(gl, got, x) - want.reference(x.astype(float))).max()
        assert error * 255 > 1.0


def test_exposure_recompiles_nothing_and_tone_map_compiles_once(gl):
    from shadergen.runtime.render import render_linear
    from shadergen.runtime.scene import Scene
    from shadergen.runtime.primitives import uv_sphere

    scene = Scene(gl, s.LightSet(tuple(LIGHTS)), output=Output("aces", "srgb", 0.5))
    try:
        scene.add(uv_sphere(), s.material(*MATERIAL))
        dim = render_linear(scene, (32, 32), samples=0)
        compiled = scene.compilations
        scene.exposure = 4.0
        bright = render_linear(scene, (32, 32), samples=0)
        assert scene.compilations == compiled  # a uniform: no new program
        assert bright.mean() > 1.2 * dim.mean()  # the uniform reached the draw
        scene.output = Output("agx", "srgb", 4.0)
        render_linear(scene, (32, 32), samples=0)
        assert scene.compilations == compiled + 1
    finally:
        scene.release()
