"""A material: which diffuse/specular/toon terms (structure) and their values."""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from . import api_checks
from .errors import UserError, show, type_name, unknown_name
from .maps import (MAP_PARAMS, METALLIC_ROUGHNESS, NORMAL_SCALE, OCCLUSION_STRENGTH, Sampling,
                   check_map_texcoords, check_maps, check_sampling, structure_maps)
from .modules import BrdfModule, Module, QuantizerModule, camel
from .params import INF_PARAM_RANGE, Param, Value
from .registry import DEFAULT_REGISTRY, Registry

#: where Kd comes from: its uniform, a texture, the vertex colours, or a texture times the
#: vertex colours (glTF's baseColorTexture beside COLOR_0)
KD_SOURCES = ("uniform", "texture", "vertex", "texture_vertex")
#: the sources that sample Kd's texture, and those that read the vertex colours
KD_TEXTURED = ("texture", "texture_vertex")
KD_COLOURED = ("vertex", "texture_vertex")
#: how a material's alpha (its base colour's: uAlpha times Kd's texture's) covers: glTF's
#: alphaMode. "mask" discards a fragment below the cutoff, "blend" writes it as the output's
#: alpha, for a back-to-front draw with blending (runtime.scene)
ALPHA_MODES = ("opaque", "mask", "blend")
#: the alpha values' declarations, as a module's parameters
ALPHA_PARAMS = {
    "alpha": Param("alpha", "float", 1.0, 0.0, 1.0, "base colour alpha (glTF's "
                   "baseColorFactor[3]), times Kd's texture's alpha"),
    "alpha_cutoff": Param("alpha_cutoff", "float", 0.5, 0.0, 1e6, "alpha below which a "
                          "masked fragment is discarded (glTF's alphaCutoff; past 1, all)"),
}

COLOUR_PARAMS = {
    "ka": Param("ka", "vec3", (1.0, 1.0, 1.0), *INF_PARAM_RANGE, "ambient colour Ka"),
    "kd": Param("kd", "vec3", (0.8, 0.8, 0.8), *INF_PARAM_RANGE, "diffuse colour Kd"),
    "ks": Param("ks", "vec3", (1.0, 1.0, 1.0), *INF_PARAM_RANGE, "specular colour Ks"),
}


@dataclass(frozen=True)
class Term:
    """One BRDF of a material: the module, its checked parameters, its formula variants."""

    module: type[BrdfModule]
    params: Mapping[str, Value]
    options: tuple[tuple[str, str], ...]

    @property
    def structure(self) -> tuple[str, tuple[tuple[str, str], ...]]:
        return (self.module.name, self.options)


@dataclass(frozen=True)
class MaterialStructure:
    """What decides the GLSL text of a material (the cache key's part)."""

    diffuse: tuple[str, tuple[tuple[str, str], ...]] | None
    specular: tuple[str, tuple[tuple[str, str], ...]] | None
    quantizer: str | None
    kd_source: str
    #: back faces shaded with the normal turned towards them (glTF's doubleSided); out of
    #: the repr, which area.groups seeds its samples from: one-sided structures keep theirs
    double_sided: bool = field(default=False, repr=False)
    #: the material's maps by name, in maps.MAPS's order (shadergen/maps.py); out of the
    #: repr for the same reason
    maps: tuple[str, ...] = field(default=(), repr=False)
    #: ALPHA_MODES' "opaque", "mask" or "blend"; out of the repr likewise
    alpha_mode: str = field(default="opaque", repr=False)
    #: a normal map's frame from the mesh's tangents (glTF's TANGENT), not from
    #: screen-space derivatives; out of the repr likewise
    tangent_frame: bool = field(default=False, repr=False)
    #: the maps read through the second texcoord stream (texcoords1), in maps.MAPS's
    #: order; out of the repr likewise
    second_texcoords: tuple[str, ...] = field(default=(), repr=False)


