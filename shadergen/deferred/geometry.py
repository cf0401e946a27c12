"""The geometry pass: one program per material structure, writing its G-buffer values.

The vertex shader is the forward one (``vertex.glsl.j2``) with only the streams the
G-buffer needs; ``gbuffer.glsl.j2`` writes the attachments the layout lays out, each
value computed as the forward fragment would (N = safeNormalize(vNormal), Kd from its
uniform, texture or vertex colour), the others zero.
"""

from __future__ import annotations

from dataclasses import asdict, replace

from ..compose.interface import Variable, interface
from ..compose.spec import pair_name
from ..glsl import library_for
from ..lightset import LightCounts
from ..material import KD_TEXTURED, MaterialStructure
from ..modules import Need
from ..registry import Registry
from ..templating import render
from .layout import GLSL_TYPES, Layout

HALF_MAX = 65504.0  # the largest half float
from .programs import (_COLOURS, DeferredProgram, _common, _key, _local, _material_title,
                       _octahedral, full_plan, material_uniforms)


def geometry_program(structure: MaterialStructure, index: int, counts: LightCounts,
                     target: str, layout: Layout, registry: Registry) -> DeferredProgram:
    """The program that draws a material's objects into the G-buffer."""
    p = full_plan(structure, counts, target, registry)
    needs = set()
    if layout.has("N") and Need.N in p.needs:
        needs.add(Need.N)
    if layout.stores_position and Need.POSITION in p.needs:
        needs.add(Need.POSITION)
    if p.kd_source in KD_TEXTURED:
        needs.add(Need.TEXCOORD)
    io = interface(replace(p, needs=frozenset(needs)))
    # the Kd texture's sampler belongs to no module's params: material_uniforms leaves it
    # out, and a textured material's G-buffer program read an undeclared uKdMap
    uniforms = tuple(material_uniforms(io)) + tuple(
        v for v in io.fragment_uniforms if v.name == "uKdMap" and p.kd_source in KD_TEXTURED)
    values: dict[str, str] = {}  # field name -> the GLSL expression of its value
    lines: list[str] = []
    if Need.N in needs:
        # double-sided: a back face's normal turned towards it
        lines.append("vec3 N = safeNormalize(gl_FrontFacing ? vNormal : -vNormal);"
                     if p.spec.material.double_sided else "vec3 N = safeNormalize(vNormal);")
        # a unorm channel holds [0, 1]: the square [-1, 1]^2 is moved there
        values["N"] = "octEncode(N) * 0.5 + 0.5" if layout.format == "compact" else \
            "octEncode(N)"
    if Need.POSITION in needs:
        values["P"] = "vPosition"
    kd = {"uniform": "uKd", "texture": "texture(uKdMap, vTexcoord).rgb",
          "vertex": "vColor", "texture_vertex": "texture(uKdMap, vTexcoord).rgb * vColor"
          }.get(p.kd_source or "")
    if kd is not None:
        values["Kd"] = kd
    for v in uniforms:
        if v.name in ("uKs", "uKa"):
            values[_COLOURS[v.name]] = v.name
    params = dict(zip((f.name for f in layout.params[index]), range(len(layout.params[index]))))
    # values that may pass the largest half float: colours (unbounded), parameters
    # whose declared range goes past it (ns up to 1e6); not Kd from a texture (<= 1)
    unbounded = {"Kd", "Ks", "Ka"} - ({"Kd"} if p.kd_source == "texture" else set())
    owners = {m.role: m for m in p.terms}
    if p.quantizer is not None:
        owners["quantizer"] = p.quantizer
    for v in uniforms:
        if v.name not in _COLOURS and v.glsl_type != "sampler2D":
            field = f"param{params[_local(v)]}"
            values[field] = v.name
            assert v.param is not None
            declared = owners[v.param[0]].params_by_name().get(v.param[1])
            if declared is None or declared.high > HALF_MAX:
                unbounded.add(field)
    if layout.material_id:
        values["materialId"] = f"{float(index)}"
    half = layout.format == "compact" and any(
        values.get(s.field.name) and s.field.name in unbounded for s in layout.slots)
    if half:
        lines.append("// min: past MAX_HALF a half-float channel holds inf (inf * 0 is NaN)")
    outputs = []
    for a in layout.attachments:
        parts = []
        for s in layout.contents(a):
            value = values.get(s.field.name)
            if value is None:
                value = "vec3(0.0)" if s.field.size == 3 else (
                    "vec2(0.0)" if s.field.size == 2 else "0.0")
            elif half and s.field.name in unbounded:
                value = f"min({value}, MAX_HALF)"
            parts.append(value)
        used = sum(s.field.size for s in layout.contents(a))
        parts += ["0.0"] * (a.components - used)
        glsl = GLSL_TYPES[a.components]
        joined = parts[0] if len(parts) == 1 and a.components == used else \
            f"{glsl}({', '.join(parts)})"
        held = ", ".join(f"{s.field.name}.{s.swizzle}" for s in layout.contents(a))
        outputs.append(Variable(a.output, glsl, f"{a.gl_format}: {held}", location=a.index))
        lines.append(f"{a.output} = {joined};")
    snippets = [_octahedral("octahedral_encode")] if Need.N in needs else []
    library = library_for([s.source for s in snippets] + lines, "highp")
    name = f"gbuffer-{layout.format}__{pair_name(p.spec, registry).split('__')[0]}__{target}"
    key = _key(role="geometry", material=asdict(structure), layout=layout.key, target=target,
               modules=p.spec.modules)
    title = f"{_material_title(p)}: G-buffer ({layout.format}, {layout.bytes_per_pixel} B/pixel)"
    common = _common(target, title, key)
    vertex = render("vertex.glsl.j2", {
        **common, "attributes": io.attributes, "uniforms": io.vertex_uniforms,
        "varyings": io.varyings, "varying_names": {v.name for v in io.varyings},
        "library": library_for(["unitVector" if needs & {Need.N} else ""], "highp")})
    frag = render("gbuffer.glsl.j2", {
        **common, "varyings": io.varyings, "uniforms": uniforms, "outputs": outputs,
        "library": library, "snippets": snippets, "lines": lines, "half": half})
    return DeferredProgram(name, "geometry", key, title, vertex, frag, io.attributes,
                           io.varyings, io.vertex_uniforms + uniforms, tuple(outputs),
                           material=index)
