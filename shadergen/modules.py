"""What a light or BRDF module declares: parameters, uniforms, GLSL calls, snippets.

A module is a class with class attributes only (data, not behaviour), plus one
or more real ``.glsl`` files beside it. The composer, validation, the manifest,
``shadergen list``, the accuracy harness and the docs all read these
declarations; adding a module never touches the composer.

This module is data and the rules that read it; it knows no layer above it. The hooks
the accuracy harness calls (a module's float64 ``reference``, its ``error_budget``,
its ``stiff_cases``) are the harness's interface, declared as Protocols in
shadergen/accuracy/hooks.py; a module that is in the accuracy table defines them as
classmethods beside its declaration.
"""

from __future__ import annotations

import inspect
import re
from collections.abc import Mapping
from dataclasses import dataclass
from enum import Enum, EnumMeta
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from .errors import UserError, unknown_name
from .params import PARAM_KINDS, Derived, Param, Value, resolve
from .spaces import to_camera

IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class _NeedType(EnumMeta):
    """``Need.X`` for a name that is no member: an error naming the members (a bare
    ``AttributeError: X`` said nothing of what to write)."""

    def __getattr__(cls, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        members = ", ".join(f"Need.{n}" for n in cls.__members__)
        raise AttributeError(f"Need has no member {name!r}; the members are {members}")


class Need(str, Enum, metaclass=_NeedType):
    """A quantity a module reads at the fragment (the leave-out table of docs/design.md).
    ``Need.T`` and ``Need.P`` are the short names of ``Need.TANGENT`` and
    ``Need.POSITION``: the names the GLSL arguments and a light's ``Call`` use."""

    N = "N"  # camera-space unit normal
    L = "L"  # unit vector towards the light
    V = "V"  # unit vector towards the eye
    H = "H"  # unit half vector between L and V
    POSITION = "P"  # camera-space fragment position
    TEXCOORD = "uv"  # texture coordinates
    TANGENT = "T"  # camera-space unit tangent
    T = "T"  # alias: the same member as TANGENT
    P = "P"  # alias: the same member as POSITION


#: the order in which vectors are passed to a BRDF function
VECTOR_ORDER = (Need.N, Need.TANGENT, Need.L, Need.V, Need.H)

#: what a light's call may name besides its own uniforms, and the Need each is
FRAGMENT_ARGUMENTS: dict[str, Need] = {"P": Need.POSITION, "N": Need.N, "T": Need.TANGENT,
                                       "V": Need.V, "L": Need.L, "uv": Need.TEXCOORD}


@dataclass(frozen=True, init=False)
class Call:
    """A GLSL function of a module's snippet and the arguments it takes, in order:
    fragment quantities (``P``, ``N``, ``T``, ``V``, ``L``, ``uv``) and the module's
    own uniforms by parameter name. ``Call("positionalL", "P", "position")`` is
    written ``positionalL(vPosition, uPositionalPosition)``."""

    function: str
    args: tuple[str, ...]

    def __init__(self, function: str, *args: str) -> None:
        object.__setattr__(self, "function", function)
        object.__setattr__(self, "args", tuple(args))


@dataclass(frozen=True)
class Uniform:
    """A uniform a module reads; ``name`` is appended to the module's prefix."""

    name: str
    glsl_type: str
    meaning: str
    space: str = ""  # "camera" for values the CPU moves into camera space each frame
    #: the parameter that feeds it ("" for a derived uniform), and how
    param: str = ""
    kind: str = ""  # the parameter's kind (a name of params.PARAM_KINDS) or "derived"


def camel(name: str) -> str:
    """``angle_min`` -> ``AngleMin``."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))


def spelling(kind: str, options: tuple[tuple[str, str], ...],
             defaults: tuple[tuple[str, str], ...]) -> str:
    """The one name of a light of ``kind`` with ``options``: the kind, then each option
    that is not its axis's default (``sphere`` + approximation karis: ``sphere_karis``),
    as a pair's name writes a BRDF's variants. It names the light's uniforms, its
    counts in a pair's key and its accuracy row."""
    default = dict(defaults)
    return "_".join([kind, *(o for axis, o in options if default.get(axis) != o)])


class Module:
    """Common declaration of lights and BRDFs."""

    name: ClassVar[str]  # what users write: "blinn_phong"
    title: ClassVar[str]  # what people read: "Blinn-Phong"
    summary: ClassVar[str] = ""
    params: ClassVar[tuple[Param, ...]] = ()
    #: uniforms computed on the CPU from params
    derived: ClassVar[tuple[Derived, ...]] = ()
    needs: ClassVar[frozenset[Need]] = frozenset()
    #: GLSL function the snippet defines (BRDFs)
    function: ClassVar[str] = ""
    #: formula variants: axis -> options, the first option is the default;
    #: option ``o`` of axis ``a`` lives in ``<stem>_<o>.glsl``
    options: ClassVar[dict[str, tuple[str, ...]]] = {}
    #: snippet file stem, next to the module's .py file; defaults to ``name``
    stem: ClassVar[str] = ""
    #: folder of the snippets; defaults to the folder of the class's source file
    snippet_dir: ClassVar[Path | None] = None

    @classmethod
    def prefix(cls) -> str:
        return camel(cls.name)

    @classmethod
    def uniforms(cls) -> tuple[Uniform, ...]:
        """One uniform per parameter that is one, then the derived ones."""
        out = [Uniform(camel(p.name), p.glsl_type, p.meaning,
                       "camera" if PARAM_KINDS[p.kind].space == "scene" else "", p.name, p.kind)
               for p in cls.params if p.uniform]
        out += [Uniform(camel(d.name), d.glsl_type, d.meaning, "", "", "derived")
                for d in cls.derived]
        return tuple(out)

    @classmethod
    def uniform_name(cls, arg: str) -> str:
        """The GLSL name of the uniform a parameter (or derived value) feeds."""
        return f"u{cls.prefix()}{camel(arg)}"

    @classmethod
    def params_by_name(cls) -> dict[str, Param]:
        return {p.name: p for p in cls.params}

    @classmethod
    def resolve_params(cls, given: Mapping[str, object]) -> dict[str, Value]:
        return resolve(cls.name, cls.params, given)

    @classmethod
    def check_params(cls, values: Mapping[str, Value]) -> None:
        """Checks that involve several parameters (e.g. angle_min <= angle_max)."""

    @classmethod
    def resolve_options(cls, given: Mapping[str, str] | None) -> tuple[tuple[str, str], ...]:
        given = dict(given or {})
        for axis in given:
            if axis not in cls.options:
                if not cls.options:
                    raise UserError(f"{cls.name} has no formula variants, got '{axis}'")
                raise unknown_name(f"variant axis of {cls.name}", axis, cls.options)
        chosen = []
        for axis, choices in cls.options.items():
            option = given.get(axis, choices[0])
            if option not in choices:
                raise unknown_name(f"{cls.name} {axis}", option, choices)
            chosen.append((axis, option))
        return tuple(chosen)

    @classmethod
    def folder(cls) -> Path:
        if cls.snippet_dir is not None:
            return Path(cls.snippet_dir)
        return Path(inspect.getfile(cls)).parent

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        """The snippet files a pair reads, without ``.glsl``: one per chosen option
        (``<stem>_<option>``), then the module's own ``<stem>``."""
        stem = cls.stem or cls.name
        return [f"{stem}_{option}" for _, option in options] + [stem]

    @classmethod
    def snippet_paths(cls, options: tuple[tuple[str, str], ...],
                      precision: str = "highp") -> list[Path]:
        """The files of :meth:`snippet_stems` that exist, in order. Each ``X.glsl``
        holds what both precisions share, and is followed by ``X_<precision>.glsl``
        where that exists: the functions whose code (not just their guard values)
        differs in that precision."""
        folder = cls.folder()
        out = []
        for stem in cls.snippet_stems(options):
            for name in (stem, f"{stem}_{precision}"):
                path = folder / f"{name}.glsl"
                if path.is_file():
                    out.append(path)
        return out

    @classmethod
    def all_snippet_paths(cls) -> list[Path]:
        """Every file any variant or precision of the module may read."""
        stems = cls.snippet_stems(()) + [f"{cls.stem or cls.name}_{x}" for x in ("lobe", "specular")]
        stems += list(getattr(cls, "specular_stems", ()))
        for axis, choices in cls.options.items():
            stems += [f"{cls.stem or cls.name}_{c}" for c in choices]
        folder = cls.folder()
        paths = [folder / f"{s}{suffix}.glsl" for s in dict.fromkeys(stems)
                 for suffix in ("", "_highp", "_mediump")]
        return [p for p in paths if p.is_file()]

    @classmethod
    def uniform_values(cls, values: Mapping[str, Value], view: np.ndarray | None = None
                       ) -> dict[str, Any]:
        """Values for :meth:`uniforms`, keyed by uniform suffix, from the parameters'
        kinds: points and directions move into camera space by ``view`` (matV)."""
        out: dict[str, Any] = {}
        for p in cls.params:
            if not p.uniform:
                continue
            out[camel(p.name)] = to_camera(p.kind, view, values[p.name])
        for d in cls.derived:
            out[camel(d.name)] = d.value(cls.name, *(values[name] for name in d.inputs))
        return out


class LightModule(Module):
    """A light kind: what it brings to a fragment, as :class:`Call` declarations.

    ``radiance`` is the light's colour at the fragment: a Call, or the name of a
    colour parameter. Incident lights also give ``to_light``: ``vec3 L``, the unit
    vector towards the light (0 where it is undefined), a Call or the name of a
    direction parameter. ``main`` writes ``L = to_light``, then adds
    ``radiance * shade(N, L, ...)``: the light never knows which BRDF it feeds.
    ``ambient`` lights have no ``to_light``: their radiance, times Ka, is added once.
    What a call names (P, N, ...) is what the light needs at the fragment."""

    ambient: ClassVar[bool] = False
    to_light: ClassVar[Call | str | None] = None
    radiance: ClassVar[Call | str]
    #: the parameter past which the light brings nothing ("": it reaches everywhere)
    range_param: ClassVar[str] = ""
    #: the kind ``light(name, range=...)`` makes: this light with a range ("": none)
    bounded_kind: ClassVar[str] = ""
    #: extended lights (docs/design.md): the incidence a term with a lobe_width takes,
    #: calls that may name ``lobe``; ``samples`` > 0: main sums that many (index ``k``)
    specular_to_light: ClassVar[Call | None] = None
    specular_radiance: ClassVar[Call | None] = None
    #: the snippet files the specular incidence reads, after the light's own (default:
    #: ``<stem>_specular``); a file the pair already has is read once
    specular_stems: ClassVar[tuple[str, ...]] = ()
    samples: ClassVar[int] = 0
    #: light options (the area lights' ``approximation``), as a BRDF's ``options``: a
    #: kind declares ``options`` and is its own default; each other choice is a *form*,
    #: a subclass that sets ``kind`` (the kind's name) and ``form_options`` (its
    #: choices) and is named by :func:`spelling` (``sphere_karis``: the sphere light with
    #: approximation karis). The registry keeps forms beside their kind
    #: (Registry.light resolves a spelling or a kind and options to one)
    kind: ClassVar[str] = ""
    form_options: ClassVar[tuple[tuple[str, str], ...]] = ()

    @classmethod
    def kind_name(cls) -> str:
        """The kind this light is (``sphere`` for ``sphere_karis``)."""
        return cls.kind or cls.name

    @classmethod
    def chosen_options(cls) -> tuple[tuple[str, str], ...]:
        """This light's options, every axis of the kind's ``options``: the defaults for
        the kind itself, ``form_options`` over them for a form."""
        return cls.resolve_options(dict(cls.form_options))

    @classmethod
    def specular_paths(cls) -> list[Path]:
        """The files the specular incidence reads (none without one)."""
        if cls.specular_to_light is None:
            return []
        stems = cls.specular_stems or (f"{cls.stem or cls.name}_specular",)
        return [cls.folder() / f"{s}.glsl" for s in stems]

    @classmethod
    def calls(cls) -> tuple[Call | str, ...]:
        return tuple(c for c in (cls.to_light, cls.radiance, cls.specular_to_light,
                                 cls.specular_radiance) if c is not None)

    @classmethod
    def requires(cls, specular: bool = False) -> frozenset[Need]:
        """What the light's calls (``specular``: its specular ones too) read, but L."""
        needs = set(cls.needs)
        extra = (cls.specular_to_light, cls.specular_radiance) if specular else ()
        for call in (cls.to_light, cls.radiance, *extra):
            if isinstance(call, Call):
                needs |= {FRAGMENT_ARGUMENTS[a] for a in call.args if a in FRAGMENT_ARGUMENTS}
        needs.discard(Need.L)
        return frozenset(needs)



class BrdfModule(Module):
    """A diffuse or specular coefficient: a GLSL function of the vectors it needs
    (in the order N, T, L, V, H) and of its parameters, returning a float.

    Terms that depend on the view but not on the light (Oren-Nayar's A, B and N.V,
    GGX's alpha) may go in a ``view_function``: ``view_type view_function(N, V, <the
    view_params>)``, a struct the snippet defines. ``function`` then takes that struct
    after its vectors, in place of the ``view_params``. With a light loop, ``main``
    computes it once per fragment, before the loop."""

    role: ClassVar[str]  # "diffuse" or "specular"
    #: GLSL function of N, V and ``view_params`` returning ``view_type`` ("": none)
    view_function: ClassVar[str] = ""
    #: GLSL struct of the light-independent terms, defined by the snippet
    view_type: ClassVar[str] = ""
    #: parameters read by ``view_function`` only (not passed to ``function``)
    view_params: ClassVar[tuple[str, ...]] = ()
    #: where the model departs from the textbook formula, one sentence each (listed in
    #: the manifest, so that another engine reproduces the same image)
    departures: ClassVar[tuple[str, ...]] = ()
    #: a GGX alpha as a Call of params in ``<stem>_lobe.glsl``: takes specular incidences
    lobe_width: ClassVar[Call | None] = None
    #: "float": a coefficient that the material's colour (Kd or Ks) multiplies; "vec3":
    #: the coloured value itself, of the material's base colour (Kd, from its kd_source),
    #: which ``function`` takes after its vectors and view (and ``reference`` as ``base=``,
    #: (n, 3)): glTF's metallic-roughness BRDF, whose Fresnel is the base colour's
    returns: ClassVar[str] = "float"
    #: a coloured term's reflection of an ambient light: the GLSL function of its base
    #: colour (Kd) and ``ambient_params`` that the ambient light's irradiance multiplies,
    #: in ``<stem>_ambient.glsl`` ("": none, the course's Ka x the ambient colour). Such a
    #: term's Ka is its emission, added once beside it
    ambient_function: ClassVar[str] = ""
    ambient_params: ClassVar[tuple[str, ...]] = ()

    @classmethod
    def coloured(cls) -> bool:
        """The term returns its own colour (``returns == "vec3"``): no Kd or Ks multiplies it."""
        return cls.returns == "vec3"

    @classmethod
    def requires(cls) -> frozenset[Need]:
        return frozenset(cls.needs)



class QuantizerModule(Module):
    """A non-realistic remap of D and S (toon); ``diffuse_params`` feed
    ``diffuse_function`` and ``specular_params`` feed ``specular_function``."""

    role: ClassVar[str] = "quantizer"
    diffuse_function: ClassVar[str]
    specular_function: ClassVar[str]
    #: the diffuse and specular parts live in ``<stem>_diffuse.glsl`` and
    #: ``<stem>_specular.glsl`` so that a material without one leaves it out
    diffuse_params: ClassVar[tuple[str, ...]]
    specular_params: ClassVar[tuple[str, ...]]

    @classmethod
    def requires(cls) -> frozenset[Need]:
        return frozenset(cls.needs)

    @classmethod
    def snippet_stems(cls, options: tuple[tuple[str, str], ...]) -> list[str]:
        stem = cls.stem or cls.name
        return [f"{stem}_diffuse", f"{stem}_specular"]

    @classmethod
    def part_paths(cls, part: str, precision: str = "highp") -> list[Path]:
        """The files of the ``diffuse`` or ``specular`` part."""
        stem = f"{cls.stem or cls.name}_{part}"
        folder = cls.folder()
        return [p for p in (folder / f"{stem}.glsl", folder / f"{stem}_{precision}.glsl")
                if p.is_file()]
