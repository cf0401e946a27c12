"""The library's constants and the snippets that name them: fp16-safe mediump values,
each guard used and explained, one definition of each function per pair."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from shadergen.glsl import CONSTANTS, CONSTANTS_BY_NAME, PRECISIONS, identifiers, library_dir

ROOT = Path(__file__).resolve().parents[2]
SNIPPETS = sorted([*ROOT.glob("lights/*.glsl"), *ROOT.glob("materials/*.glsl"),
                   *library_dir().glob("*.glsl")])
#: the constants that guard the arithmetic (PI and INV_PI are mathematical constants)
GUARDS = tuple(c.name for c in CONSTANTS if c.name.startswith(("MIN_", "MAX_")))
FP16_MAX = float(np.finfo(np.float16).max)
FP16_TINY = float(np.finfo(np.float16).tiny)  # smallest normal, 6.1e-5
MEDIUMP_RANGE = 2.0 ** 14  # GLSL ES: the least range a mediump float must hold


def mediump(name: str) -> float:
    return float(CONSTANTS_BY_NAME[name].value("mediump"))


def code(path: Path) -> str:
    """The snippet without its comments."""
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", path.read_text(encoding="utf-8"), flags=re.S)


def test_mediump_values_are_fp16_normal_numbers():
    for c in CONSTANTS:
        v = float(c.value("mediump"))
        assert FP16_TINY <= v <= FP16_MAX, c.name
        assert abs(float(np.float16(v)) - v) <= 2.0 ** -11 * v, f"{c.name} rounds in fp16"
        assert np.isfinite(np.float32(float(c.value("highp")))), c.name
        assert c.why, c.name


def test_mediump_guards_keep_their_results_finite_in_fp16():
    with np.errstate(over="raise", under="ignore"):
        # 1 / floor stays finite: the reason a floor exists
        for name in ("MIN_DIVISOR", "MIN_MAGNITUDE", "MIN_DISTANCE"):
            assert np.isfinite(np.float16(1.0) / np.float16(mediump(name))), name
        # GGX: alpha^2 of the floor is still a normal fp16 number (Filament's choice)
        a = np.float16(mediump("MIN_GGX_ALPHA"))
        assert a * a >= FP16_TINY
        # and the peak pi D = 1 / alpha^2 fits
        assert np.isfinite(np.float16(1.0) / (a * a))
    assert mediump("MAX_EXPONENT") <= MEDIUMP_RANGE
    assert mediump("MAX_VALUE") == FP16_MAX


def test_highp_max_exponent_is_the_parameters_bound():
    """The snippets clamp ns to [MIN_EXPONENT, MAX_EXPONENT] in both precisions: in highp
    that is max(ns, MIN_EXPONENT) because no ns exceeds the highp value."""
    from shadergen.materials import BlinnPhong, Phong

    for module in (Phong, BlinnPhong):
        assert module.params_by_name()["ns"].high == float(
            CONSTANTS_BY_NAME["MAX_EXPONENT"].value("highp"))


def _explanation(lines: list[str], i: int) -> str:
    """The comment that explains line ``i``: its own, else the comment lines heading the
    run of code lines that line ``i`` ends (within one function: no blank line, no
    closing brace; a function's header comment heads its first lines)."""
    if "//" in lines[i]:
        return lines[i].partition("//")[2]
    j = i - 1
    while j >= 0 and lines[j].strip() and not lines[j].strip().startswith(("//", "}")):
        j -= 1
    block = []
    while j >= 0 and lines[j].strip().startswith("//"):
        block.append(lines[j])
        j -= 1
    return " ".join(reversed(block))


def test_every_guard_is_used_and_every_use_is_explained():
    used = {name: 0 for name in GUARDS}
    for path in SNIPPETS:
        lines = path.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines):
            text = line.split("//")[0]
            for name in GUARDS:
                if re.search(rf"\b{name}\b", text):
                    used[name] += 1
                    why = _explanation(lines, i)
                    # the comment names the guard or the max/min/clamp that applies it
                    assert re.search(rf"\b({name}|max|min|clamp)\b", why), (
                        f"{path.name}:{i + 1}: {name} without a comment saying what it prevents")
    assert all(used.values()), [n for n, k in used.items() if not k]


