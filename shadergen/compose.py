"""The composer: material structure × light counts × target -> one GLSL pair.

Requirements propagate backwards from the terms used (DESIGN.md's leave-out
table): a pair declares only the attributes, varyings, uniforms and code its
material and light kinds read. The result is a pure function of the
structure, so it is cached by a key computed from the structure, never from text.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from . import __version__
from .errors import UserError, unknown_name
from .lightset import LightCounts, LightsLike, counts_of
from .material import Material, MaterialStructure
from .modules import BrdfModule, LightModule, Module, Need, QuantizerModule, camel
from .registry import DEFAULT_REGISTRY, Registry
from .targets import DEFAULT_TARGET, PRECISIONS, Target, get_target
from .templating import read_snippet, render, templates_dir

#: guard constants, declared in a pair only when one of its snippets uses them:
#: name -> (highp value, mediump value, what it prevents)
GUARDS: dict[str, tuple[str, str, str]] = {
    "MIN_MAGNITUDE": ("1.0e-15", "6.2e-5",
                      ("length (mediump: largest component) below which a vector counts as "
                       "zero (normalize(0) is NaN); fp16's smallest normal is 6.1e-5")),
    "MIN_DISTANCE": ("0.01", "0.01", "a light is never nearer than 1 cm: 1/d^2 stays finite"),
    "MIN_DIVISOR": ("1.0e-12", "6.2e-5", "floor of a divisor that may reach 0 (0/0 is NaN)"),
    "MIN_EXPONENT": ("1.0e-4", "1.0e-4", "pow(x, 0) is undefined at x = 0 (GLSL spec)"),
    "MAX_EXPONENT": ("1.0e6", "16384.0",
                     ("largest exponent: fp16 holds no 1e6 (mediump's sure range is 2^14) "
                      "and pow(1, inf) is NaN")),
    "MIN_GGX_ALPHA": ("0.002025", "0.007921",
                      "GGX alpha floor (Filament): alpha = 0 makes D = 0/0; fp16 needs more"),
    "MAX_VALUE": ("3.4e38", "65504.0",
                  ("largest float: an overflow stops there, so a product with 0 stays 0 "
                   "(inf * 0 is NaN)")),
}

#: what each fragment quantity is called inside shade() and main()
ARGUMENT = {Need.N: "N", Need.TANGENT: "T", Need.L: "L", Need.V: "V", Need.H: "H",
            Need.POSITION: "vPosition", Need.TEXCOORD: "vTexcoord"}
ARGUMENT_ORDER = (Need.N, Need.TANGENT, Need.L, Need.V, Need.H, Need.POSITION, Need.TEXCOORD)

_IDENT = re.compile(r"\b[A-Z][A-Z0-9_]+\b")


@dataclass(frozen=True)
class Variable:
    """An attribute or uniform of a pair, as the manifest describes it."""

    name: str
    glsl_type: str
    meaning: str
    space: str = ""
    #: values per light for a light uniform (the manifest's array_length), 0 otherwise;
    #: a kind with a single light declares a plain uniform, not an array of one: the
    #: index costs an instruction (SPIR-V OpAccessChain) and GL binds both by the bare name
    array: int = 0
    location: int | None = None
    source: str = ""  # which light or material field feeds it

    def declaration(self) -> str:
        return f"{self.glsl_type} {self.name}" + (f"[{self.array}]" if self.array > 1 else "")


@dataclass(frozen=True)
class PairSpec:
    """Everything that decides the GLSL text: this, and only this, makes the key."""

    material: MaterialStructure
    lights: LightCounts
    target: str
    precision: str
    #: a ``for`` loop over the lights of a kind (two or more) instead of one block each
    light_loops: bool = False
    #: "" when every module is a built-in; otherwise a digest of the other modules'
    #: classes and snippet files, so that two registries' same-named modules (or a
    #: module re-declared with new GLSL) never share a key, nor a runtime program
    modules: str = ""

    @property
    def key(self) -> str:
        fields = asdict(self)
        # fields at their defaults are left out: the built-ins' unrolled pairs keep
        # the keys they had before these fields existed
        if not self.light_loops:
            del fields["light_loops"]
        if not self.modules:
            del fields["modules"]
        canonical = json.dumps(fields, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canonical.encode()).hexdigest()[:16]

    @property
    def name(self) -> str:
        m = self.material
        terms = [_term_name(m.diffuse, "diffuse"), _term_name(m.specular, "specular")]
        if m.quantizer:
            terms.append(m.quantizer)
        if m.kd_source != "uniform":
            terms.append(f"kd{m.kd_source}")
        lights = "+".join(f"{kind}{count}" for kind, count in self.lights)
        precision = "" if self.precision == "highp" else f"-{self.precision}"
        loops = "-loops" if self.light_loops else ""
        return f"{'+'.join(terms)}__{lights}__{self.target}{precision}{loops}"


def _term_name(term: tuple[str, tuple[tuple[str, str], ...]] | None, role: str) -> str:
    """``cook_torrance`` or, with non-default formula variants, ``cook_torrance-exact``."""
    if term is None:
        return f"no{role}"
    name, options = term
    table = DEFAULT_REGISTRY.diffuse if role == "diffuse" else DEFAULT_REGISTRY.specular
    module = table.get(name)
    defaults = dict(module.resolve_options(None)) if module is not None else {}
    extra = [option for axis, option in options if defaults.get(axis) != option]
    return "-".join([name, *extra])


@dataclass(frozen=True)
class ShaderPair:
    spec: PairSpec
    vertex: str
    fragment: str
    attributes: tuple[Variable, ...]
    uniforms: tuple[Variable, ...]
    title: str

    @property
    def key(self) -> str:
        return self.spec.key

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def target(self) -> Target:
        return get_target(self.spec.target)

    @property
    def manifest(self) -> dict[str, Any]:
        """What a program in another language needs to bind the pair."""
        def entry(v: Variable) -> dict[str, Any]:
            out: dict[str, Any] = {"name": v.name, "type": v.glsl_type, "meaning": v.meaning}
            if v.space:
                out["space"] = v.space
            if v.array:
                out["array_length"] = v.array
            if v.location is not None:
                out["location"] = v.location
            if v.source:
                out["source"] = v.source
            return out

        m = self.spec.material
        return {
            "shadergen": __version__,
            "name": self.name,
            "key": self.key,
            "title": self.title,
            "target": self.spec.target,
            "precision": self.spec.precision,
            "material": {
                "diffuse": _term_json(m.diffuse),
                "specular": _term_json(m.specular),
                "quantizer": m.quantizer,
                "kd_source": m.kd_source,
            },
            "lights": {kind: count for kind, count in self.spec.lights},
            "light_loops": self.spec.light_loops,
            "conventions": {
                "space": "all lighting in camera space; V = -normalize(position)",
                "matrices": "column-major, as glUniformMatrix with transpose = false",
                "fragment_output": "linear RGB, not clamped (HDR)",
                "light_uniforms": "one value per light (array_length); a kind with one "
                                  "light declares a plain uniform: bind by the bare name",
            },
            "attributes": [entry(v) for v in self.attributes],
            "uniforms": [entry(v) for v in self.uniforms],
        }

    def manifest_json(self) -> str:
        return json.dumps(self.manifest, indent=2) + "\n"


def _term_json(term: tuple[str, tuple[tuple[str, str], ...]] | None) -> dict[str, Any] | None:
    if term is None:
        return None
    return {"model": term[0], "options": dict(term[1])}


_CACHE: OrderedDict[str, ShaderPair] = OrderedDict()
_CACHE_SIZE = 512


def compose(
    material: Material | MaterialStructure,
    lights: LightsLike,
    target: str = DEFAULT_TARGET,
    precision: str = "highp",
    registry: Registry | None = None,
    light_loops: bool = False,
) -> ShaderPair:
    """The GLSL pair of ``material`` under ``lights``, cached by structural key.

    ``lights`` may be a LightSet, a list of lights, or counts such as
    ``{"directional": 1, "spot": 2}``: values never change the source.

    Two or more lights of a kind are unrolled, one block each, unless
    ``light_loops``: then one ``for`` loop runs over their uniform arrays. The loop
    is smaller code (SPIR-V, WebGL's source limits) and the same image; unrolled is
    the default because it runs faster (BENCHMARKS.md: 0.63 of the loop's frame time
    for 8 lights under Cook-Torrance on llvmpipe).
    """
    if registry is None:
        registry = material.registry if isinstance(material, Material) else DEFAULT_REGISTRY
    get_target(target)
    if precision not in PRECISIONS:
        raise unknown_name("precision", precision, PRECISIONS)
    structure = material.structure if isinstance(material, Material) else material
    counts = counts_of(lights, registry)
    spec = PairSpec(structure, counts, target, precision,
                    light_loops and _has_loop(structure, counts, registry),
                    _modules_digest(structure, counts, registry))
    key = spec.key
    cached = _CACHE.get(key)
    if cached is not None and registry is DEFAULT_REGISTRY:
        _CACHE.move_to_end(key)
        return cached
    pair = _Composer(spec, registry).pair()
    if registry is DEFAULT_REGISTRY:
        _CACHE[key] = pair
        if len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    return pair


def clear_cache() -> None:
    _CACHE.clear()


def cache_size() -> int:
    return len(_CACHE)


@dataclass
class _Snippet:
    title: str
    origin: str
    source: str


class _Composer:
    """Works out what a spec needs, then fills the two templates."""

    def __init__(self, spec: PairSpec, registry: Registry) -> None:
        self.spec = spec
        self.target = get_target(spec.target)
        m = spec.material
        self.diffuse = registry.brdf("diffuse", m.diffuse[0]) if m.diffuse else None
        self.specular = registry.brdf("specular", m.specular[0]) if m.specular else None
        self.diffuse_options = m.diffuse[1] if m.diffuse else ()
        self.specular_options = m.specular[1] if m.specular else ()
        self.quantizer = registry.quantizer(m.quantizer) if m.quantizer else None
        self.lights: list[tuple[type[LightModule], int]] = [
            (registry.light(kind), count) for kind, count in spec.lights]
        self.ambient = [(mod, n) for mod, n in self.lights if mod.ambient]
        self.incident = [(mod, n) for mod, n in self.lights if not mod.ambient]
        self.terms: list[type[BrdfModule]] = [t for t in (self.diffuse, self.specular) if t]
        if not spec.lights:
            raise UserError("the light set is empty: add at least one light")
        #: some light reaches a BRDF: only then are N, L and the BRDF code needed
        self.lit = bool(self.incident and self.terms)
        if not self.lit and not self.ambient:
            raise UserError(self._unlit_message())
        self.needs = self._needs()

    def _unlit_message(self) -> str:
        kinds = ", ".join(kind for kind, _ in self.spec.lights)
        return (f"nothing would be lit: the material has no diffuse or specular term for the "
                f"lights ({kinds}) and there is no ambient light")

    def _needs(self) -> set[Need]:
        needs: set[Need] = set()
        for mod, _ in self.ambient:
            needs |= mod.needs
        if self.lit:
            needs |= {Need.N, Need.L}
            for mod in self.terms:
                needs |= mod.needs
            for mod, _ in self.incident:
                needs |= mod.needs
            if self.quantizer:
                needs |= self.quantizer.needs
            if self.diffuse and self.spec.material.kd_source == "texture":
                needs.add(Need.TEXCOORD)
        if Need.H in needs:
            needs |= {Need.L, Need.V}
        if Need.V in needs:
            needs.add(Need.POSITION)
        return needs

    # -- interface --------------------------------------------------------

    @property
    def uses_kd(self) -> bool:
        return self.lit and self.diffuse is not None

    def attributes(self) -> list[Variable]:
        kd = self.spec.material.kd_source
        rows = [("aPosition", "vec3", "vertex position", "object", True),
                ("aNormal", "vec3", "vertex normal", "object", Need.N in self.needs),
                ("aTexcoord", "vec2", "texture coordinates", "", Need.TEXCOORD in self.needs),
                ("aColor", "vec3", "vertex colour, used as Kd (linear RGB)", "",
                 self.uses_kd and kd == "vertex"),
                ("aTangent", "vec3", "vertex tangent", "object", Need.TANGENT in self.needs)]
        used = [r for r in rows if r[4]]
        loc = self.target.locations
        return [Variable(n, t, m, s, location=i if loc else None)
                for i, (n, t, m, s, _) in enumerate(used)]

    def varyings(self) -> list[Variable]:
        rows = [("vPosition", "vec3", "fragment position", "camera", Need.POSITION in self.needs),
                ("vNormal", "vec3", "normal (not unit length)", "camera", Need.N in self.needs),
                ("vTexcoord", "vec2", "texture coordinates", "", Need.TEXCOORD in self.needs),
                ("vColor", "vec3", "vertex colour", "",
                 self.uses_kd and self.spec.material.kd_source == "vertex"),
                ("vTangent", "vec3", "tangent (not unit length)", "camera", Need.TANGENT in self.needs)]
        used = [r for r in rows if r[4]]
        loc = self.target.locations
        return [Variable(n, t, m, s, location=i if loc else None)
                for i, (n, t, m, s, _) in enumerate(used)]

    def vertex_uniforms(self) -> list[Variable]:
        out = [Variable("uMatP", "mat4", "projection matrix matP", source="camera"),
               Variable("uMatVM", "mat4", "model-view matrix matVM = matV * matM",
                        source="camera, object")]
        if Need.N in self.needs:
            out.append(Variable("uMatN", "mat3",
                                "normal matrix: inverse transpose of the upper-left 3x3 of matVM",
                                source="camera, object"))
        return out

    def fragment_uniforms(self) -> list[Variable]:
        out: list[Variable] = []
        kd = self.spec.material.kd_source
        if self.ambient:
            out.append(Variable("uKa", "vec3", "ambient colour Ka (linear RGB)",
                                source="material.ka"))
        if self.uses_kd and kd == "uniform":
            out.append(Variable("uKd", "vec3", "diffuse colour Kd (linear RGB)",
                                source="material.kd"))
        if self.uses_kd and kd == "texture":
            out.append(Variable("uKdMap", "sampler2D", "diffuse colour Kd texture (unit 0)",
                                source="material.texture"))
        if self.lit and self.specular:
            out.append(Variable("uKs", "vec3", "specular colour Ks (linear RGB)",
                                source="material.ks"))
        if self.lit:
            for mod in self.terms:
                out += [Variable(f"u{mod.prefix()}{u.name}", u.glsl_type, u.meaning, u.space,
                                 source=f"material.{mod.role}.{_param_of(mod, u.name)}")
                        for u in mod.uniforms()]
            if self.quantizer:
                out += [self._quantizer_uniform(p) for p in self._quantizer_params()]
        for mod, count in self.lights:
            if not (mod.ambient or self.lit):
                continue  # a light no BRDF consumes is left out whole
            out += [Variable(f"u{mod.prefix()}{u.name}", u.glsl_type, u.meaning, u.space,
                             array=count, source=f"lights.{mod.name}[i]")
                    for u in mod.uniforms()]
        return out

    def _quantizer_params(self) -> list[str]:
        q = self.quantizer
        assert q is not None
        names: list[str] = []
        if self.diffuse:
            names += q.diffuse_params
        if self.specular:
            names += q.specular_params
        return names

    def _quantizer_uniform(self, param: str) -> Variable:
        q = self.quantizer
        assert q is not None
        p = q.params_by_name()[param]
        return Variable(f"u{q.prefix()}{camel(param)}", p.glsl_type, p.meaning,
                        source=f"material.{q.name}.{param}")

    # -- code ---------------------------------------------------------------

    def snippets(self) -> list[_Snippet]:
        out: list[_Snippet] = []
        if self.lit or Need.V in self.needs:
            out.append(self._snippet("shared helpers", templates_dir() / "common.glsl"))
        for mod, count in self.lights:
            if mod.ambient or self.lit:
                for path in mod.snippet_paths(()):
                    out.append(self._snippet(f"{mod.title} light", path))
        if self.lit:
            for mod, options in ((self.diffuse, self.diffuse_options),
                                 (self.specular, self.specular_options)):
                if mod is None:
                    continue
                label = f"{mod.title} {mod.role}"
                if options:
                    label += " (" + ", ".join(f"{a}: {o}" for a, o in options) + ")"
                for path in mod.snippet_paths(options):
                    out.append(self._snippet(label, path))
            q = self.quantizer
            if q is not None:
                if self.diffuse:
                    out.append(self._snippet(f"{q.title} diffuse", q.part_path("diffuse")))
                if self.specular:
                    out.append(self._snippet(f"{q.title} specular", q.part_path("specular")))
        return out

    def _snippet(self, title: str, path: Path) -> _Snippet:
        path = precision_path(path, self.spec.precision)
        return _Snippet(title, _origin(path), read_snippet(path))

    def guards(self, snippets: list[_Snippet]) -> list[dict[str, str]]:
        used = set()
        for s in snippets:
            used |= set(_IDENT.findall(s.source))
        column = 0 if self.spec.precision == "highp" else 1
        return [{"name": name, "value": values[column], "why": values[2]}
                for name, values in GUARDS.items() if name in used]

    @staticmethod
    def _view_call(mod: type[BrdfModule]) -> str:
        args = ["N", "V"] + [f"u{mod.prefix()}{camel(p)}" for p in mod.view_params]
        return f"{mod.view_function}({', '.join(args)})"

    def views(self) -> list[dict[str, str]]:
        """With a light loop, the light-independent terms of each BRDF term that
        declares them: one struct per term, computed in main() before the lights and
        passed to shade(). Unrolled, shade() calls the view function itself: the
        compiler merges the calls of the lights into one where it is first used,
        which measured faster on llvmpipe than a struct computed up front
        (BENCHMARKS.md), while Mesa moves nothing out of a loop."""
        if not (self.lit and self.spec.light_loops):
            return []
        return [{"type": mod.view_type, "var": f"view{mod.prefix()}",
                 "call": self._view_call(mod),
                 "comment": f"the {mod.title} terms that do not depend on the light"}
                for mod in self.terms if mod.view_function]

    def shade(self) -> dict[str, Any] | None:
        if not self.lit:
            return None
        names = ["L", "N"]
        if Need.TANGENT in self.needs:
            names.append("T")
        if Need.V in self.needs:
            names.append("V")
        if self.diffuse:
            names.append("Kd")
        views = self.views()
        params = [f"vec3 {n}" for n in names] + [f"{v['type']} {v['var']}" for v in views]
        names += [v["var"] for v in views]
        q = self.quantizer
        steps: list[dict[str, str]] = []
        terms = []
        for mod, letter, colour in ((self.diffuse, "D", "Kd"), (self.specular, "S", "uKs")):
            if mod is None:
                continue
            steps.append({"decl": "float ", "var": letter,
                          "call": self._call(mod.function, mod, mod.params),
                          "comment": f"{mod.title} {mod.role}"})
            if q is not None:
                qnames = q.diffuse_params if letter == "D" else q.specular_params
                fn = q.diffuse_function if letter == "D" else q.specular_function
                args = [letter] + [f"u{q.prefix()}{camel(n)}" for n in qnames]
                steps.append({"decl": "", "var": letter, "call": f"{fn}({', '.join(args)})",
                              "comment": f"{q.title} steps"})
            terms.append(f"{colour} * {letter}")
        return {
            "params": ", ".join(params),
            "args": ", ".join(names),
            "half_vector": any(Need.H in mod.needs for mod in self.terms),
            "steps": steps,
            "result": " + ".join(terms),
            "title": " + ".join(f"{m.title} {m.role}" for m in self.terms)
                     + (f", {q.title}" if q else ""),
        }

    def _call(self, function: str, mod: type[BrdfModule], params: tuple[Any, ...]) -> str:
        args = [ARGUMENT[n] for n in ARGUMENT_ORDER if n in mod.needs]
        if mod.view_function:
            args.append(f"view{mod.prefix()}" if self.spec.light_loops else self._view_call(mod))
        in_view = {camel(p) for p in mod.view_params}
        args += [f"u{mod.prefix()}{u.name}" for u in mod.uniforms() if u.name not in in_view]
        return f"{function}({', '.join(args)})"

    def light_blocks(self) -> list[dict[str, Any]]:
        blocks = []
        for mod, count in self.lights:
            if not mod.ambient and not self.lit:
                continue
            geometry = [ARGUMENT[n] for n in ARGUMENT_ORDER if n in mod.needs]
            loop = count > 1 and self.spec.light_loops and not mod.ambient
            calls = []
            for i in range(1 if loop else count):
                # one light: a plain uniform; a loop indexes the arrays with its counter
                index = "[i]" if loop else f"[{i}]" if count > 1 else ""
                args = geometry + [f"u{mod.prefix()}{u.name}{index}" for u in mod.uniforms()]
                if mod.ambient:
                    calls.append(f"{mod.function}({', '.join(args)})")
                else:
                    # L first, then radiance * shade(L, ...): no struct between light
                    # and BRDF (Mesa fills a struct field early; BENCHMARKS.md measures it)
                    calls.append({"L": f"{mod.function}({', '.join(args)})",
                                  "radiance": f"{mod.radiance_function}"
                                              f"({', '.join(['L', *args])})"})
            blocks.append({"title": f"{mod.title} light" + ("s" if count > 1 else ""),
                           "ambient": mod.ambient, "calls": calls,
                           "loop": count if loop else 0})
        return blocks

    def title(self) -> str:
        m = self.spec.material
        parts = [f"{mod.title} {mod.role}" for mod in (self.diffuse, self.specular) if mod]
        if self.quantizer:
            parts.append(self.quantizer.title)
        if m.kd_source != "uniform":
            parts.append(f"Kd from {m.kd_source}")
        lights = ", ".join(f"{count} {mod.name}" for mod, count in self.lights)
        return f"{' + '.join(parts) or 'no BRDF'}; lights: {lights}"

    def pair(self) -> ShaderPair:
        t = self.target
        snippets = self.snippets()
        attributes = self.attributes()
        varyings = self.varyings()
        vu, fu = self.vertex_uniforms(), self.fragment_uniforms()
        title = self.title()
        common = {
            "version_line": t.version_line,
            "es": t.es,
            "legacy": t.legacy,
            "locations": t.locations,
            "precision": self.spec.precision,
            "title": title,
            "key": self.spec.key,
            "generator": f"shadergen {__version__}",
            "varyings": varyings,
        }
        vertex = render("vertex.glsl.j2", {
            **common,
            "attributes": attributes,
            "uniforms": vu,
            "needs_position": Need.POSITION in self.needs,
            "needs_normal": Need.N in self.needs,
            "needs_texcoord": Need.TEXCOORD in self.needs,
            "needs_color": any(v.name == "vColor" for v in varyings),
            "needs_tangent": Need.TANGENT in self.needs,
        })
        kd = self.spec.material.kd_source
        fragment = render("fragment.glsl.j2", {
            **common,
            "uniforms": fu,
            "guards": self.guards(snippets),
            "snippets": snippets,
            "shade": self.shade(),
            "views": self.views(),
            "lights": self.light_blocks(),
            "needs_normal": Need.N in self.needs,
            "needs_view": Need.V in self.needs,
            "needs_tangent": Need.TANGENT in self.needs,
            "kd": (kd if self.uses_kd else None),
            "clamp_output": self.spec.precision == "mediump",
        })
        return ShaderPair(self.spec, vertex, fragment, tuple(attributes), tuple(vu + fu), title)


def _param_of(mod: type[BrdfModule], uniform: str) -> str:
    for p in mod.params:
        if camel(p.name) == uniform:
            return p.name
    return uniform


def precision_path(path: Path, precision: str) -> Path:
    """``<stem>_mediump.glsl`` beside ``path`` for a mediump pair where that file exists,
    else ``path``: a snippet keeps its fp16-safe form apart, so that highp code carries
    only the guards fp32 needs."""
    if precision == "highp":
        return path
    variant = path.with_name(f"{path.stem}_{precision}{path.suffix}")
    return variant if variant.exists() else path


def _origin(path: Path) -> str:
    """``materials/lambert.glsl`` for built-ins, the file name for user modules."""
    parts = path.parts
    for folder in ("lights", "materials", "templates"):
        if folder in parts:
            i = len(parts) - 1 - parts[::-1].index(folder)
            return "/".join(parts[i:])
    return path.name


def spec_of(material: Material | MaterialStructure, lights: LightsLike,
            target: str = DEFAULT_TARGET, precision: str = "highp",
            registry: Registry = DEFAULT_REGISTRY, light_loops: bool = False) -> PairSpec:
    structure = material.structure if isinstance(material, Material) else material
    counts = counts_of(lights, registry)
    return PairSpec(structure, counts, target, precision,
                    light_loops and _has_loop(structure, counts, registry),
                    _modules_digest(structure, counts, registry))


def _modules_digest(structure: MaterialStructure, counts: LightCounts,
                    registry: Registry) -> str:
    """PairSpec.modules: "" if the pair uses only built-in modules, else a digest of the
    other modules' qualified class names and of every snippet file they may read."""
    if registry is DEFAULT_REGISTRY:
        return ""
    used: list[tuple[type[Module], list[Path]]] = []
    for role, term in (("diffuse", structure.diffuse), ("specular", structure.specular)):
        if term is not None:
            mod = registry.brdf(role, term[0])
            used.append((mod, mod.snippet_paths(term[1])))
    if structure.quantizer:
        q = registry.quantizer(structure.quantizer)
        used.append((q, [q.part_path("diffuse"), q.part_path("specular")]))
    for kind, _ in counts:
        mod = registry.light(kind)
        used.append((mod, mod.snippet_paths(())))
    h = hashlib.sha256()
    foreign = False
    for mod, paths in used:
        if _is_builtin(mod):
            continue
        foreign = True
        h.update(f"{mod.__module__}.{mod.__qualname__}\n".encode())
        for path in paths:
            for p in dict.fromkeys((path, precision_path(path, "mediump"))):
                if p.is_file():
                    h.update(p.read_bytes())
    return h.hexdigest()[:16] if foreign else ""


def _is_builtin(mod: type[Module]) -> bool:
    tables = (DEFAULT_REGISTRY.lights, DEFAULT_REGISTRY.diffuse, DEFAULT_REGISTRY.specular,
              DEFAULT_REGISTRY.quantizers)
    return any(table.get(mod.name) is mod for table in tables)


def _has_loop(structure: MaterialStructure, counts: LightCounts, registry: Registry) -> bool:
    """Whether ``light_loops`` changes anything: a BRDF, and two or more incident lights
    of a kind. Otherwise the spec says unrolled, so that one source has one key."""
    lit = structure.diffuse is not None or structure.specular is not None
    return lit and any(n > 1 and not registry.light(kind).ambient for kind, n in counts)


def describe_counts(counts: Mapping[str, int]) -> str:
    return ", ".join(f"{n} {k}" for k, n in counts.items())
