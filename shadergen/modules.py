"""What a light or BRDF module declares: parameters, uniforms, geometry needs, snippets.

A module is a class with class attributes only (data, not behaviour), plus one
or more real ``.glsl`` files beside it. The composer, validation, the manifest,
``shadergen list`` and the docs all read these declarations; adding a module
never touches the composer.
"""

from __future__ import annotations

import inspect
import re
from collections.abc import Mapping
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from .errors import UserError, unknown_name
from .params import Param, Value, resolve

IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class Need(str, Enum):
    """A geometric quantity a module reads at the fragment (DESIGN.md leave-out table)."""

    N = "N"  # camera-space unit normal
    L = "L"  # unit vector towards the light
    V = "V"  # unit vector towards the eye
    H = "H"  # unit half vector between L and V
    POSITION = "P"  # camera-space fragment position
    TEXCOORD = "uv"  # texture coordinates
    TANGENT = "T"  # camera-space unit tangent


#: the order in which vectors are passed to a BRDF function
VECTOR_ORDER = (Need.N, Need.TANGENT, Need.L, Need.V, Need.H)


@dataclass(frozen=True)
class Uniform:
    """A uniform a module reads; ``name`` is appended to the module's prefix."""

    name: str
    glsl_type: str
    meaning: str
    space: str = ""  # "camera" for values the CPU moves into camera space each frame


def camel(name: str) -> str:
    """``angle_min`` -> ``AngleMin``."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))


class Module:
    """Common declaration of lights and BRDFs."""

    name: ClassVar[str]  # what users write: "blinn_phong"
    title: ClassVar[str]  # what people read: "Blinn-Phong"
    summary: ClassVar[str] = ""
    params: ClassVar[tuple[Param, ...]] = ()
    needs: ClassVar[frozenset[Need]] = frozenset()
    #: GLSL function the snippet defines
    function: ClassVar[str]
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
        """By default each parameter is a uniform of the same type."""
        return tuple(Uniform(camel(p.name), p.glsl_type, p.meaning) for p in cls.params)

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
    def snippet_paths(cls, options: tuple[tuple[str, str], ...]) -> list[Path]:
        stem = cls.stem or cls.name
        folder = cls.folder()
        paths = [folder / f"{stem}_{option}.glsl" for _, option in options]
        main = folder / f"{stem}.glsl"
        if main.exists() or not paths:
            paths.append(main)
        return paths

    @classmethod
    def uniform_values(cls, values: Mapping[str, Value], view: np.ndarray | None = None
                       ) -> dict[str, Any]:
        """Values for :meth:`uniforms`, keyed by uniform suffix; identity by default."""
        return {camel(p.name): values[p.name] for p in cls.params}


class LightModule(Module):
    """A light kind. ``ambient`` lights add a constant (``function`` returns it).

    Incident lights define two GLSL functions of the same arguments (the geometry
    they need, then their uniforms): ``function`` returns ``vec3 L``, the unit
    vector towards the light (0 where it is undefined), which any BRDF consumes;
    ``radiance_function`` takes ``L`` first and returns the ``vec3`` radiance at
    the fragment, which ``main`` multiplies in after the BRDF."""

    ambient: ClassVar[bool] = False
    #: GLSL function returning the radiance (incident lights only)
    radiance_function: ClassVar[str] = ""


class BrdfModule(Module):
    """A diffuse or specular coefficient: a GLSL function of the vectors it needs
    (in the order N, T, L, V, H) and of its parameters, returning a float.

    Terms that depend on the view but not on the light (Oren-Nayar's A, B and N.V,
    GGX's alpha) may go in a ``view_function``: ``view_type view_function(N, V, <the
    view_params>)``, a struct the snippet defines. ``main`` calls it once per fragment,
    before the lights, and ``function`` then takes that struct after its vectors, in
    place of the ``view_params``. Unrolled lights share such terms anyway (the compiler
    merges them); a light loop would compute them on every pass (Mesa does not move
    code out of loops)."""

    role: ClassVar[str]  # "diffuse" or "specular"
    #: GLSL function of N, V and ``view_params`` returning ``view_type`` ("": none)
    view_function: ClassVar[str] = ""
    #: GLSL struct of the light-independent terms, defined by the snippet
    view_type: ClassVar[str] = ""
    #: parameters read by ``view_function`` only (not passed to ``function``)
    view_params: ClassVar[tuple[str, ...]] = ()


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
    function = ""

    @classmethod
    def part_path(cls, part: str) -> Path:
        return cls.folder() / f"{cls.stem or cls.name}_{part}.glsl"
