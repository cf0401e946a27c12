"""Composition: leave-out, determinism, keys, readability of the generated GLSL."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

import shadergen as s
from shadergen.compose import clear_cache, compose
from shadergen.errors import UserError
from shadergen.targets import TARGETS

ALL_KINDS = {"ambient": 1, "directional": 1, "positional": 1, "spot": 1}


def test_lambert_directional_is_minimal():
    pair = compose(s.material("lambert"), {"directional": 1})
    both = pair.vertex + pair.fragment
    for absent in ("vPosition", "V =", "spot", "Spot", "MIN_DISTANCE2", "aTangent", "aColor",
                   "aTexcoord", "uKs", "uKa", "Positional", "pow("):
        assert absent not in both, absent
    assert [a.name for a in pair.attributes] == ["aPosition", "aNormal"]
    assert [u.name for u in pair.uniforms] == ["uMatP", "uMatVM", "uMatN", "uKd",
                                               "uDirectionalDirection", "uDirectionalColor"]


def test_texture_only_when_asked():
    plain = compose(s.material("lambert"), {"directional": 1})
    textured = compose(s.material("lambert", texture="wood.png"), {"directional": 1})
    assert "aTexcoord" not in plain.vertex and "uKdMap" not in plain.fragment
    assert "aTexcoord" in [a.name for a in textured.attributes]
    assert "uKdMap" in [u.name for u in textured.uniforms]
    assert "uKd;" not in textured.fragment  # Kd comes from the texture, not a uniform


def test_ambient_only_needs_no_normal():
    pair = compose(s.material("lambert", "phong"), {"ambient": 2})
    assert [a.name for a in pair.attributes] == ["aPosition"]
    assert "shade(" not in pair.fragment and "vNormal" not in pair.fragment
    assert "uAmbientColor[2]" in pair.fragment


def test_position_only_when_needed():
    lambert_point = compose(s.material("lambert"), {"positional": 1})
    assert "vPosition" in lambert_point.fragment and "V =" not in lambert_point.fragment
    phong_dir = compose(s.material("lambert", "phong"), {"directional": 1})
    assert "vec3 V = -safeNormalize(vPosition);" in phong_dir.fragment
    blinn = compose(s.material(None, "blinn_phong"), {"directional": 1})
    # one light: the BRDF is written in main, with L standing for the light's uniform
    assert "vec3 H = safeNormalize(uDirectionalDirection + V);" in blinn.fragment
    blinn2 = compose(s.material(None, "blinn_phong"), {"directional": 2})
    assert "vec3 H = safeNormalize(L + V);" in blinn2.fragment  # inside shade()
    assert "H =" not in phong_dir.fragment
    assert [v.name for v in lambert_point.varyings] == ["vPosition", "vNormal"]
    assert [v.name for v in blinn.varyings] == ["vPosition", "vNormal"]


def test_toon_parts_follow_terms():
    diffuse_only = compose(s.material("lambert", toon=True), {"directional": 1})
    assert "toonDiffuse" in diffuse_only.fragment and "toonSpecular" not in diffuse_only.fragment
    assert "uToonSpecularStep" not in diffuse_only.fragment


def test_unlit_material_is_refused():
    with pytest.raises(UserError, match="nothing would be lit"):
        compose(s.material(None, None), {"directional": 1})
    with pytest.raises(UserError, match="empty"):
        compose(s.material("lambert"), {})


def test_values_never_change_the_key():
    a = s.material("oren_nayar", "blinn_phong", kd=(1, 0, 0), diffuse_params={"sigma2": 0.1},
                   specular_params={"ns": 8})
    b = s.material("oren_nayar", "blinn_phong", kd=(0, 1, 0), diffuse_params={"sigma2": 0.9},
                   specular_params={"ns": 800})
    la = s.LightSet((s.light("spot", angle_min=5, angle_max=10), s.light("directional")))
    lb = s.LightSet((s.light("directional", direction=(1, 0, 0)),
                     s.light("spot", position=(9, 9, 9), angle_min=40, angle_max=80)))
    pa, pb = compose(a, la), compose(b, lb)
    assert pa.key == pb.key
    assert pa is pb  # the cache answered
    assert pa.fragment == pb.fragment


def test_structure_changes_the_key():
    base = compose(s.material("lambert"), {"directional": 1})
    others = [
        compose(s.material("lambert"), {"directional": 2}),
        compose(s.material("lambert"), {"positional": 1}),
        compose(s.material("lambert"), {"directional": 1}, target="es300"),
        compose(s.material("lambert"), {"directional": 1}, target="es300", precision="mediump"),
        compose(s.material("lambert", toon=True), {"directional": 1}),
        compose(s.material("oren_nayar"), {"directional": 1}),
        compose(s.material("oren_nayar", diffuse_options={"form": "course"}), {"directional": 1}),
    ]
    keys = {p.key for p in others} | {base.key}
    assert len(keys) == len(others) + 1


SCRIPT = """
import hashlib, shadergen as s
p = s.compose(s.material("oren_nayar", "cook_torrance", toon=True), {spec!r}, target={target!r},
              allow_over_limits=True)