@dataclass(frozen=True)
class Material:
    """Build with :func:`material`; every value here has been checked."""

    diffuse: Term | None
    specular: Term | None
    quantizer: type[QuantizerModule] | None
    quantizer_params: Mapping[str, Value]
    colours: Mapping[str, Value]
    kd_source: str = "uniform"
    texture: str | None = None
    #: back faces shaded with the normal turned towards them (glTF's doubleSided); the
    #: runtime draws both sides of every object unless told to cull (Scene.add)
    double_sided: bool = False
    registry: Registry = field(default=DEFAULT_REGISTRY, compare=False, repr=False)
    #: map name -> image (a path, as ``texture``), shadergen/maps.py
    maps: Mapping[str, str] = field(default_factory=dict)
    #: the normal map's scale on the texel's x and y (glTF's normalTexture.scale)
    normal_scale: float = 1.0
    #: ALPHA_MODES; the base colour's alpha and a mask's cutoff (ALPHA_PARAMS)
    alpha_mode: str = "opaque"
    alpha: float = 1.0
    alpha_cutoff: float = 0.5
    #: how each texture is sampled, by its field (``texture``, ``normal_map``, ...);
    #: absent: maps.Sampling()'s defaults
    sampling: Mapping[str, Sampling] = field(default_factory=dict)
    #: a normal map's frame from the mesh's tangents and bitangents (runtime.mesh.Mesh),
    #: not from screen-space derivatives
    tangent_frame: bool = False
    #: the maps that read the mesh's second texcoord stream (texcoords1)
    second_texcoords: tuple[str, ...] = ()
    #: how much of the occlusion map's darkening the ambient term takes (glTF's
    #: occlusionTexture.strength)
    occlusion_strength: float = 1.0

    @property
    def structure(self) -> MaterialStructure:
        return MaterialStructure(
            self.diffuse.structure if self.diffuse else None,
            self.specular.structure if self.specular else None,
            self.quantizer.name if self.quantizer else None,
            self.kd_source,
            self.double_sided,
            structure_maps(dict(self.maps)),
            self.alpha_mode,
            self.tangent_frame and "normal" in self.maps,
            self.second_texcoords,
        )

    def uniform_values(self) -> dict[str, Any]:
        """Every material uniform's value by GLSL name (the program ignores those it lacks)."""
        values: dict[str, Any] = {f"u{camel(k)}": v for k, v in self.colours.items()}
        for term in (self.diffuse, self.specular):
            if term is not None:
                for suffix, v in term.module.uniform_values(term.params).items():
                    values[f"u{term.module.prefix()}{suffix}"] = v
        if self.quantizer is not None:
            for suffix, v in self.quantizer.uniform_values(self.quantizer_params).items():
                values[f"u{self.quantizer.prefix()}{suffix}"] = v
        if "normal" in self.maps:
            values[NORMAL_SCALE] = self.normal_scale
        if "occlusion" in self.maps:
            values[OCCLUSION_STRENGTH] = self.occlusion_strength
        if self.alpha_mode != "opaque":
            values["uAlpha"] = self.alpha
            values["uAlphaCutoff"] = self.alpha_cutoff
        return values

    def with_params(self, **changes: object) -> Material:
        """A copy with parameter values changed (the structure, so the key, stays): the
        flat names of :func:`material`'s ``**params``, and ``ka``, ``kd``, ``ks``."""
        chosen = self.chosen()
        label = f"{_label(chosen)}.with_params"
        colours = dict(self.colours)
        for name in [n for n in changes if n in COLOUR_PARAMS]:
            colours[name] = COLOUR_PARAMS[name].check("material", changes.pop(name))
        routed = route_flat(chosen, changes, _unknown(label, chosen, self.registry),
                            _ambiguous(label, "material(...)"))
        diffuse, specular = self.diffuse, self.specular
        if diffuse and routed["diffuse"]:
            diffuse = _term(diffuse.module, {**diffuse.params, **routed["diffuse"]},
                            dict(diffuse.options))
        if specular and routed["specular"]:
            specular = _term(specular.module, {**specular.params, **routed["specular"]},
                             dict(specular.options))
        qparams = dict(self.quantizer_params)
        if self.quantizer:
            qparams = self.quantizer.resolve_params({**qparams, **routed["toon"]})
        return Material(diffuse, specular, self.quantizer, qparams, colours, self.kd_source,
                        self.texture, self.double_sided, self.registry, self.maps,
                        self.normal_scale, self.alpha_mode, self.alpha, self.alpha_cutoff,
                        self.sampling, self.tangent_frame, self.second_texcoords,
                        self.occlusion_strength)

    def chosen(self) -> list[tuple[str, type[Module]]]:
        """The chosen terms by role ("diffuse", "specular", "toon"), as :func:`route_flat`
        takes them."""
        return [(role, module) for role, module in (
            ("diffuse", self.diffuse.module if self.diffuse else None),
            ("specular", self.specular.module if self.specular else None),
            ("toon", self.quantizer)) if module is not None]


