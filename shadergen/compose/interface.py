"""A pair's interface: its attributes, varyings and uniforms, from one table each.

Each vertex stream is one row: the attribute, the varying that carries it to the
fragment shader, and the need that brings both in. Uniforms come from the
modules' declarations. Every name the GLSL declares is in here, and nothing else.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..maps import MAPS, NORMAL_SCALE, OCCLUSION_STRENGTH
from ..material import ALPHA_PARAMS
from ..modules import Derived, Module, Need, camel
from ..params import PARAM_KINDS
from ..targets import get_target
from .plan import Plan


@dataclass(frozen=True)
class Variable:
    """An attribute, varying or uniform of a pair, as the manifest describes it."""

    name: str
    glsl_type: str
    meaning: str
    space: str = ""
    #: values per light for a light uniform (the manifest's array_length), 0 otherwise;
    #: a kind with a single light declares a plain uniform, not an array of one
    array: int = 0
    location: int | None = None
    #: what feeds a uniform and how (the manifest's ``feed``, docs/manifest.md)
    feed: Mapping[str, Any] | None = field(default=None, compare=False)
    #: the shader stage that declares it ("vertex" or "fragment"; uniforms only)
    stage: str = ""
    #: for an attribute, the mesh stream it reads
    mesh: str = ""
    #: the module parameter (or derived value) behind a uniform: (owner, name), owner
    #: being "material", a BRDF role, "quantizer" or a light kind
    param: tuple[str, str] | None = None

    @property
    def declared_array(self) -> int:
        """The array length the GLSL declares (0: a plain variable)."""
        return self.array if self.array > 1 else 0


@dataclass(frozen=True)
class Stream:
    """A vertex attribute and the varying that carries it to the fragment shader."""

    attribute: str
    varying: str
    mesh: str  # the mesh's array it reads
    glsl_type: str
    meaning: str  # of the attribute
    space: str  # of the attribute ("object") or ""
    varying_meaning: str
    varying_space: str


#: (stream, the need that brings it in, or the Plan property that does: second_texcoords,
#: vertex_colours, tangent_frame)
STREAMS: tuple[tuple[Stream, Need | str], ...] = (
    (Stream("aPosition", "vPosition", "positions", "vec3", "vertex position", "object",
            "fragment position", "camera"), Need.POSITION),
    (Stream("aNormal", "vNormal", "normals", "vec3", "vertex normal", "object",
            "unit normal at the vertices (interpolated: not unit length)", "camera"), Need.N),
    (Stream("aTexcoord", "vTexcoord", "texcoords", "vec2", "texture coordinates", "",
            "texture coordinates", ""), Need.TEXCOORD),
    (Stream("aTexcoord1", "vTexcoord1", "texcoords1", "vec2",
            "second texture coordinates (glTF's second set, or another texture transform)",
            "", "second texture coordinates", ""), "second_texcoords"),
    (Stream("aColor", "vColor", "colors", "vec3", "vertex colour, used as Kd (linear RGB)", "",
            "vertex colour", ""), "vertex_colours"),
    (Stream("aTangent", "vTangent", "tangents", "vec3", "vertex tangent", "object",
            "unit tangent at the vertices (interpolated: not unit length)", "camera"),
     Need.TANGENT),
    (Stream("aBitangent", "vBitangent", "bitangents", "vec3",
            "vertex bitangent (glTF's cross(normal, tangent) * tangent.w)", "object",
            "unit bitangent at the vertices (interpolated: not unit length)", "camera"),
     "tangent_frame"),
)


@dataclass(frozen=True)
class Interface:
    attributes: tuple[Variable, ...]
    varyings: tuple[Variable, ...]
    vertex_uniforms: tuple[Variable, ...]
    fragment_uniforms: tuple[Variable, ...]

    @property
    def uniforms(self) -> tuple[Variable, ...]:
        return self.vertex_uniforms + self.fragment_uniforms

    def has(self, name: str) -> bool:
        return any(v.name == name for v in self.attributes + self.varyings + self.uniforms)


def interface(p: Plan) -> Interface:
    locations = get_target(p.spec.target).locations
    streams = [s for s, need in STREAMS
               if (need in p.needs if isinstance(need, Need) else getattr(p, need))]
    # the position attribute is always read (gl_Position), its varying only when needed
    attributes = [s for s, _ in STREAMS if s.attribute == "aPosition" or s in streams]
    return Interface(
        tuple(Variable(s.attribute, s.glsl_type, s.meaning, s.space,
                       location=i if locations else None, mesh=s.mesh)
              for i, s in enumerate(attributes)),
        tuple(Variable(s.varying, s.glsl_type, s.varying_meaning, s.varying_space,
                       location=i if locations else None) for i, s in enumerate(streams)),
        tuple(_vertex_uniforms(p)),
        tuple(_fragment_uniforms(p)),
    )


def _vertex_uniforms(p: Plan) -> list[Variable]:
    def matrix(name: str, glsl_type: str, meaning: str, feed: dict[str, Any]) -> Variable:
        return Variable(name, glsl_type, meaning, feed=feed, stage="vertex")

    out = [matrix("uMatP", "mat4", "projection matrix matP",
                  {"source": "camera", "field": "projection", "how": "matrix"}),
           matrix("uMatVM", "mat4", "model-view matrix matVM = matV * matM",
                  {"source": "camera+object", "how": "matrix", "formula": "view * model"})]
    if Need.N in p.needs:
        out.append(matrix("uMatN", "mat3",
                          "normal matrix: inverse transpose of the upper-left 3x3 of matVM",
                          {"source": "camera+object", "how": "normal_matrix",
                           "formula": "transpose(inverse(mat3(view * model)))"}))
    return out


def _colour(name: str, meaning: str, key: str) -> Variable:
    return Variable(name, "vec3", meaning, stage="fragment", param=("material", key),
                    feed={"source": "material", "field": key, "how": "colour"})


def _fragment_uniforms(p: Plan) -> list[Variable]:
    out: list[Variable] = []
    kd = p.kd_source
    if p.ambient:
        out.append(_colour("uKa", "ambient colour Ka (linear RGB)", "ka"))
    # a coloured term's Kd is its base colour (glTF's baseColor)
    what = "base colour Kd" if p.diffuse is None else "diffuse colour Kd"
    if kd == "uniform":
        out.append(_colour("uKd", f"{what} (linear RGB)", "kd"))
    if p.samples_kd_map:
        out.append(Variable("uKdMap", "sampler2D", f"{what} texture (unit 0)",
                            stage="fragment",
                            feed={"source": "material", "field": "texture", "how": "texture",
                                  "texture": 0}))
    if p.lit and p.specular and not p.specular.coloured():
        out.append(_colour("uKs", "specular colour Ks (linear RGB)", "ks"))
    if p.lit:
        for mod in p.terms:
            out += _module_uniforms(mod, {"source": "material", "term": mod.role,
                                          "model": mod.name}, mod.role)
    elif (mod := p.reflects_ambient) is not None:
        # unlit, it reflects the ambient lights: only what that reads (its metallic)
        out += [v for v in _module_uniforms(mod, {"source": "material", "term": mod.role,
                                                  "model": mod.name}, mod.role)
                if v.param is not None and v.param[1] in mod.ambient_params]
    if p.lit:
        q = p.quantizer
        if q is not None:
            names = (list(q.diffuse_params) if p.diffuse else []) + \
                    (list(q.specular_params) if p.specular else [])
            params = q.params_by_name()
            out += [Variable(q.uniform_name(n), params[n].glsl_type, params[n].meaning,
                             stage="fragment", param=("quantizer", n),
                             feed={"source": "material", "term": "quantizer", "model": q.name,
                                   "field": n, "how": "value"})
                    for n in names]
    out += _map_uniforms(p)
    if p.alpha_mode != "opaque":
        out += [Variable(f"u{camel(name)}", "float", ALPHA_PARAMS[name].meaning,
                         stage="fragment", param=("material", name),
                         feed={"source": "material", "field": name, "how": "value"})
                for name in ("alpha", "alpha_cutoff")
                if name == "alpha" or p.alpha_mode == "mask"]
    for mod, count in p.lights:
        out += _module_uniforms(mod, {"source": "light", "kind": mod.name}, mod.name, count)
    return out


def _map_uniforms(p: Plan) -> list[Variable]:
    """Each map's sampler (its image a material value, as Kd's texture), and the normal
    map's scale."""
    out = []
    # each sampler reads the unit of its place among the pair's textures, Kd's first
    first = 1 if p.samples_kd_map else 0
    for unit, name in enumerate(p.maps, first):
        kind = MAPS[name]
        out.append(Variable(kind.uniform, "sampler2D", f"{kind.meaning} (unit {unit})",
                            stage="fragment",
                            feed={"source": "material", "field": f"{name}_map",
                                  "how": "texture", "texture": unit}))
        if name == "normal":
            out.append(Variable(NORMAL_SCALE, "float", "normal map scale on the texel's x "
                                "and y (glTF's normalTexture.scale)", stage="fragment",
                                param=("material", "normal_scale"),
                                feed={"source": "material", "field": "normal_scale",
                                      "how": "value"}))
        if name == "occlusion":
            out.append(Variable(OCCLUSION_STRENGTH, "float", "how much of the occlusion "
                                "map's darkening the ambient term takes (glTF's "
                                "occlusionTexture.strength)", stage="fragment",
                                param=("material", "occlusion_strength"),
                                feed={"source": "material", "field": "occlusion_strength",
                                      "how": "value"}))
    return out


def _module_uniforms(mod: type[Module], base: dict[str, Any], owner: str,
                     count: int = 0) -> list[Variable]:
    derived = {camel(d.name): d for d in mod.derived}
    out = []
    for u in mod.uniforms():
        feed = dict(base)
        if u.kind == "derived":
            d = derived[u.name]
            feed.update(field=d.name, how="derived", inputs=list(d.inputs),
                        units=_units(mod, d), components=list(d.components))
            name = d.name
        else:
            feed.update(field=u.param, how=PARAM_KINDS[u.kind].how)
            name = u.param
        out.append(Variable(f"u{mod.prefix()}{u.name}", u.glsl_type, u.meaning, u.space,
                            array=count, stage="fragment", param=(owner, name), feed=feed))
    return out


def _units(mod: type[Module], d: Derived) -> dict[str, str]:
    params = mod.params_by_name()
    return {name: {"°": "degrees"}.get(params[name].unit, params[name].unit)
            for name in d.inputs if params[name].unit}
