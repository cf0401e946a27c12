"""Every variant the accuracy table reports: each BRDF of a registry in each formula
variant, each light kind the samples can place, each quantizer, in highp (glsl330)
and mediump (es300). A module that declares no float64 ``reference`` has nothing to
be measured against: it is left out of the table and listed by :func:`no_reference`
(docs/design.md: such a module is simply absent)."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from shadergen.material import Material, material
from shadergen.registry import DEFAULT_REGISTRY, Registry

from . import hooks
from .budget import precision as precision_of
from .inputs import Group
from .reference import reference
from .samples import LIGHT_KINDS

#: (target, precision) of the table's precision axis
PRECISIONS = (("glsl330", "highp"), ("es300", "mediump"))

#: formula variants that approximate another one: (model, axis, option) -> exact option
APPROXIMATES = {("cook_torrance", "fresnel", "schlick"): "exact",
                ("blinn_phong", "normalization", "approx"): "exact",
                # glTF's implementation notes and Filament's form, against its definition
                ("metallic_roughness", "combine", "lerp_f0"): "mix",
                ("metallic_roughness", "combine", "filament"): "mix"}


@dataclass(frozen=True)
class Variant:
    """One row of the table: a material under one light kind, at one precision."""

    model: str  # what the row varies: "oren_nayar", "light", "toon"
    label: str  # "oren_nayar form=course"
    material: Material
    light_kind: str
    target: str
    precision: str
    options: tuple[tuple[str, str], ...] = ()

    @property
    def name(self) -> str:
        return f"{self.label} [{self.precision}]"

    @property
    def short(self) -> str:
        """A plot label: the model's title and its option values."""
        if self.model == "light":
            return f"{self.light_kind} light"
        if self.model == "toon":
            return "toon"
        term = self.material.diffuse or self.material.specular
        assert term is not None
        return " ".join([term.module.title, "/".join(o for _, o in self.options)]).strip()

    @property
    def is_default(self) -> bool:
        term = self.material.specular or self.material.diffuse
        if term is None or self.model in ("light", "toon"):
            return False
        return term.options == term.module.resolve_options(None)


def _option_sets(module: type) -> list[tuple[tuple[str, str], ...]]:
    axes = list(module.options.items())  # type: ignore[attr-defined]
    if not axes:
        return [()]
    return [tuple(zip([a for a, _ in axes], combo))
            for combo in itertools.product(*[opts for _, opts in axes])]


def measurable(module: type) -> bool:
    """Whether ``module`` declares a float64 ``reference`` (its own or inherited)."""
    return hooks.declares(module, "reference")


def no_reference(registry: Registry = DEFAULT_REGISTRY) -> list[tuple[str, str]]:
    """(role, name) of every module of ``registry`` that declares no ``reference``: the
    table leaves them out and measures the rest."""
    tables = (("light", registry.lights), ("diffuse", registry.diffuse),
              ("specular", registry.specular), ("toon", registry.quantizers))
    return [(role, name) for role, table in tables for name, module in table.items()
            if not measurable(module)]


def no_reference_lines(registry: Registry = DEFAULT_REGISTRY) -> list[str]:
    """One line per module :func:`no_reference` lists, for under the table."""
    return [f"  {name} ({role}): no reference, not measured (declare a float64 "
            f"`reference` classmethod to be in the table)"
            for role, name in no_reference(registry)]


#: the base colour of a coloured term's rows (BrdfModule.returns "vec3"): three different
#: channels, so that a channel mixed up or a Fresnel left grey is an error (glTF's copper,
#: the sample models' 0.955, 0.638, 0.538)
COLOURED_KD = (0.955, 0.638, 0.538)


def _base_diffuse(registry: Registry) -> str | None:
    """The diffuse term the light and quantizer rows shade with: Lambert where the
    registry has it, else its first diffuse BRDF with a reference (None: no such BRDF,
    and no light or quantizer rows)."""
    usable = [name for name, module in registry.diffuse.items() if measurable(module)]
    return "lambert" if "lambert" in usable else next(iter(usable), None)


def variants(registry: Registry = DEFAULT_REGISTRY) -> list[Variant]:
    out: list[Variant] = []
    base = _base_diffuse(registry)
    for target, prec in PRECISIONS:
        for role, table in (("diffuse", registry.diffuse), ("specular", registry.specular)):
            for name, module in table.items():
                if not measurable(module):
                    continue  # listed by no_reference()
                for options in _option_sets(module):
                    chosen = dict(options) or None
                    diffuse = role == "diffuse"
                    mat = material(name if diffuse else None, None if diffuse else name,
                                   kd=COLOURED_KD if module.coloured() else (1.0, 1.0, 1.0),
                                   ks=(1.0, 1.0, 1.0),
                                   diffuse_options=chosen if diffuse else None,
                                   specular_options=None if diffuse else chosen,
                                   registry=registry)
                    label = " ".join([name, *[f"{a}={o}" for a, o in options]])
                    out.append(Variant(name, label, mat, "directional", target, prec, options))
        if base is None:
            continue
        for kind, module in registry.lights.items():
            if kind not in LIGHT_KINDS or not measurable(module):
                continue  # no sample geometry for it (samples.py), or no reference
            mat = material(base, kd=(1.0, 1.0, 1.0), ka=(1.0, 1.0, 1.0), registry=registry)
            out.append(Variant("light", f"{kind} light ({base})", mat, kind, target, prec))
        for name, module in registry.quantizers.items():
            if not measurable(module):
                continue
            specular = "blinn_phong" if "blinn_phong" in registry.specular and \
                measurable(registry.specular["blinn_phong"]) else None
            toon = material(base, specular, toon=name, kd=(1.0, 1.0, 1.0),
                            ks=(1.0, 1.0, 1.0), registry=registry)
            label = " + ".join(t for t in (base, specular) if t)
            out.append(Variant("toon", f"{name} ({label})", toon, "directional",
                               target, prec))
    return out


def model_error(variant: Variant, groups: list[Group]) -> float | None:
    """max |reference of this variant - reference of the variant it approximates|."""
    term = variant.material.specular or variant.material.diffuse
    if term is None:
        return None
    for axis, option in term.options:
        exact = APPROXIMATES.get((term.module.name, axis, option))
        if exact is None:
            continue
        options = {**dict(term.options), axis: exact}
        role = term.module.role
        worst = 0.0
        p = precision_of(variant.precision)
        for g in groups:
            m = g.material
            params = term_params(g.material, role)
            diffuse = role == "diffuse"
            other = material(m.diffuse.module.name if m.diffuse else None,
                             m.specular.module.name if m.specular else None,
                             registry=m.registry, kd=m.colours["kd"], ks=m.colours["ks"],
                             diffuse_options=options if diffuse else None,
                             specular_options=None if diffuse else options,
                             diffuse_params=params if diffuse else None,
                             specular_params=None if diffuse else params)
            alt = Group(g.positions, g.normals, other, g.lights, g.model_view)
            worst = max(worst, float(np.max(np.abs(reference(alt, p) - reference(g, p)))))
        return worst
    return None


def term_params(m: Material, role: str) -> dict[str, object]:
    term = m.diffuse if role == "diffuse" else m.specular
    return dict(term.params) if term is not None else {}
