"""The guard table: fp16-safe mediump values, each guard used and explained."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from shadergen.compose import GUARDS

ROOT = Path(__file__).resolve().parents[2]
SNIPPETS = sorted([*ROOT.glob("lights/*.glsl"), *ROOT.glob("materials/*.glsl"),
                   *ROOT.glob("templates/common*.glsl")])
FP16_MAX = float(np.finfo(np.float16).max)
FP16_TINY = float(np.finfo(np.float16).tiny)  # smallest normal, 6.1e-5
MEDIUMP_RANGE = 2.0 ** 14  # GLSL ES: the least range a mediump float must hold


def mediump(name: str) -> float:
    return float(GUARDS[name][1])


def test_mediump_guard_values_are_fp16_normal_numbers():
    for name, (high, med, why) in GUARDS.items():
        v = float(med)
        assert FP16_TINY <= v <= FP16_MAX, name
        assert abs(float(np.float16(v)) - v) <= 2.0 ** -11 * v, f"{name} rounds in fp16"
        assert np.isfinite(np.float32(float(high))), name
        assert why, name


def test_mediump_guards_keep_their_results_finite_in_fp16():
    with np.errstate(over="raise", under="ignore"):
        # 1 / floor stays finite: the reason a floor exists
        for name in ("MIN_DIVISOR", "MIN_MAGNITUDE", "MIN_DISTANCE"):
            assert np.isfinite(np.float16(1.0) / np.float16(mediump(name))), name
        # GGX: alpha^2 of the floor is still a normal fp16 number (Filament's choice)
        a = np.float16(mediump("MIN_GGX_ALPHA"))
        assert a * a >= FP16_TINY
        # and the peak 1 / (pi alpha^2) fits
        assert np.isfinite(np.float16(1.0) / (np.float16(np.pi) * a * a))
    assert mediump("MAX_EXPONENT") <= MEDIUMP_RANGE
    assert mediump("MAX_VALUE") == FP16_MAX


def test_every_guard_is_used_and_every_use_is_explained():
    used = {name: 0 for name in GUARDS}
    for path in SNIPPETS:
        lines = path.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines):
            code = line.split("//")[0]
            for name in GUARDS:
                if re.search(rf"\b{name}\b", code):
                    used[name] += 1
                    # the comment may head a run of lines guarded for one reason
                    j = i - 1
                    while j >= 0 and any(re.search(rf"\b{n}\b", lines[j].split("//")[0])
                                         for n in GUARDS) and "//" not in lines[j]:
                        j -= 1
                    above = lines[j].strip() if j >= 0 else ""
                    assert "//" in line or above.startswith("//"), (
                        f"{path.name}:{i + 1}: {name} without a comment saying what it prevents")
    assert all(used.values()), [n for n, k in used.items() if not k]


def test_no_snippet_relies_on_isnan():
    for path in SNIPPETS:
        code = "\n".join(line.split("//")[0] for line in path.read_text().splitlines())
        assert "isnan" not in code and "isinf" not in code, path.name


def test_mediump_forms_reach_mediump_pairs_only():
    """``<stem>_mediump.glsl`` replaces its plain file in mediump pairs; the highp
    code keeps the lean form (only the guards fp32 needs)."""
    from shadergen import compose, material

    forms = {p.name.replace("_mediump", ""): p.name for p in SNIPPETS if "_mediump" in p.name}
    assert {"common.glsl", "positional.glsl", "spot.glsl", "cook_torrance.glsl",
            "blinn_phong.glsl", "phong.glsl"} <= set(forms)
    for plain in forms:
        assert any(p.name == plain for p in SNIPPETS), f"{forms[plain]} has no highp form"
    lights = {"positional": 1, "spot": 1}
    for diffuse, specular in (("lambert", "blinn_phong"), ("lambert", "phong"),
                              ("oren_nayar", "cook_torrance")):
        mat = material(diffuse, specular)
        medium = compose(mat, lights, target="es300", precision="mediump").fragment
        high = compose(mat, lights, target="es300").fragment
        for plain, form in forms.items():
            if f"/{plain})" in high:
                assert f"/{form})" in medium and f"/{plain})" not in medium, (plain, specular)
                assert f"/{form})" not in high
