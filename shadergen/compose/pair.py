"""A composed pair: its two sources, its interface, and the manifest describing it."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ..version import __version__
from ..glsl import Constant
from ..output import manifest_section
from ..lightset import LightSet
from ..maps import MAPS, NORMAL_SCALE, OCCLUSION_STRENGTH
from ..material import Material
from ..modules import Module, camel
from ..targets import Target, get_target
from .interface import Variable
from .spec import PairSpec, Term


TEXTURE = {"origin": "bottom-left", "min_filter": "linear_mipmap_linear",
           "mag_filter": "linear", "mipmaps": True, "wrap": "repeat"}


def colour_space(sampler: str) -> str:
    """How a sampler's texels are stored: Kd's and the emissive map's in sRGB (decoded to
    linear when sampled), the data maps' as they are."""
    kind = next((m for m in MAPS.values() if m.uniform == sampler), None)
    return kind.colour_space if kind is not None else "srgb"


def image_of(material: Material, sampler: Variable) -> str | None:
    """The image ``material`` gives the sampler uniform (Kd's texture, or a map's)."""
    assert sampler.feed is not None
    field = sampler.feed["field"]
    if field == "texture":
        return material.texture
    return material.maps.get(field.removesuffix("_map"))

CONVENTIONS = {
    "space": "all lighting in camera space; V = -normalize(position)",
    "matrices": "column-major, as glUniformMatrix with transpose = false",
    "fragment_output": "linear RGB, not clamped (HDR)",
    "angles": "degrees",
    "light_uniforms": "one value per light (array_length); a kind with one light declares "
                      "a plain uniform: bind by the bare name",
}


#: one object of a scene that draws with the pair: (its index in the scene's [[objects]],
#: its name, its material); the manifest's ``objects`` (docs/manifest.md)
SceneObjectValues = tuple[int, str, Material]


@dataclass(frozen=True)
class ShaderPair:
    spec: PairSpec
    name: str
    vertex: str
    fragment: str
    attributes: tuple[Variable, ...]
    varyings: tuple[Variable, ...]
    uniforms: tuple[Variable, ...]
    title: str
    #: the library constants the fragment shader declares (guards among them)
    constants: tuple[Constant, ...] = ()
    #: each uniform's declared default (per element for light arrays), by name
    defaults: Mapping[str, Any] = field(default_factory=dict, compare=False)
    #: the formula variants each term defaults to, by role
    default_options: Mapping[str, Mapping[str, str]] = field(default_factory=dict,
                                                             compare=False)
    #: each term's departures from the textbook formula, by role
    departures: Mapping[str, tuple[str, ...]] = field(default_factory=dict, compare=False)
    #: the manifest's ``limits`` (docs/manifest.md)
    limits: Mapping[str, Any] = field(default_factory=dict, compare=False)
    #: the manifest's ``light_kinds``: per light of ``spec.lights`` (by its spelling,
    #: ``sphere_karis``), its kind and options (``sphere``, approximation karis)
    light_kinds: Mapping[str, Mapping[str, Any]] = field(default_factory=dict, compare=False)
    #: the GLSL extensions the shaders enable (``#extension NAME : enable``), the
    #: manifest's ``extensions``: an ES 1.00 normal map's derivatives
    extensions: tuple[str, ...] = field(default=(), compare=False)

    @property
    def key(self) -> str:
        return self.spec.key

    @property
    def target(self) -> Target:
        return get_target(self.spec.target)

    @property
    def samplers(self) -> tuple[Variable, ...]:
        """The sampler uniforms, in the order of the manifest's ``textures``."""
        return tuple(v for v in self.uniforms if v.glsl_type == "sampler2D")

    @staticmethod
    def texture_unit(sampler: Variable) -> int:
        """The texture unit a sampler reads (its place among the pair's textures)."""
        assert sampler.feed is not None
        return int(sampler.feed["texture"])

    @property
    def manifest(self) -> dict[str, Any]:
        """What a program in another language needs to bind the pair (defaults only)."""
        return self.manifest_for()

    def manifest_for(self, material: Material | None = None,
                     lights: LightSet | None = None,
                     objects: Sequence[SceneObjectValues] | None = None) -> dict[str, Any]:
        """The manifest, with the values ``material`` and ``lights`` give (docs/manifest.md).

        ``objects``, for a pair that a scene's objects share: each object's material
        values go in the manifest's ``objects``, and no material uniform has a ``value``
        (which would be one object's only); ``material`` is then left out."""
        if objects is not None and material is not None:
            raise ValueError("manifest_for: give material or objects, not both")
        m = self.spec.material
        precision = self.spec.precision
        given = _given(material, lights)
        uniforms = []
        for v in self.uniforms:
            entry = _entry(v)
            if v.name in self.defaults:
                entry["default"] = self.defaults[v.name]
            if v.name in given:
                entry["value"] = given[v.name]
            if f"{v.name}:inputs" in self.defaults:
                entry["input_defaults"] = self.defaults[f"{v.name}:inputs"]
            if f"{v.name}:inputs" in given:
                entry["input_values"] = given[f"{v.name}:inputs"]
            uniforms.append(entry)
        textures = [{"uniform": v.name, "unit": self.texture_unit(v),
                     "colour_space": colour_space(v.name), **TEXTURE,
                     **({"image": image} if material and (image := image_of(material, v))
                        else {})}
                    for v in self.samplers]
        extra = {} if objects is None else {"objects": [self._object(*o) for o in objects]}
        return {
            "manifest_version": 2,
            "shadergen": __version__,
            "name": self.name,
            "key": self.key,
            "title": self.title,
            "target": self.spec.target,
            "precision": precision,
            "material": {
                "diffuse": _term_json(m.diffuse, self.default_options.get("diffuse"),
                                      self.departures.get("diffuse", ())),
                "specular": _term_json(m.specular, self.default_options.get("specular"),
                                       self.departures.get("specular", ())),
                "quantizer": m.quantizer,
                "kd_source": m.kd_source,
                "double_sided": m.double_sided,
                "maps": list(m.maps),
                "alpha_mode": m.alpha_mode,
            },
            "lights": {kind: count for kind, count in self.spec.lights},
            "light_kinds": {name: dict(entry) for name, entry in self.light_kinds.items()},
            "light_loops": self.spec.light_loops,
            "light_form": _form_name(self.spec.light_loops, self.spec.light_step),
            "light_step": self.spec.light_step,
            "conventions": CONVENTIONS,
            "attributes": [_entry(v) for v in self.attributes],
            "varyings": [_entry(v) for v in self.varyings],
            "uniforms": uniforms,
            "textures": textures,
            # the GLSL extensions the fragment shader enables (ES 1.00's derivatives)
            "extensions": list(self.extensions),
            "guards": [{"name": c.name, "value": float(c.value(precision)), "why": c.why,
                        **({"changes_model": c.changes_model} if c.changes_model else {})}
                       for c in self.constants],
            "limits": dict(self.limits),
            # whether the pair ends in an output stage (docs/output.md)
            "output": manifest_section(self.spec.output),
            **extra,
        }

    def _object(self, index: int, name: str, material: Material) -> dict[str, Any]:
        """One entry of the manifest's ``objects``: the object's material values."""
        if material.structure != self.spec.material:
            raise ValueError(f"manifest_for: object {name!r} has another material structure "
                             "than the pair's")
        given = _given(material, None)
        out: dict[str, Any] = {"index": index, "name": name,
                               "values": {v.name: given[v.name] for v in self.uniforms
                                          if v.name in given}}
        images = {v.name: image for v in self.samplers
                  if (image := image_of(material, v)) is not None}
        if images:
            out["images"] = images
        return out

    def manifest_json(self, material: Material | None = None,
                      lights: LightSet | None = None,
                      objects: Sequence[SceneObjectValues] | None = None) -> str:
        return json.dumps(self.manifest_for(material, lights, objects), indent=2) + "\n"