def test_no_snippet_relies_on_isnan():
    for path in SNIPPETS:
        text = code(path)
        assert "isnan" not in text and "isinf" not in text, path.name


def test_snippets_name_pi_from_the_library():
    for path in SNIPPETS:
        text = code(path)
        assert not re.search(r"3\.1415|0\.3183|0\.0397", text), f"{path.name}: a pi literal"


def test_snippets_hold_no_maintainer_notes():
    """Comments say what the code does and what each guard prevents; timings, drivers
    and how main() uses a function belong in the docs."""
    notes = re.compile(r"llvmpipe|\bMesa\b|BENCHMARKS|faster|slower|main\(\)|highp|mediump",
                       re.I)
    for path in SNIPPETS:
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            comment = line.partition("//")[2]
            assert not notes.search(comment), f"{path.name}:{n}: {comment.strip()}"


_DEFINITION = re.compile(r"^(?:struct\s+(\w+)|\w+\s+(\w+)\s*\([^;{]*\)\s*(?:\{|$))", re.M)


def definitions(source: str) -> list[str]:
    """The functions and structs a GLSL source defines at the top level."""
    source = re.sub(r"//[^\n]*|/\*.*?\*/", "", source, flags=re.S)
    return [a or b for a, b in _DEFINITION.findall(source)]


def _snippet_sets(precision: str):  # type: ignore[no-untyped-def]
    """(module, files of one option set) for every built-in module and option."""
    from shadergen.registry import DEFAULT_REGISTRY
    from shadergen.snippet_check import snippet_sets

    tables = (DEFAULT_REGISTRY.light_forms(), DEFAULT_REGISTRY.diffuse, DEFAULT_REGISTRY.specular,
              DEFAULT_REGISTRY.quantizers)
    for table in tables:
        for module in table.values():
            for paths in snippet_sets(module, precision):
                yield module, paths


def test_each_pair_defines_each_function_once():
    """``X_<precision>.glsl`` adds to ``X.glsl``: it holds only the functions that
    ``X.glsl`` leaves out, and never reaches a pair of the other precision."""
    for precision in PRECISIONS:
        other = [p for p in PRECISIONS if p != precision]
        for module, paths in _snippet_sets(precision):
            names = [n for path in paths for n in definitions(path.read_text(encoding="utf-8"))]
            assert len(names) == len(set(names)), (module.name, precision, names)
            for path in paths:
                assert not any(path.stem.endswith(f"_{p}") for p in other), (precision, path)


def test_a_precision_form_is_code_that_differs():
    """A ``_mediump`` (or ``_highp``) file exists only for a function whose code, not
    just its guard values, differs: its shared file does not define that function."""
    for path in SNIPPETS:
        for p in PRECISIONS:
            if not path.stem.endswith(f"_{p}"):
                continue
            shared = path.with_name(path.name.replace(f"_{p}.glsl", ".glsl"))
            if path.parent == library_dir():
                # a library helper's form replaces the helper (shadergen.glsl.helper_path)
                assert shared.is_file(), path.name
                continue
            if shared.is_file():
                both = set(definitions(shared.read_text(encoding="utf-8"))) & set(
                    definitions(path.read_text(encoding="utf-8")))
                assert not both, (path.name, both)


def test_snippet_library_names_are_declared():
    """Every library constant a snippet names is one the library defines."""
    names = {c.name for c in CONSTANTS}
    for path in SNIPPETS:
        for ident in identifiers(path.read_text(encoding="utf-8")):
            if re.fullmatch(r"(MIN|MAX)_[A-Z_]+|PI|INV_PI", ident):
                assert ident in names, (path.name, ident)