print(p.key, hashlib.sha256((p.vertex + p.fragment + p.manifest_json()).encode()).hexdigest())
"""


@pytest.mark.parametrize("target", ["glsl330", "es100"])
def test_byte_identical_across_processes(target):
    spec = {"spot": 2, "ambient": 1, "directional": 3}
    runs = {subprocess.run([sys.executable, "-c", SCRIPT.format(spec=spec, target=target)],
                           capture_output=True, text=True, check=True).stdout
            for _ in range(2)}
    assert len(runs) == 1
    # light order in the request does not matter either: counts are sorted by kind
    reordered = dict(reversed(list(spec.items())))
    out = subprocess.run([sys.executable, "-c", SCRIPT.format(spec=reordered, target=target)],
                         capture_output=True, text=True, check=True).stdout
    assert out in runs


def test_recompose_after_clearing_cache_is_identical():
    m = s.material("minnaert", "phong", toon=True)
    first = compose(m, ALL_KINDS)
    clear_cache()
    second = compose(m, ALL_KINDS)
    assert first is not second
    assert (first.vertex, first.fragment, first.key) == (second.vertex, second.fragment,
                                                         second.key)


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_generated_glsl_reads_like_hand_written(target):
    pair = compose(s.material("oren_nayar", "cook_torrance", toon=True), ALL_KINDS, target)
    for source in (pair.vertex, pair.fragment):
        assert source.isascii()  # GLSL ES allows only ASCII, even in comments
        assert "\n\n\n" not in source  # no blank-line debris from the templates
        assert not re.search(r"[ \t]+$", source, re.M)  # no trailing blanks
        assert source.startswith(TARGETS[target].version_line + "\n")
        for line in source.splitlines():  # indentation is in steps of 4 spaces
            indent = len(line) - len(line.lstrip(" "))
            assert indent % 4 == 0, line
    for origin in ("lights/spot.glsl", "materials/oren_nayar_trigfree.glsl",
                   "materials/cook_torrance.glsl", "materials/toon_diffuse.glsl",
                   "templates/library/safe_normalize.glsl"):
        assert re.search(rf"^// --- .*\({re.escape(origin)}\)$", pair.fragment, re.M), origin


def _defined_functions(source: str) -> set[str]:
    return set(re.findall(r"^\w+ (\w+)\([^;]*$", source, re.M)) - {"main"}


@pytest.mark.parametrize("diffuse, specular", [
    (d, sp) for d in [None, *s.DEFAULT_REGISTRY.diffuse] for sp in [None, *s.DEFAULT_REGISTRY.specular]
    if d or sp])
def test_every_function_and_varying_is_used(diffuse, specular):
    # toon on every term it can step (not a coloured one, which returns its own colour)
    toon = not (specular and s.DEFAULT_REGISTRY.specular[specular].coloured())
    pair = compose(s.material(diffuse, specular, toon=toon), ALL_KINDS)
    body = pair.fragment
    for fn in _defined_functions(body):
        assert len(re.findall(rf"\b{fn}\(", body)) >= 2, f"{fn} defined but never called"
    for name in re.findall(r"^(?:in|varying) \w+ (\w+);", body, re.M):
        assert len(re.findall(rf"\b{name}\b", body)) >= 2, f"varying {name} unused"
    for name in re.findall(r"^const float (\w+) =", body, re.M):
        assert len(re.findall(rf"\b{name}\b", body)) >= 2, f"guard {name} unused"


def test_es_targets_carry_precision():
    for target in ("es300", "es100"):
        pair = compose(s.material("lambert", "phong"), {"spot": 1}, target)
        assert "precision highp float;" in pair.vertex
        assert "precision highp float;" in pair.fragment
    medium = compose(s.material("lambert", "phong"), {"spot": 1}, "es300", "mediump")
    assert "precision mediump float;" in medium.fragment
    assert "MIN_MAGNITUDE = 6.2e-5" in medium.fragment  # fp16-safe guard values
    assert "MAX_VALUE = 65504.0" in medium.fragment
    assert ", MAX_VALUE), 1.0);" in medium.fragment  # the output stops at fp16's largest
    two = compose(s.material("lambert", "phong"), {"spot": 2}, "es300", "mediump")
    assert "vec4(min(color, MAX_VALUE), 1.0)" in two.fragment


def test_es100_uses_the_course_spelling():
    pair = compose(s.material("lambert", texture="t.png"), {"directional": 1}, "es100")
    assert "attribute vec3 aPosition;" in pair.vertex
    assert "varying vec2 vTexcoord;" in pair.fragment
    assert "gl_FragColor" in pair.fragment and "texture2D(" in pair.fragment


def test_glsl450_has_explicit_locations():
    pair = compose(s.material("lambert", "phong"), {"spot": 1}, "glsl450")
    assert "layout(location = 0) in vec3 aPosition;" in pair.vertex
    assert "layout(location = 1) in vec3 aNormal;" in pair.vertex
    # varyings match by location between the stages
    for loc, name in re.findall(r"layout\(location = (\d)\) out vec3 (v\w+);", pair.vertex):
        assert f"layout(location = {loc}) in vec3 {name};" in pair.fragment
    assert [a.location for a in pair.attributes] == [0, 1]


def test_manifest_describes_every_declaration():
    pair = compose(s.material("oren_nayar", "blinn_phong", texture="t.png"), ALL_KINDS, "es300")
    man = pair.manifest
    declared_uniforms = set(re.findall(r"^uniform \w+ (\w+)", pair.vertex + pair.fragment, re.M))
    declared_attributes = set(re.findall(r"^in \w+ (\w+);", pair.vertex, re.M))
    assert {u["name"] for u in man["uniforms"]} == declared_uniforms
    assert {a["name"] for a in man["attributes"]} == declared_attributes
    spot = next(u for u in man["uniforms"] if u["name"] == "uSpotPosition")
    assert spot["space"] == "camera" and spot["array_length"] == 1
    assert "inverse transpose" in next(u for u in man["uniforms"]
                                       if u["name"] == "uMatN")["meaning"]
    assert all(u["meaning"] for u in man["uniforms"] + man["attributes"])
    assert man["key"] == pair.key and man["lights"] == ALL_KINDS
