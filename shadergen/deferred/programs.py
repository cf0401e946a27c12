"""The deferred pipeline's programs, composed from the same modules as forward pairs.

A lighting program is the forward fragment of its material under its lights
(``compose.plan``, ``compose.fragment``, ``templates/fragment.glsl.j2``), with the
fragment's inputs read from the G-buffer instead of varyings and material
uniforms: the composer's :class:`Expr` trees are rebound from ``uKd`` to a local
``Kd`` read from a texel, and so on. No BRDF or light GLSL is written here. The
geometry program of a material writes what its lighting programs read.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, fields, is_dataclass, replace
from typing import Any

from .. import __version__
from ..errors import UserError
from ..glsl import library_for
from ..lightset import LightCounts
from ..material import MaterialStructure
from ..modules import LightModule, Need
from ..registry import Registry
from ..targets import get_target
from ..templating import read_snippet, render
from ..compose.forms import form_of
from ..compose.code import Expr, Fragment, Snippet, call, ref
from ..compose.fragment import fragment, origin
from ..compose.interface import Interface, Variable, interface
from ..compose.plan import Plan, plan
from ..compose.spec import PairSpec, pair_name, spec_of
from ..glsl import library_dir
from .layout import Field, Layout, pack

#: material uniforms of a forward pair that become G-buffer values
_MATERIAL_OWNERS = ("material", "diffuse", "specular", "quantizer")
_COLOURS = {"uKd": "Kd", "uKs": "Ks", "uKa": "Ka"}
_DESKTOP_OR_ES3 = ("glsl330", "glsl410", "glsl450", "es300")


@dataclass(frozen=True)
class DeferredProgram:
    """One program of the deferred pipeline: a geometry program (one per material
    structure) or a lighting program (one per material structure and light pass)."""

    name: str
    role: str  # "geometry" or "lighting"
    key: str
    title: str
    vertex: str
    fragment: str
    attributes: tuple[Variable, ...]
    varyings: tuple[Variable, ...]
    uniforms: tuple[Variable, ...]
    #: the G-buffer attachments a geometry program writes (name, location, type)
    outputs: tuple[Variable, ...] = ()
    #: the light kinds and counts a lighting program evaluates
    lights: LightCounts = ()
    #: the material structure's index in the scene, its material id
    material: int = 0


def check_target(target: str) -> str:
    get_target(target)
    if target not in _DESKTOP_OR_ES3:
        raise UserError(f"--target {target}: the deferred pipeline needs several render "
                        f"targets and texelFetch; choose from: {', '.join(_DESKTOP_OR_ES3)}")
    return target


def _local(v: Variable) -> str:
    """``uKd`` -> ``Kd``; ``uBlinnPhongNs`` -> ``blinnPhongNs``."""
    return _COLOURS.get(v.name) or v.name[1].lower() + v.name[2:]


def material_uniforms(io: Interface) -> list[Variable]:
    return [v for v in io.fragment_uniforms
            if v.param is not None and v.param[0] in _MATERIAL_OWNERS]


def _parameter_fields(io: Interface) -> tuple[Field, ...]:
    out = []
    for v in material_uniforms(io):
        if v.name in _COLOURS:
            continue
        if v.glsl_type != "float":
            raise UserError(f"the deferred pipeline stores float material parameters; "
                            f"{v.name} is a {v.glsl_type}")
        out.append(Field(_local(v), "float", v.meaning))
    return tuple(out)


def full_plan(structure: MaterialStructure, counts: LightCounts, target: str,
              registry: Registry) -> Plan:
    return plan(spec_of(structure, dict(counts), target, "highp", registry), registry)


def layout_for(structures: list[MaterialStructure], counts: LightCounts, target: str,
               format: str, registry: Registry) -> Layout:
    """The G-buffer holding what the lighting of every structure under ``counts`` reads."""
    plans = [full_plan(m, counts, target, registry) for m in structures]
    wanted = {
        "P": format == "precise" and any(Need.POSITION in p.needs for p in plans),
        "N": any(Need.N in p.needs for p in plans),
        "Kd": any(p.uses_kd for p in plans),
        "Ks": any(p.lit and p.specular is not None and not p.specular.coloured()
                  for p in plans),
        "Ka": any(p.ambient for p in plans),
        "materialId": len(plans) > 1,
    }
    if any(Need.TANGENT in p.needs for p in plans):
        raise UserError("the deferred pipeline has no tangent channel: a BRDF that needs "
                        "the tangent is drawn by the forward pipeline")
    shared = [f for f in (
        Field("P", "vec3", "fragment position, camera space"),
        Field("N", "vec2", "unit normal, camera space, octahedral map", "normal"),
        Field("Kd", "vec3", "diffuse colour Kd (linear RGB)"),
        Field("Ks", "vec3", "specular colour Ks (linear RGB)"),
        Field("Ka", "vec3", "ambient colour Ka (linear RGB)"),
        Field("materialId", "float", "which material structure drew the pixel"),
    ) if wanted[f.name]]
    rebuilt = format == "compact" and any(Need.POSITION in p.needs for p in plans)
    return pack(format, shared, [_parameter_fields(interface(p)) for p in plans], rebuilt)


def _key(**fields_: Any) -> str:
    canonical = json.dumps(fields_, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


def _octahedral(stem: str = "octahedral") -> Snippet:
    path = library_dir() / f"{stem}.glsl"
    what = "encoding" if stem.endswith("encode") else "decoding"
    return Snippet(f"Octahedral normal {what}", origin(path), read_snippet(path))


def _common(target: str, title: str, key: str) -> dict[str, Any]:
    t = get_target(target)
    return {"version_line": t.version_line, "es": t.es, "legacy": False,
            "locations": t.locations, "precision": "highp", "title": title, "key": key,
            "generator": f"shadergen {__version__}", "read": read_snippet}


def _material_title(p: Plan) -> str:
    parts = [f"{mod.title} {mod.role}" for mod in p.terms]
    if p.quantizer:
        parts.append(p.quantizer.title)
    if p.spec.material.kd_source != "uniform":
        parts.append(f"Kd from {p.spec.material.kd_source}")
    return " + ".join(parts) or "no BRDF"


# -- the lighting passes -----------------------------------------------------------------


def _map(obj: Any, fn: Any) -> Any:
    """``obj`` with ``fn`` applied to every Expr inside it (dataclasses and tuples)."""
    if isinstance(obj, Expr):
        return fn(obj)
    if isinstance(obj, tuple):
        return tuple(_map(x, fn) for x in obj)
    if is_dataclass(obj) and not isinstance(obj, type):
        return replace(obj, **{f.name: _map(getattr(obj, f.name), fn) for f in fields(obj)
                               if f.init})
    return obj


def _names(obj: Any) -> set[str]:
    found: set[str] = set()

    def visit(e: Expr) -> Expr:
        if e.args is None:
            found.add(e.name)
        else:
            for a in e.args:
                visit(a)
        return e

    _map(obj, visit)
    return found


def rebind(f: Fragment, renames: dict[str, str], types: dict[str, str]) -> Fragment:
    """The forward fragment ``f`` with uniforms and varyings renamed to locals of main;
    ``shade()`` takes the material locals its terms read as arguments."""
    def rename(e: Expr) -> Expr:
        for old, new in renames.items():
            e = e.substitute(old, ref(new))
        return e

    out: Fragment = _map(replace(f, library=None), rename)
    if out.brdf is not None and out.brdf.params:
        present = {n for _, n in out.brdf.params}
        read = _names(out.brdf.terms)
        extra = tuple((types[n], n) for n in types if n in read and n not in present)
        params = out.brdf.params + extra
        blocks = tuple(replace(b, lights=tuple(
            replace(light, shade=call("shade", *(light.L if n == "L" else ref(n)
                                                for _, n in params)))
            for light in b.lights)) for b in out.blocks)
        out = replace(out, brdf=replace(out.brdf, params=params), blocks=blocks)
    return replace(out, kd=None, library=f.library)


def lighting_program(structure: MaterialStructure, index: int, counts: LightCounts,
                     target: str, layout: Layout, registry: Registry, light_form: str,
                     role: str, bounded: type[LightModule] | None = None,
                     proxy: bool = False) -> DeferredProgram | None:
    """The lighting of material ``index`` under ``counts``, read from the G-buffer;
    None where that material takes nothing from those lights."""
    loops, step = form_of(light_form, structure, counts, target, registry)
    spec: PairSpec = spec_of(structure, dict(counts), target, "highp", registry, loops, step)
    probe = [(registry.light(k), n) for k, n in counts]
    lit = structure.diffuse is not None or structure.specular is not None
    if not any(m.ambient for m, _ in probe) and not (lit and any(not m.ambient
                                                                 for m, _ in probe)):
        return None
    p = plan(spec, registry)
    io = interface(p)
    material = material_uniforms(io)
    renames = {v.name: _local(v) for v in material if v.glsl_type != "sampler2D"}
    renames["vPosition"] = "P"
    types = {_local(v): v.glsl_type for v in material if v.glsl_type != "sampler2D"}
    if p.kd_source not in (None, "uniform"):
        types["Kd"] = "vec3"
    f = fragment(p)
    f = rebind(f, renames, types)
    lines, samplers, snippets = _inputs(p, layout, index, types, bounded)
    extra = [Variable("uInvMatP", "mat4", "inverse of the projection matrix matP",
                      stage="fragment", feed={"source": "camera", "how": "inverse_projection"}),
             Variable("uViewportSize", "vec2", "viewport width and height, pixels",
                      stage="fragment", feed={"source": "framebuffer", "how": "size"})] \
        if Need.POSITION in p.needs and not layout.stores_position else []
    lights = tuple(v for v in io.fragment_uniforms if v not in material)
    uniforms = tuple(samplers) + tuple(extra) + lights
    # MAX_VALUE: main clamps each pass's output (compose.fragment's library, rebuilt here)
    names = {"MAX_VALUE"} | ({"safeNormalize"} if p.needs & {Need.V, Need.H} else set())
    f = replace(f, snippets=tuple(snippets) + f.snippets, library=library_for(
        [s.source for s in snippets] + [s.source for s in f.snippets] + lines +
        [" ".join(sorted(names))], "highp"))
    role = "sphere" if proxy else role
    name = f"light-{role}-{layout.format}__{pair_name(spec, registry)}"
    key = _key(role="lighting", spec=spec.key, layout=layout.key, material=index, pass_=role)
    light_text = ", ".join(f"{n} {k}" for k, n in counts)
    title = f"{_material_title(p)}; lights: {light_text}; from the G-buffer ({layout.format})"
    common = _common(target, title, key)
    attributes: tuple[Variable, ...] = ()
    if proxy:  # a sphere mesh over the light's range instead of a full-screen triangle
        attributes = (Variable("aPosition", "vec3", "proxy sphere vertex (holds the unit "
                               "sphere)", mesh="positions"),)
        uniforms = (Variable("uMatP", "mat4", "projection matrix matP", stage="vertex",
                             feed={"source": "camera", "field": "projection",
                                   "how": "matrix"}),
                    Variable("uVolume", "vec4", "the light's position (camera space) and "
                             "range", stage="vertex", feed={"source": "light",
                                                            "how": "volume"})) + uniforms
        vertex = render("volume_vertex.glsl.j2", {**common, "attributes": attributes,
                                                  "uniforms": uniforms[:2]})
    else:
        vertex = render("screen_vertex.glsl.j2", common)
    frag = render("fragment.glsl.j2", {
        **common, "varyings": (), "uniforms": uniforms[2:] if proxy else uniforms, "f": f,
        "needs_normal": False, "needs_view": False, "needs_tangent": False,
        "ka": "Ka", "inputs": tuple(lines), "extensions": ()})
    return DeferredProgram(name, "lighting", key, title, vertex, frag, attributes, (),
                           uniforms, lights=counts, material=index)


def _inputs(p: Plan, layout: Layout, index: int, types: dict[str, str],
            bounded: type[LightModule] | None = None
            ) -> tuple[list[str], list[Variable], list[Snippet]]:
    """main's first lines: the texel fetches and what they decode to. Each attachment
    is fetched where it is first read: the material id and the position first, so
    that a pixel another material drew, or one past a bounded light's range, fetches
    nothing more."""
    want: list[tuple[str, str]] = []  # (field in the layout, local name)
    if layout.material_id:
        want.append(("materialId", ""))
    position = Need.POSITION in p.needs
    if position and layout.stores_position:
        want.append(("P", "P"))
    if Need.N in p.needs:
        want.append(("N", "N"))
    for colour in ("Kd", "Ks", "Ka"):
        if colour in types:
            want.append((colour, colour))
    for j, f in enumerate(layout.params[index]):
        if f.name in types:
            want.append((f"param{j}", f.name))
    fetched = sorted({layout.slot(name).index for name, _ in want})
    samplers = [Variable(layout.attachments[i].sampler, "sampler2D",
                         f"G-buffer attachment {i} ({layout.attachments[i].gl_format})",
                         stage="fragment", feed={"source": "gbuffer", "attachment": i})
                for i in fetched]
    lines = ["ivec2 texel = ivec2(gl_FragCoord.xy);"]
    done: set[int] = set()

    def fetch(name: str) -> str:
        s = layout.slot(name)
        if s.index not in done:
            done.add(s.index)
            lines.append(f"vec4 g{s.index} = texelFetch({layout.attachments[s.index].sampler}, "
                         "texel, 0);")
        return f"g{s.index}.{s.swizzle}"

    snippets: list[Snippet] = []
    for name, local in want:
        if name == "materialId":
            value = fetch(name)
            lines.append("// another material's pixel: its own lighting program adds it")
            lines.append(f"if ({value} != {float(index)}) discard;")
        elif name == "P":
            lines.append(f"vec3 P = {fetch(name)};")
    if position and not layout.stores_position:
        samplers.append(Variable("uGDepth", "sampler2D", "G-buffer depth (window depth)",
                                 stage="fragment", feed={"source": "gbuffer",
                                                         "attachment": "depth"}))
        lines += ["// P from the depth buffer: the pixel centre back through matP",
                  "float depth = texelFetch(uGDepth, texel, 0).r;",
                  "vec4 clip = vec4(gl_FragCoord.xy / uViewportSize * 2.0 - 1.0, "
                  "depth * 2.0 - 1.0, 1.0);",
                  "vec4 position = uInvMatP * clip;",
                  "// position.w = -1 / z of a perspective matP: > 0 for any depth in [0, 1]",
                  "vec3 P = position.xyz / position.w;"]
    centre = [q.name for q in bounded.params if q.kind == "point"] if bounded else []
    if position and bounded is not None and bounded.range_param and centre:
        point, reach = bounded.uniform_name(centre[0]), bounded.uniform_name(bounded.range_param)
        lines += ["// past its range the light adds nothing (its window is 0 there, and a",
                  "// range under MIN_DISTANCE counts as MIN_DISTANCE): skip the rest",
                  f"vec3 toVolume = {point} - P;",
                  f"float reach = max({reach}, MIN_DISTANCE);",
                  "if (dot(toVolume, toVolume) > reach * reach) discard;"]
    for name, local in want:
        if name in ("materialId", "P"):
            continue
        value = fetch(name)
        if name == "N":
            unorm = layout.attachments[layout.slot(name).index].dtype == "nu2"
            lines.append(f"vec3 N = octDecode({value} * 2.0 - 1.0);" if unorm else
                         f"vec3 N = octDecode({value});")
            snippets.append(_octahedral())
        else:
            lines.append(f"{types.get(local, 'vec3')} {local} = {value};")
    if Need.V in p.needs:
        lines.append("vec3 V = -safeNormalize(P);")
    return lines, samplers, snippets
