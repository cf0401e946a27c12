"""The structure a pair is composed from, and the key made from it.

Two specs with the same fields give byte-identical GLSL, so the key is a hash of
the fields, never of the text. Parameter values are not in a spec: they are
uniforms, and changing one never makes a new program.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from functools import cached_property

from ..lightset import LightCounts, LightsLike, counts_of
from ..material import Material, MaterialStructure
from ..registry import Registry

Term = tuple[str, tuple[tuple[str, str], ...]]
#: each map's word in a pair's name (``normalmap``, ``mrmap``, ``emissivemap``, ``aomap``)
MAP_NAMES = {"normal": "normal", "metallic_roughness": "mr", "emissive": "emissive",
             "occlusion": "ao"}


@dataclass(frozen=True)
class PairSpec:
    """Everything that decides the GLSL text: this, and only this, makes the key."""

    material: MaterialStructure
    lights: LightCounts
    target: str
    precision: str
    #: a ``for`` loop over the lights of a kind (two or more) instead of one block each
    light_loops: bool = False
    #: "" when every module is an unmodified built-in; otherwise a digest of the
    #: other modules' declarations and snippet files (Registry.digest), so a changed
    #: module never shares a key, nor a runtime program, with its old self
    modules: str = ""
    #: lights per pass of that loop: k > 1 writes k lights in its body (a partial
    #: unroll), the count's remainder after it, unrolled
    light_step: int = 1
    #: the output stage's (tone map, encoding, dither) of a pair for the screen; None: no
    #: stage (linear unclamped radiance, for a float target or a later pass). Its exposure
    #: is a uniform, not in the spec
    output: tuple[str, str, str] | None = None

    @cached_property
    def key(self) -> str:
        fields = {name: value for name, value in asdict(self).items() if name != "key"}
        # fields at their defaults are left out: the built-ins' unrolled pairs keep
        # the keys they had before these fields existed
        if not self.light_loops:
            del fields["light_loops"]
        if not self.modules:
            del fields["modules"]
        if self.light_step == 1:
            del fields["light_step"]
        if self.output is None:
            del fields["output"]
        elif self.output[2] == "none":  # undithered stages keep the keys they had
            fields["output"] = list(self.output[:2])
        if not self.material.double_sided:
            del fields["material"]["double_sided"]
        if not self.material.maps:
            del fields["material"]["maps"]
        if self.material.alpha_mode == "opaque":
            del fields["material"]["alpha_mode"]
        if not self.material.tangent_frame:
            del fields["material"]["tangent_frame"]
        if not self.material.second_texcoords:
            del fields["material"]["second_texcoords"]
        canonical = json.dumps(fields, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canonical.encode()).hexdigest()[:16]


def spec_of(material: Material | MaterialStructure, lights: LightsLike, target: str,
            precision: str, registry: Registry, light_loops: bool = False,
            light_step: int = 1, output: tuple[str, str, str] | None = None) -> PairSpec:
    """The spec of a pair; ``light_loops`` and ``light_step`` are kept only where they
    change the source (a kind with enough lights to loop over), so that one source has
    one key."""
    structure = material.structure if isinstance(material, Material) else material
    counts = counts_of(lights, registry)
    loops = light_loops and has_loop(structure, counts, registry, light_step)
    return PairSpec(structure, counts, target, precision, loops,
                    modules_digest(structure, counts, registry), light_step if loops else 1,
                    output)


def modules_digest(structure: MaterialStructure, counts: LightCounts,
                   registry: Registry) -> str:
    """PairSpec.modules: "" if every module the pair uses is an unmodified built-in."""
    used = []
    for role, term in (("diffuse", structure.diffuse), ("specular", structure.specular)):
        if term is not None:
            used.append(registry.brdf(role, term[0]))
    if structure.quantizer:
        used.append(registry.quantizer(structure.quantizer))
    used += [registry.light(kind) for kind, _ in counts]
    digests = [f"{m.name}:{d}" for m in used if (d := registry.digest(m))]
    if not digests:
        return ""
    return hashlib.sha256("\n".join(digests).encode()).hexdigest()[:16]


def has_loop(structure: MaterialStructure, counts: LightCounts, registry: Registry,
             step: int = 1) -> bool:
    """Whether ``light_loops`` changes anything: a BRDF, and two or more incident lights
    of a kind (``step`` or more for a loop of ``step`` lights per pass). Otherwise the
    spec says unrolled, so that one source has one key."""
    lit = structure.diffuse is not None or structure.specular is not None
    return lit and any(n >= max(2, step) and not registry.light(kind).ambient
                       for kind, n in counts)


def pair_name(spec: PairSpec, registry: Registry) -> str:
    """A file name that says what the pair is: ``lambert+nospecular__spot2__glsl330``."""
    m = spec.material
    terms = [_term_name(m.diffuse, "diffuse", registry),
             _term_name(m.specular, "specular", registry)]
    if m.quantizer:
        terms.append(m.quantizer)
    if m.kd_source != "uniform":
        terms.append(f"kd{m.kd_source}")
    if m.double_sided:
        terms.append("twosided")
    # a map on the second texcoord stream: _uv1
    terms += [f"{MAP_NAMES[name]}map" + ("_uv1" if name in m.second_texcoords else "")
              for name in m.maps]
    if m.tangent_frame:
        terms.append("tangents")
    if m.alpha_mode != "opaque":
        terms.append(m.alpha_mode)
    lights = "+".join(f"{kind}{count}" for kind, count in spec.lights)
    precision = "" if spec.precision == "highp" else f"-{spec.precision}"
    loops = ""
    if spec.light_loops:
        loops = "-loops" + (str(spec.light_step) if spec.light_step > 1 else "")
    output = ""
    if spec.output:
        tone, encoding, dither = spec.output
        output = f"__{tone}-{encoding}" + (f"-{dither}" if dither != "none" else "")
    return f"{'+'.join(terms)}__{lights}__{spec.target}{precision}{loops}{output}"


def _term_name(term: Term | None, role: str, registry: Registry) -> str:
    """``cook_torrance`` or, with non-default formula variants, ``cook_torrance-exact``."""
    if term is None:
        return f"no{role}"
    name, options = term
    defaults = dict(registry.brdf(role, name).resolve_options(None))
    extra = [option for axis, option in options if defaults.get(axis) != option]
    return "-".join([name, *extra])
