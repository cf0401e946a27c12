"""Every module through glslang on every target, linked and drawn in GL: the fast tier's
check of each module.

`validate --all` (tests/test_cli.py, full tier) walks the whole variant matrix: every
structure x light subset x target, about 45,000 pairs. A change to one snippet needs far
fewer to be caught: each diffuse and specular model in each of its formula variants, each
toon quantizer, each light kind in each of its forms (an area light's approximations)
alone and in its loop form, on each target and, on the ES targets, in mediump too. This is that set: every module is in at least one composed pair
that glslang compiles, and the pairs are derived from the registry, so a new module is in
it without a change here.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Iterator
from importlib import resources

import fastjsonschema
import numpy as np
import pytest

import shadergen as s
from shadergen.accuracy.inputs import Group
from shadergen.accuracy.probe import ProbeCache

from shadergen.compose import PairSpec, ShaderPair, compose_spec
from shadergen.glslang import validate_sources
from shadergen.material import MaterialStructure
from shadergen.matrix import TermChoice, term_choices
from shadergen.registry import DEFAULT_REGISTRY, Registry
from shadergen.targets import DEFAULT_TARGET, TARGETS, get_target


def _default(table: dict, name: str) -> TermChoice:
    """``name`` in its default variants, as the matrix spells a term."""
    return next(c for c in term_choices(table, with_variants=False) if c and c[0] == name)


def _structures(r: Registry) -> Iterator[MaterialStructure]:
    """Each BRDF model in each of its variants alone (the other term a plain partner), and
    each toon quantizer on a Lambert + Phong material."""
    lambert, phong = _default(r.diffuse, "lambert"), _default(r.specular, "phong")
    for diffuse in term_choices(r.diffuse):
        if diffuse is not None:
            yield MaterialStructure(diffuse, None, None, "uniform")
    for specular in term_choices(r.specular):
        if specular is not None:
            yield MaterialStructure(lambert, specular, None, "uniform")
    for quantizer in r.quantizers:
        yield MaterialStructure(lambert, phong, quantizer, "uniform")


def specs(r: Registry = DEFAULT_REGISTRY) -> Iterator[PairSpec]:
    """The set, on every target and precision: each structure under one directional
    light; a Lambert + Blinn-Phong material under each light kind, one light and three
    lights in one loop."""
    plain = MaterialStructure(_default(r.diffuse, "lambert"), _default(r.specular, "blinn_phong"),
                              None, "uniform")
    for target in sorted(TARGETS):
        for precision in ("highp", "mediump") if get_target(target).es else ("highp",):
            for structure in _structures(r):
                yield PairSpec(structure, (("directional", 1),), target, precision)
            for kind in r.light_forms():
                yield PairSpec(plain, ((kind, 1),), target, precision)
                yield PairSpec(plain, ((kind, 3),), target, precision, True)


def failures(pairs: list[ShaderPair]) -> list[str]:
    """The names of the sources glslang rejects, with its first message."""
    sources = [(f"{p.name}.{stage}", text) for p in pairs
               for stage, text in (("vert", p.vertex), ("frag", p.fragment))]
    return [f"{r.path}: {r.messages.strip().splitlines()[0] if r.messages.strip() else ''}"
            for r in validate_sources(sources) if not r.ok]


@pytest.fixture(scope="module")
def pairs() -> list[ShaderPair]:
    return [compose_spec(spec, allow_over_limits=True) for spec in specs()]


def test_every_module_compiles_on_every_target(pairs):
    assert not failures(pairs)
    # every module is in the set: each light kind, each model in each variant, each
    # quantizer (counted from the registry, so a new module is in the count too)
    r = DEFAULT_REGISTRY
    assert {kind for p in pairs for kind, _ in p.spec.lights} == set(r.light_forms())
    structures = {p.spec.material for p in pairs}
    assert {s.diffuse for s in structures} - {None} == set(term_choices(r.diffuse)) - {None}
    assert {s.specular for s in structures} - {None} == set(term_choices(r.specular)) - {None}
    assert {s.quantizer for s in structures} - {None} == set(r.quantizers)
    per_target = len(list(_structures(r))) + 2 * len(r.light_forms())
    assert len(pairs) == per_target * sum(1 + get_target(t).es for t in TARGETS)


def test_a_broken_pair_is_reported(pairs):
    """Sabotage: one pair's fragment with its first ``return`` misspelt is rejected, and
    named (the check reads glslang's verdict, not only its exit status)."""
    pair = next(p for p in pairs if p.spec.precision == "highp")
    broken = pair.fragment.replace("return", "retrun", 1)
    assert broken != pair.fragment
    found = failures([_with_fragment(pair, broken)])
    assert len(found) == 1 and found[0].startswith(f"{pair.name}.frag"), found


def _with_fragment(pair: ShaderPair, fragment: str) -> ShaderPair:
    return dataclasses.replace(pair, fragment=fragment)


def test_every_declaration_of_the_set_is_active(gl, pairs):
    """Leave-out, checked by the driver on the default target's share of the set (the whole
    matrix on every target: tests/test_leave_out_gl.py, full tier): every uniform and
    attribute a pair declares is active once linked, and the manifest lists them all."""
    checked, problems = 0, []
    for pair in (p for p in pairs if p.spec.target == DEFAULT_TARGET):
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        try:
            active = set(program)
        finally:
            program.release()
        declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        if declared != active:
            problems.append(f"{pair.name}: {sorted(declared ^ active)}")
        checked += 1
    assert not problems, "\n".join(problems[:20])
    assert checked == len(pairs) // sum(1 + get_target(t).es for t in TARGETS)


def test_every_manifest_of_the_set_follows_the_schema(pairs):
    schema = json.loads(resources.files("shadergen").joinpath("manifest.schema.json")
                        .read_text(encoding="utf-8"))
    validate = fastjsonschema.compile(schema)
    for pair in pairs:
        validate(json.loads(pair.manifest_json()))


def test_every_light_kind_and_brdf_draws_light(gl):
    """A GL draw per light kind (under Lambert + Blinn-Phong) and per BRDF model in each of
    its variants (under a directional light), default values, on the default target:
    every output finite and not negative, and some of it lit (a module whose radiance
    came out 0 or NaN everywhere fails here)."""
    r = DEFAULT_REGISTRY
    rng = np.random.default_rng(7)
    P = rng.uniform((-2.0, -2.0, -4.0), (2.0, 2.0, -1.0), size=(256, 3))
    N = rng.normal(size=(256, 3))
    N[:, 2] = np.abs(N[:, 2])  # towards the camera (at the origin, looking down -z)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    plain = s.material("lambert", "blinn_phong")
    groups = [Group(P, N, plain, (s.light(kind),)) for kind in r.light_forms()
              if kind != "ambient"]
    groups += [Group(P, N, s.material(*terms), (s.light("directional"),))
               for terms in _brdf_terms(r)]
    cache = ProbeCache(gl)
    for group, out in zip(groups, cache.evaluate(groups, DEFAULT_TARGET, "highp")):
        name = cache.pair(group, DEFAULT_TARGET, "highp").name
        assert np.all(np.isfinite(out)) and np.all(out >= 0.0), name
        assert np.count_nonzero(out.max(axis=1) > 0.0) > 0, f"{name}: drew no light"


def _brdf_terms(r: Registry) -> Iterator[tuple[str | None, str | None]]:
    yield from ((d, None) for d in r.diffuse)
    yield from (("lambert", sp) for sp in r.specular)