#: the roles a flat value is routed to
ROLES = ("diffuse", "specular", "toon")


def route_flat(chosen: Sequence[tuple[str, type[Module]]], flat: Mapping[str, object],
               unknown: Callable[[str], UserError],
               ambiguous: Callable[[str, list[type[Module]]], UserError] | None = None,
               ) -> dict[str, dict[str, object]]:
    """Flat values (``sigma2 = 0.3``, ``ns = 32``) to the chosen term that declares each,
    by role: the one routing of a scene file's [objects.material], ``--param``,
    :func:`material`'s ``**params`` and :meth:`Material.with_params`. A name no chosen term
    declares raises ``unknown(name)``; one that two declare, ``ambiguous(name, modules)``
    (None: the first term's, as a scene file has no other way to name it)."""
    routed: dict[str, dict[str, object]] = {role: {} for role in ROLES}
    for name, value in flat.items():
        owners = [(role, mod) for role, mod in chosen if name in mod.params_by_name()]
        if not owners:
            raise unknown(name)
        if len(owners) > 1 and ambiguous is not None:
            raise ambiguous(name, [mod for _, mod in owners])
        routed[owners[0][0]][name] = value
    return routed


def material_shape(chosen: Sequence[tuple[str, type[Module]]]) -> str:
    """The flat names a material takes, each with its model and meaning."""
    return ", ".join([", ".join(COLOUR_PARAMS) + " (colours)"] + [
        f"{p.name} ({mod.name}: {p.meaning})" for _, mod in chosen for p in mod.params])


def _label(chosen: Sequence[tuple[str, type[Module]]]) -> str:
    """``material('oren_nayar', 'blinn_phong', toon=True)``, as the material was built."""
    names = dict((role, mod.name) for role, mod in chosen)
    args = [show(names.get("diffuse")), show(names.get("specular"))]
    if "toon" in names:
        args.append("toon=True" if names["toon"] == "toon" else f"toon={show(names['toon'])}")
    return f"material({', '.join(args)})"


def _unknown(label: str, chosen: Sequence[tuple[str, type[Module]]],
             registry: Registry) -> Callable[[str], UserError]:
    def error(name: str) -> UserError:
        accepted = [*COLOUR_PARAMS, *(p.name for _, mod in chosen for p in mod.params)]
        close = difflib.get_close_matches(name, accepted, n=1)
        others = [mod.name for mod in (*registry.diffuse.values(), *registry.specular.values(),
                                       *registry.quantizers.values())
                  if name in mod.params_by_name()]
        hint = f" (did you mean '{close[0]}'?)" if close else \
            f" (a parameter of {', '.join(others)}, not chosen)" if others else ""
        return UserError(f"{label}: no parameter {show(name)}{hint}; this material takes "
                         f"{material_shape(chosen)}")
    return error


def _ambiguous(label: str, instead: str) -> Callable[[str, list[type[Module]]], UserError]:
    def error(name: str, owners: list[type[Module]]) -> UserError:
        return UserError(f"{label}: {show(name)} is a parameter of both "
                         f"{' and '.join(m.name for m in owners)}, so a flat {name} is "
                         f"ambiguous; give it to one in {instead}: diffuse_params="
                         f"{{{name!r}: ...}} or specular_params={{{name!r}: ...}}")
    return error


def _term(module: type[BrdfModule], params: Mapping[str, object],
          options: Mapping[str, str] | None) -> Term:
    values = module.resolve_params(params)
    module.check_params(values)
    return Term(module, values, module.resolve_options(options))


