"""The composer: material structure x light counts x target -> one GLSL pair.

``spec`` makes the key, ``plan`` works out what the spec needs, ``interface`` its
attributes, varyings and uniforms, ``fragment`` the fragment code as data; the
templates spell it, and ``pair`` holds the result and its manifest. A pair is a
pure function of its spec, so each registry caches pairs by key.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..api_checks import (check_bool_argument, check_precision_argument, check_registry_argument,
                          check_target_argument)
from ..errors import unknown_name
from ..lightset import Light, LightSet, LightsLike, check_lights_argument, counts_of
from ..material import Material, MaterialStructure, check_material_argument
from ..modules import Need
from ..registry import DEFAULT_REGISTRY, Registry
from ..targets import DEFAULT_TARGET, PRECISIONS, get_target
from ..templating import read_snippet, render
from ..glsl import library_for
from ..output import EXPOSURE_UNIFORM, Output, check_output, template_stage
from ..version import __version__
from .defaults import defaults
from .fragment import fragment
from .interface import Interface, Variable, interface
from . import light_budget, limits
from .forms import form_of, parse_form
from .pair import ShaderPair
from .plan import Plan, plan
from .spec import PairSpec, pair_name, spec_of

#: GLSL ES 1.00's extension for dFdx and dFdy (WebGL1's OES_standard_derivatives)
DERIVATIVES = "GL_OES_standard_derivatives"

__all__ = ["Interface", "PairSpec", "Plan", "ShaderPair", "Variable", "cache_size",
           "clear_cache", "compose", "compose_spec", "describe_counts", "spec_of"]


def compose(
    material: Material | MaterialStructure,
    lights: LightsLike,
    target: str = DEFAULT_TARGET,
    precision: str = "highp",
    registry: Registry | None = None,
    light_loops: bool | None = None,
    allow_over_limits: bool = False,
    light_form: str = "auto",
    output: Output | None = None,
) -> ShaderPair:
    """The GLSL pair of ``material`` under ``lights``, cached by structural key.

    ``lights`` may be a LightSet, a list of lights, or counts such as
    ``{"directional": 1, "spot": 2}``: values never change the source. ``light_form``
    says how two or more lights of a kind are written (the same image in each):
    ``unrolled``, one block each; ``loops``, one ``for`` loop over their uniform
    arrays; ``loopsK``, a loop whose body handles K of them; ``auto`` (the default)
    picks by cost (shadergen/compose/forms.py: unrolled while the driver's compile
    stays short, then a partial unroll). ``light_loops`` is the older spelling:
    True is ``loops``, False ``unrolled``.
    ``registry`` defaults to the material's own (the default registry for a bare
    structure).

    A pair that needs more uniform vectors, varyings, attributes or samplers than its
    target guarantees (GLSL ES 1.00 Appendix A's counting, shadergen/compose/limits.py)
    is refused with a UserError naming the count, the limit and a remedy, unless
    ``allow_over_limits`` (for a device known to offer more). Light counts no target
    can hold are refused before anything is composed.

    ``output`` (docs/output.md): the output stage of a pair for the screen (exposure,
    tone map, encoding); its tone map and encoding are in the key, its exposure is the
    uniform ``uExposure``. None (the default): no stage, the pair writes linear
    unclamped radiance (for a float target or a later pass)."""
    output = check_output(output)
    name = parse_form(light_form)
    allow_over_limits = check_bool_argument(allow_over_limits, "allow_over_limits")  # "no" is true
    if light_loops is not None:
        name = "loops" if check_bool_argument(light_loops, "light_loops") else "unrolled"
    material, lights, target, precision, registry = _checked_arguments(
        material, lights, target, precision, registry)
    if registry is None:
        registry = material.registry if isinstance(material, Material) else DEFAULT_REGISTRY
    get_target(target)
    if precision not in PRECISIONS:
        raise unknown_name("precision", precision, PRECISIONS)
    structure = material.structure if isinstance(material, Material) else material
    loops, step = form_of(name, structure, counts_of(lights, registry), target, registry)
    return compose_spec(spec_of(material, lights, target, precision, registry, loops, step,
                                output.form if output else None),
                        registry, allow_over_limits)


def _checked_arguments(material: object, lights: object, target: object, precision: object,
                       registry: object) -> tuple[Material | MaterialStructure,
                                                  LightSet | tuple[Light, ...] | dict[str, int],
                                                  str, str, Registry | None]:
    """Every argument of compose(), checked in order, as compose reads them."""
    material = check_material_argument(material)
    registry = check_registry_argument(registry)
    reg = registry if registry is not None else getattr(material, "registry", None)
    return (material, check_lights_argument(lights, reg), check_target_argument(target),
            check_precision_argument(precision), registry)


def compose_spec(spec: PairSpec, registry: Registry = DEFAULT_REGISTRY,
                 allow_over_limits: bool = False) -> ShaderPair:
    allow_over_limits = check_bool_argument(allow_over_limits, "allow_over_limits")
    pair = registry.cached(spec.key)
    if pair is None:
        # before composing: light counts no target holds spend no memory
        lit = spec.material.diffuse is not None or spec.material.specular is not None
        light_budget.check_light_counts(spec.lights, registry, spec.target, allow_over_limits,
                                        lit)
        pair = _compose(plan(spec, registry), registry)
        registry.remember(pair)
    if not allow_over_limits and any(b["used"] > b["guaranteed"] for b in pair.limits.values()):
        limits.check_limits(_interface_of(pair), spec.target, _short_title(pair.title))
    return pair


def _short_title(title: str) -> str:
    """``Lambert diffuse; lights: 4 spot`` -> ``Lambert diffuse under 4 spot``."""
    return title.replace("; lights: ", " under ")


def _interface_of(pair: ShaderPair) -> Interface:
    return Interface(pair.attributes, pair.varyings,
                     tuple(u for u in pair.uniforms if u.stage == "vertex"),
                     tuple(u for u in pair.uniforms if u.stage == "fragment"))


def clear_cache(registry: Registry | None = DEFAULT_REGISTRY) -> None:
    (check_registry_argument(registry, "clear_cache(registry)") or DEFAULT_REGISTRY).pairs.clear()


def cache_size(registry: Registry = DEFAULT_REGISTRY) -> int:
    return len(registry.pairs)


def _title(p: Plan) -> str:
    m = p.spec.material
    parts = [f"{mod.title} {mod.role}" for mod in p.terms]
    if p.quantizer:
        parts.append(p.quantizer.title)
    if m.kd_source != "uniform":
        parts.append(f"Kd from {m.kd_source}")
    parts += [f"{name.replace('_', '-')} map" + (" (mesh tangents)" if name == "normal"
                                                  and p.tangent_frame else "")
              for name in p.maps]
    lights = ", ".join(f"{count} {mod.name}" for mod, count in p.lights)
    return f"{' + '.join(parts) or 'no BRDF'}; lights: {lights}"


def _output_stage(p: Plan, io: Interface) -> tuple[Interface, dict[str, Any] | None]:
    """The output stage's uniform after the pair's own, and what the template spells."""
    stage = template_stage(p.spec.output)
    if stage is None:
        return io, None
    exposure = Variable(EXPOSURE_UNIFORM, "float", "exposure: the linear scale on the "
                        "radiance before tone mapping (1: as shaded)", stage="fragment",
                        param=("output", "exposure"),
                        feed={"source": "output", "field": "exposure", "how": "value"})
    return Interface(io.attributes, io.varyings, io.vertex_uniforms,
                     (*io.fragment_uniforms, exposure)), stage


def _compose(p: Plan, registry: Registry) -> ShaderPair:
    t = get_target(p.spec.target)
    own = interface(p)
    io, stage = _output_stage(p, own)
    f = fragment(p, stage["sources"] if stage else ())
    title = _title(p)
    common = {
        "version_line": t.version_line,
        "es": t.es,
        "legacy": t.legacy,
        "locations": t.locations,
        "precision": p.spec.precision,
        "title": title,
        "key": p.spec.key,
        "generator": f"shadergen {__version__}",
        "varyings": io.varyings,
    }
    varying_names = {v.name for v in io.varyings}
    vertex = render("vertex.glsl.j2", {
        **common,
        "attributes": io.attributes,
        "uniforms": io.vertex_uniforms,
        "varying_names": varying_names,
        # normals and tangents leave the vertex stage unit length, exactly, whatever
        # the model's scale
        "library": library_for(["unitVector" if varying_names & {"vNormal", "vTangent",
                                                                  "vBitangent"}
                                else ""], "highp"),
        "read": read_snippet,
    })
    # ES 1.00 has dFdx behind an extension: a normal map in the derivatives' frame needs it
    extensions = (DERIVATIVES,) if t.legacy and "normal" in p.maps and not p.tangent_frame \
        else ()
    frag = render("fragment.glsl.j2", {
        **common,
        "uniforms": io.fragment_uniforms,
        "f": f,
        "read": read_snippet,
        "needs_normal": Need.N in p.needs,
        "double_sided": p.spec.material.double_sided,
        "needs_view": Need.V in p.needs,
        "needs_tangent": Need.TANGENT in p.needs,
        "ka": "Ka" if "emissive" in p.maps else "uKa",
        "inputs": (),  # main reads its inputs from the varyings and uniforms
        "output": stage,
        "extensions": extensions,
    })
    options = {role: dict(mod.resolve_options(None))
               for role, mod in (("diffuse", p.diffuse), ("specular", p.specular)) if mod}
    return ShaderPair(p.spec, pair_name(p.spec, registry), vertex, frag, io.attributes,
                      io.varyings, io.uniforms, title, f.library.constants,
                      {**defaults(p, own), **({EXPOSURE_UNIFORM: 1.0} if stage else {})},
                      options,
                      {role: mod.departures for role, mod in (("diffuse", p.diffuse),
                                                              ("specular", p.specular)) if mod},
                      limits.limits(io, t), _light_kinds(p), extensions)


def _light_kinds(p: Plan) -> dict[str, dict[str, Any]]:
    """The manifest's ``light_kinds``: each light of the pair by its spelling, with its
    kind and its options (the area lights' approximation), as a term's model and
    options."""
    return {mod.name: {"kind": mod.kind_name(), "options": dict(mod.chosen_options()),
                       "default_options": dict(mod.resolve_options(None))}
            for mod, _ in p.lights}


def describe_counts(counts: Mapping[str, int]) -> str:
    return ", ".join(f"{n} {k}" for k, n in counts.items())
