"""The stiff-case catalogue: named inputs where a formula has no value, loses its
precision or overflows, each with the reference limit it must reach and the
reason for its tolerance.

Every case is checked on every target and precision: no NaN and no Inf at all,
and |GPU - reference| <= tolerance at every sample. The tolerance is the one
``tolerance.py`` derives from GLSL's precision rules (inputs' rounding explored
on the float64 reference, each model's own arithmetic, the final sums), plus,
where a case needs more than its inputs' rounding, what it needs: ``Case.extra``
computes it and ``Case.tolerance`` says why. A guard that changes the model (an exponent
floored at 1e-4, an alpha floor) is in the references themselves, as in the shaders.

A case that belongs to one module is that module's (its ``stiff_cases``); those
here combine several: every BRDF of a registry, paired by :func:`pairs`, or the
point lights together. :func:`catalogue` gathers both from a registry. A built-in's
own cases are in own_cases.py (they are the harness's code, which the declarations
below it do not import); the parts cases are built from are in case_parts.py.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from shadergen.errors import UserError
from shadergen.lightset import light
from shadergen.modules import Module
from shadergen.registry import DEFAULT_REGISTRY, Registry

from . import contract
from .budget import Precision
from .case_parts import (LIGHTS, VIEWS, Z, BrdfVariant, Case, all_pairs, brdf_case,
                         brdf_variants, directional, groups_of, looking, pair_material, pairs,
                         pairs_with, unit, zero)
from .inputs import Group, f32
from .own_cases import BUILTIN_CASES


def _scale(s: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] *= s
    return m


def _point_light_case(kind: str, distances: Sequence[float], color: float = 1.0
                      ) -> Callable[[Precision | None, Registry], list[Group]]:
    """Fragments at the origin-facing plane z = -2, the light `d` away along the normal
    (and along a slant); the light's position is rounded to float32 first, so the
    GPU and the reference see the same d."""
    def build(p: Precision | None, registry: Registry) -> list[Group]:
        configs = []
        base = np.array([[0.0, 0.0, -2.0], [0.5, -0.25, -2.0], [-1.0, 0.75, -2.0]])
        for d in distances:
            for slant in (Z, np.array(unit((0.6, 0.0, 0.8)))):
                for fragment in base:
                    position = tuple(f32(fragment + slant * d))
                    if kind == "positional":
                        lt = light("positional", registry=registry, position=position,
                                   color=(color,) * 3)
                    else:
                        lt = light("spot", registry=registry, position=position,
                                   direction=(0.0, 0.0, -1.0), angle_min=30.0,
                                   angle_max=60.0, color=(color,) * 3)
                    configs.append((np.array([fragment]), np.array([Z]), (lt,)))
        mats = [pair_material("lambert", None, "blinn_phong", None, registry),
                pair_material("oren_nayar", None, "cook_torrance", None, registry)]
        return groups_of(mats, configs)
    return build


def _far(p: Precision | None) -> tuple[float, ...]:
    return (300.0,) if p is not None and p.name == "mediump" else (300.0, 1e6)


def _normal_scales(p: Precision | None) -> tuple[float, ...]:
    """Lengths of the vertex normal: the vertex stage (always highp) makes it unit
    length exactly for any finite length, so every precision sees them all."""
    return (1e-20, 1e-16, 1e-6, 1e-3, 1e3, 1e6, 1e16, 1e20)


def shared() -> list[Case]:
    """The cases that combine several modules: every BRDF (all :func:`pairs`), the two
    point lights, lights with BRDFs."""
    grazing = [(1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (-0.6, 0.8, 0.0)]
    below = [unit((1.0, 0.0, -k * 2.0 ** -24)) for k in (1, 4, 64)]
    above = [unit((1.0, 0.0, k * 2.0 ** -24)) for k in (1, 4, 64)]
    return [
        Case("grazing-light", "N = +z, L in the tangent plane (N.L = 0 exactly), 7 views",
             "D = 0 and S = 0: a light at the horizon brings nothing",
             "derived; Phong and Blinn-Phong light only where N.L > 0, so S jumps there "
             "and a rounding of N.L may land on either side: the explored input ball sees "
             "both",
             brdf_case(all_pairs, Z, VIEWS, grazing), expect=zero),
        Case("grazing-light-rounded", "N.L = -2^-24 k and +2^-24 k (k = 1, 4, 64), 7 views",
             "as at N.L = 0, continuously for D; S on either side of its step",
             "derived (the same jump as grazing-light)",
             brdf_case(all_pairs, Z, VIEWS, below + above)),
        Case("grazing-view", "N.V = 0: the eye in the tangent plane, 5 light directions",
             "the formulas' values at N.V = 0 (Oren-Nayar: b L.V; Smith's visibility "
             "0.5 / (N.L alpha))",
             "derived",
             brdf_case(all_pairs, Z, np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
                                               [-0.6, -0.8, 0.0]]), LIGHTS)),
        Case("view-along-normal", "V = N = +z (Oren-Nayar's V - N N.V = 0), 5 lights",
             "Oren-Nayar: gamma = 0, D = a N.L",
             "derived",
             brdf_case(all_pairs, Z, np.array([[0.0, 0.0, 1.0]]), LIGHTS)),
        Case("view-opposite-light", "V = -L (H = L + V = 0), light above and at the horizon",
             "S = 0 (no half vector: nothing is reflected towards V); D as the formulas",
             "derived",
             brdf_case(all_pairs, Z, np.array([[-0.6, 0.0, -0.8], [-1.0, 0.0, 0.0]]),
                       [(0.6, 0.0, 0.8), (1.0, 0.0, 0.0)])),
        Case("highlight-peak-ns-1e4", "N.H = 1 and Rv.L = 1 exactly (L, V mirrored about N), "
             "ns = 1e4",
             "S = norm(ns) x 1",
             "derived: pow's relative error grows with ns (3.3e-7 ns in fp32), and N.H's "
             "rounding is raised to the power ns (ns x 32u relative)",
             brdf_case(lambda r: all_pairs(r, ns=1.0e4), Z, np.array([[-0.6, 0.0, 0.8]]),
                       [(0.6, 0.0, 0.8)])),
        Case("shininess-zero", "ns = 0 at N.H = 1, at N.H = 0 (pow(0, 0)) and at 7 views",
             "S = x^1e-4 where the base x is > 0 (the exponent floor, the shader's and the "
             "reference's), 0 where it is 0 (the lobe's edge)",
             "derived",
             brdf_case(lambda r: all_pairs(r, ns=0.0), Z, VIEWS,
                       [(0.6, 0.0, 0.8), (1.0, 0.0, 0.0), (0.0, 0.6, 0.8)])),
        Case("dot-above-one", "N = L = V along (1, 1, 1)/sqrt 3 and two other float32 unit "
             "vectors, whose dots may round past 1",
             "the value at N.L = N.V = 1",
             "derived",
             lambda p, r: groups_of(all_pairs(r), [
                 (looking(d, [d])[0], looking(d, [d])[1], (directional(d, r),))
                 for d in (unit((1, 1, 1)), unit((1, 2, 3)), unit((-3, 1, 7)))])),
        Case("point-light-at-fragment", "positional and spot light at d = 0 and d = 1e-6",
             "L = 0 at d = 0 (no direction: unlit); at 1e-6 the 1 cm floor: radiance = 1e4 "
             "colour",
             "derived: the position is float32, so toLight = position - P is exact "
             "(Sterbenz: the operands are within a factor 2)",
             lambda p, r: _point_light_case("positional", (0.0, 1e-6))(p, r)
             + _point_light_case("spot", (0.0, 1e-6))(p, r)),
        Case("point-light-far", "positional and spot light at d = 300 (fp16's d^2 overflows "
             "past 256) and, in highp, 1e6 (fp16 holds no 1e6)",
             "radiance = colour / d^2 (1e-12 at 1e6)",
             "derived",
             lambda p, r: _point_light_case("positional", _far(p))(p, r)
             + _point_light_case("spot", _far(p))(p, r)),
        Case("normal-zero", "vNormal = 0", "N = 0: D = 0 and S = 0 (no surface direction)",
             "derived",
             lambda p, r: groups_of(all_pairs(r), [
                 (looking(Z, VIEWS)[0], np.zeros((len(VIEWS), 3)), (directional(L, r),))
                 for L in LIGHTS[:3]]),
             expect=zero),
        Case("normal-unnormalised", "vertex normals of length 1e-20, 1e-16, 1e-6, 1e-3, 1e3, "
             "1e6, 1e16 and 1e20 (a scaled model, a degenerate tangent frame)",
             "the same as the unit normal", "derived",
             lambda p, r: groups_of(all_pairs(r), [
                 (looking(Z, VIEWS)[0], looking(Z, VIEWS)[1] * s, (directional(L, r),))
                 for s in _normal_scales(p) for L in LIGHTS[:3]])),
        Case("hdr-intensity-1e4", "positional light of colour 1e4 at d = 0.5, 0.01, 0.001 "
             "and a directional light of 1e4",
             "radiance up to 1e8 (highp); finite, saturating at 65504 on mediump outputs",
             "derived",
             lambda p, r: _point_light_case("positional", (0.5, 0.01, 0.001), color=1e4)(p, r)
             + groups_of(all_pairs(r), [(looking(Z, VIEWS)[0], looking(Z, VIEWS)[1],
                                         (light("directional", registry=r,
                                                direction=(0.6, 0.0, 0.8),
                                                color=(1e4,) * 3),))])),
        Case("model-scale", "model matrices scaling by 1e-3 and 1e3 (matN scales normals "
             "by the inverse)",
             "the same shading as at scale 1", "derived",
             lambda p, r: [g for s in (1e-3, 1e3) for g in groups_of(
                 all_pairs(r), [(looking(Z, VIEWS)[0] / s, looking(Z, VIEWS)[1],
                                 (directional(L, r),)) for L in LIGHTS[:3]], _scale(s))]),
    ]


def catalogue(registry: Registry = DEFAULT_REGISTRY) -> list[Case]:
    """Every stiff case of ``registry``: the shared ones, then each module's own
    (``stiff_cases``) in the registry's order, all drawn from ``registry``."""
    cases = shared()
    for module in registry.modules():
        own = contract.call(module, "stiff_cases", stiff_cases(module))
        if not isinstance(own, (tuple, list)) or not all(isinstance(c, Case) for c in own):
            raise UserError(f"module {module.name!r}: its stiff_cases gave {own!r:.80}; it "
                            "must give a tuple of shadergen.accuracy.cases.Case")
        cases += tuple(own)
    seen: set[str] = set()
    for c in cases:
        if c.name in seen:
            raise UserError(f"two stiff cases are named {c.name!r} (module stiff_cases "
                            "must not reuse a name)")
        seen.add(c.name)
    return [replace(c, registry=registry) for c in cases]


def stiff_cases(module: type[Module]) -> Callable[[], object]:
    """A module's own stiff cases: the nearest class of its MRO that declares
    ``stiff_cases`` (a user module's), or that is a built-in with cases in
    own_cases.py; none by default."""
    for klass in module.__mro__:
        if "stiff_cases" in vars(klass):
            return getattr(module, "stiff_cases")  # type: ignore[no-any-return]
        own = BUILTIN_CASES.get(klass)
        if own is not None:
            return lambda: own(module)
    return tuple


def by_name(names: Sequence[str] | None = None,
            registry: Registry = DEFAULT_REGISTRY) -> list[Case]:
    cases = catalogue(registry)
    if not names:
        return cases
    known = {c.name: c for c in cases}
    return [known[n] for n in names]


__all__ = ["LIGHTS", "VIEWS", "Z", "BrdfVariant", "Case", "all_pairs", "brdf_case",
           "brdf_variants", "by_name", "catalogue", "directional", "groups_of", "looking",
           "pair_material", "pairs", "pairs_with", "shared", "stiff_cases", "unit", "zero"]