def material(
    diffuse: str | None = "lambert",
    specular: str | None = None,
    *,
    toon: bool | str = False,
    ka: object = None,
    kd: object = None,
    ks: object = None,
    kd_source: str = "uniform",
    texture: str | None = None,
    double_sided: bool = False,
    maps: Mapping[str, str] | None = None,
    normal_scale: float = 1.0,
    alpha_mode: str = "opaque",
    alpha: float = 1.0,
    alpha_cutoff: float = 0.5,
    sampling: Mapping[str, Sampling] | None = None,
    tangent_frame: bool = False,
    map_texcoords: Mapping[str, int] | None = None,
    occlusion_strength: float = 1.0,
    diffuse_params: Mapping[str, object] | None = None,
    specular_params: Mapping[str, object] | None = None,
    toon_params: Mapping[str, object] | None = None,
    diffuse_options: Mapping[str, str] | None = None,
    specular_options: Mapping[str, str] | None = None,
    registry: Registry = DEFAULT_REGISTRY,
    **params: float | Sequence[float],
) -> Material:
    """A checked material. ``toon=True`` (or a quantizer name) adds the toon steps.

    ``params`` are the models' values flat, with the names a scene file's
    [objects.material] and ``--param`` use (``sigma2=0.3, ns=32``), each routed to the
    chosen diffuse, specular or toon model that declares it. ``diffuse_params``,
    ``specular_params`` and ``toon_params`` (the older, nested shape) are accepted too;
    a name given both ways, in no chosen model, or in two of them is a UserError that
    shows the shape this material takes. ``texture`` is an image path and implies
    ``kd_source="texture"`` unless ``kd_source="texture_vertex"`` (the texture times the
    vertex colours, as glTF multiplies baseColorTexture and COLOR_0). ``double_sided``: a back face is shaded with its normal
    turned towards it (glTF's doubleSided), else with the front's. ``maps``: map name ->
    image path, for ``normal`` (scaled on x and y by ``normal_scale``),
    ``metallic_roughness`` (the metallic_roughness term's metallic and roughness times its
    B and G) and ``emissive`` (Ka times its colour), shadergen/maps.py. ``alpha_mode``
    (ALPHA_MODES, glTF's alphaMode) with ``alpha`` (times Kd's texture's alpha) and, for
    "mask", ``alpha_cutoff``. ``sampling``: a texture's filters and wraps by its field
    (``texture``, ``normal_map``, ...: maps.Sampling), glTF's samplers. ``tangent_frame``:
    a normal map's frame from the mesh's tangents (glTF's TANGENT) rather than from
    screen-space derivatives. ``map_texcoords``: map name -> the texcoord stream it reads,
    0 (the mesh's ``texcoords``, Kd's texture's, the default) or 1 (its ``texcoords1``:
    glTF's second set, or a transform of its own). ``occlusion_strength``: how much of an
    ``occlusion`` map's darkening (its R) the ambient term takes (glTF's strength); a
    ``metallic_roughness`` material's Ka is its emission (black by default), never occluded.
    """
    # argument checks: a wrong type is a UserError naming the argument
    diffuse = api_checks.check_name_argument(diffuse, "material(diffuse)")
    specular = api_checks.check_name_argument(specular, "material(specular)")
    if not isinstance(toon, str):
        toon = api_checks.check_bool_argument(toon, "material(toon)")
    kd_source = api_checks.check_name_argument(kd_source, "material(kd_source)",
                                               allow_none=False) or "uniform"
    texture = api_checks.check_texture_argument(texture, "material(texture)")
    double_sided = api_checks.check_bool_argument(double_sided, "material(double_sided)")
    map_images = check_maps(dict(maps) if isinstance(maps, Mapping) else maps,
                            "material(maps)")
    normal_scale = float(MAP_PARAMS["normal_scale"].check("material", normal_scale))  # type: ignore[arg-type]
    occlusion_strength = float(MAP_PARAMS["occlusion_strength"].check(  # type: ignore[arg-type]
        "material", occlusion_strength))
    alpha_mode = api_checks.check_name_argument(alpha_mode, "material(alpha_mode)",
                                                allow_none=False) or "opaque"
    if alpha_mode not in ALPHA_MODES:
        raise unknown_name("alpha mode", str(alpha_mode), ALPHA_MODES)
    alpha = float(ALPHA_PARAMS["alpha"].check("material", alpha))  # type: ignore[arg-type]
    alpha_cutoff = float(ALPHA_PARAMS["alpha_cutoff"].check("material", alpha_cutoff))  # type: ignore[arg-type]
    tangent_frame = api_checks.check_bool_argument(tangent_frame, "material(tangent_frame)")
    second_texcoords = check_map_texcoords(
        dict(map_texcoords) if isinstance(map_texcoords, Mapping) else map_texcoords,
        map_images, "material(map_texcoords)")
    samplings = check_sampling(dict(sampling) if isinstance(sampling, Mapping) else sampling,
                               "material(sampling)")
    diffuse_params, specular_params, toon_params, diffuse_options, specular_options = (
        api_checks.check_mapping_argument(value, f"material({name})") for name, value in (
            ("diffuse_params", diffuse_params), ("specular_params", specular_params),
            ("toon_params", toon_params), ("diffuse_options", diffuse_options),
            ("specular_options", specular_options)))
    api_checks.check_registry_argument(registry, "material(registry)")
    if texture is not None and kd_source not in KD_TEXTURED:
        kd_source = "texture"
    if kd_source not in KD_SOURCES:
        raise unknown_name("kd source", str(kd_source), KD_SOURCES)
    dmod = registry.brdf("diffuse", diffuse) if diffuse else None
    smod = registry.brdf("specular", specular) if specular else None
    q = registry.quantizer("toon" if toon is True else str(toon)) if toon else None
    chosen: list[tuple[str, type[Module]]] = [(role, module) for role, module in (
        ("diffuse", dmod), ("specular", smod), ("toon", q)) if module is not None]
    label = _label(chosen)
    flat = route_flat(chosen, params, _unknown(label, chosen, registry),
                      _ambiguous(label, "material(...)"))
    nested = {"diffuse": diffuse_params or {}, "specular": specular_params or {},
              "toon": toon_params or {}}
    for role in ROLES:
        for name in flat[role].keys() & nested[role].keys():
            raise UserError(f"{label}: {show(name)} is given twice, as {name}= and in "
                            f"{role}_params; give it once (flat: this material takes "
                            f"{material_shape(chosen)})")
    d = _term(dmod, {**nested["diffuse"], **flat["diffuse"]}, diffuse_options) \
        if dmod else None
    s = _term(smod, {**nested["specular"], **flat["specular"]}, specular_options) \
        if smod else None
    for role, term, given in (("diffuse", d, diffuse_params or diffuse_options),
                              ("specular", s, specular_params or specular_options)):
        if term is None and given:
            raise UserError(f"{role} parameters given but the material has no {role} term")
    if q is None and toon_params:
        raise UserError("toon parameters given but the material has no toon")
    if q is not None and s is not None and s.module.coloured():
        raise UserError(f"{q.name} steps a float D and S, but {s.module.name} returns its "
                        "own colour (vec3): use it without toon")
    qparams = q.resolve_params({**nested["toon"], **flat["toon"]}) if q else {}
    colours = {}
    for name, given_value in (("ka", ka), ("kd", kd), ("ks", ks)):
        param = COLOUR_PARAMS[name]
        default = param.default
        if name == "ka" and s is not None and s.module.ambient_function:
            default = (0.0, 0.0, 0.0)  # its Ka is its emission (glTF's default: none)
        colours[name] = param.check("material", default if given_value is None
                                    else given_value)
    if d is None and kd_source != "uniform" and not (s is not None and s.module.coloured()):
        raise UserError(f"kd_source = '{kd_source}' needs a diffuse term (or a coloured "
                        "specular term, as metallic_roughness, whose base colour Kd is)")
    if METALLIC_ROUGHNESS in map_images and (s is None or s.module.name != METALLIC_ROUGHNESS):
        raise UserError(f"material(maps): a {METALLIC_ROUGHNESS} map feeds the "
                        f"{METALLIC_ROUGHNESS} term's metallic and roughness, and this "
                        f"material's specular term is {show(s.module.name if s else None)}")
    return Material(d, s, q, qparams, colours, kd_source, texture, double_sided, registry,
                    map_images, normal_scale, alpha_mode, alpha, alpha_cutoff, samplings,
                    tangent_frame, second_texcoords, occlusion_strength)




def check_material_argument(material: object, argument: str = "material"
                            ) -> Material | MaterialStructure:
    """A Material (from ``material(...)``) or a MaterialStructure."""
    if isinstance(material, (Material, MaterialStructure)):
        return material
    hint = f"; build one with material({material!r})" if isinstance(material, str) else \
        "; build one with material(...)"
    raise UserError(f"{argument} = {show(material)} must be a Material, not "
                    f"{type_name(material)}{hint}")