def _form_name(loops: bool, step: int) -> str:
    """The light form a pair is written in (compose/forms.py): never ``auto``."""
    return ("loops" + (str(step) if step > 1 else "")) if loops else "unrolled"


def _entry(v: Variable) -> dict[str, Any]:
    out: dict[str, Any] = {"name": v.name, "type": v.glsl_type}
    if v.stage:
        out["stage"] = v.stage
    out["meaning"] = v.meaning
    if v.space:
        out["space"] = v.space
    if v.array:
        out["array_length"] = v.array
    if v.location is not None:
        out["location"] = v.location
    if v.mesh:
        out["mesh"] = v.mesh
    if v.feed is not None:
        out["feed"] = dict(v.feed)
    return out


def _json_value(value: Any) -> Any:
    if isinstance(value, tuple):
        return [float(x) for x in value]
    return float(value) if isinstance(value, (int, float)) else value


def _given(material: Material | None, lights: LightSet | None) -> dict[str, Any]:
    """Uniform name -> the value the user gave (scene space for lights)."""
    out: dict[str, Any] = {}
    if material is not None:
        for key, value in material.colours.items():
            out[f"u{camel(key)}"] = _json_value(value)
        for term in (material.diffuse, material.specular):
            if term is not None:
                for name, value in term.params.items():
                    out[term.module.uniform_name(name)] = _json_value(value)
        if material.quantizer is not None:
            for name, value in material.quantizer_params.items():
                out[material.quantizer.uniform_name(name)] = _json_value(value)
        if "normal" in material.maps:
            out[NORMAL_SCALE] = material.normal_scale
        if "occlusion" in material.maps:
            out[OCCLUSION_STRENGTH] = material.occlusion_strength
        if material.alpha_mode != "opaque":
            out["uAlpha"], out["uAlphaCutoff"] = material.alpha, material.alpha_cutoff
    if lights is not None:
        for kind in dict(lights.counts):
            items = lights.of_kind(kind)
            module = items[0].module
            per: dict[str, list[Any]] = {}
            for item in items:
                for name, value in _light_values(module, item.params).items():
                    per.setdefault(name, []).append(value)
            for d in module.derived:
                inputs = {i: [_json_value(item.params[i]) for item in items] for i in d.inputs}
                out[f"{module.uniform_name(d.name)}:inputs"] = (
                    inputs if len(items) > 1 else {i: v[0] for i, v in inputs.items()})
            for name, values in per.items():
                out[name] = values if len(values) > 1 else values[0]
    return out


def _light_values(module: type[Module], params: Mapping[str, Any]) -> dict[str, Any]:
    """A light's uniforms as given, in scene space (the feed says how to move them)."""
    out = {module.uniform_name(p.name): _json_value(params[p.name])
           for p in module.params if p.uniform}
    for d in module.derived:
        out[module.uniform_name(d.name)] = _json_value(
            d.value(module.name, *(params[name] for name in d.inputs)))
    return out


def _term_json(term: Term | None, defaults: Mapping[str, str] | None,
               departures: tuple[str, ...]) -> dict[str, Any] | None:
    if term is None:
        return None
    return {"model": term[0], "options": dict(term[1]), "default_options": dict(defaults or {}),
            "departures": list(departures)}
