"""Which light kinds, BRDFs and quantizers exist: a value with identity.

A registry maps names to module classes. Every module that is not the unmodified
built-in (a user module, a built-in replaced, a module re-registered with new
GLSL, a built-in snippet edited on disk) has a digest of its declaration and its
snippet files; the digests of a pair's modules are part of its key. So a changed
module never meets a program composed from its old self, in this registry or
any other. Each registry keeps its own cache of composed pairs.

The registry knows declarations and nothing above them: registering checks the
declaration (declaration.py) and then runs :data:`GLSL_CHECK` on the module's GLSL, a
callable that the validation layer above installs (shadergen/module_check.py: the
snippets compiled alone, then one composed pair), so this module imports neither
glslang nor the composer.
"""

from __future__ import annotations

import hashlib
import itertools
import os
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from .declaration import check_declaration
from .errors import UserError, unknown_name
from .lights import BUILTIN_LIGHTS
from .materials import BUILTIN_DIFFUSE, BUILTIN_QUANTIZERS, BUILTIN_SPECULAR
from .modules import BrdfModule, LightModule, Module, QuantizerModule, spelling

_CACHE_SIZE = 512


class CachedPair(Protocol):
    """What the pair cache holds (shadergen.compose's ShaderPair): a value with a key."""

    @property
    def key(self) -> str: ...


#: the names three.js and glTF users type for a built-in, by table: each is accepted
#: wherever a name is read (the CLI's flags, scene files, the Python API, through
#: Registry.light and Registry.brdf) and becomes the built-in's own name, so a pair, its
#: key and its manifest are the same whichever was written; ``shadergen list`` shows them.
#: A module registered under an alias's name is that module, not the alias.
ALIASES: dict[str, dict[str, str]] = {
    # three.js's PointLight, glTF KHR_lights_punctual's "point"
    "light": {"point": "positional"},
    # the microfacet lobe of three.js's MeshStandardMaterial and glTF's metallic-roughness
    "specular": {"ggx": "cook_torrance"},
}


def aliases(table: str, known: Mapping[str, object]) -> dict[str, str]:
    """The aliases of ``table`` ("light", "diffuse", "specular", "quantizer") whose name
    ``known`` holds and that no module of ``known`` is named by."""
    return {a: n for a, n in ALIASES.get(table, {}).items() if n in known and a not in known}


#: the check registration runs on a module's GLSL unless ``check_glsl`` is false:
#: installed by shadergen.module_check (the validation layer, which the package imports)
GLSL_CHECK: list[Callable[[type[Module]], None]] = []


def install_glsl_check(check: Callable[[type[Module]], None]) -> None:
    """Make ``check`` the GLSL check of every registration (replacing any earlier one)."""
    GLSL_CHECK[:] = [check]


@dataclass
class _Identity:
    paths: tuple[Path, ...]
    stamps: tuple[tuple[int, int], ...]
    digest: str


@dataclass(eq=False)
class Registry:
    lights: dict[str, type[LightModule]] = field(default_factory=dict)
    diffuse: dict[str, type[BrdfModule]] = field(default_factory=dict)
    specular: dict[str, type[BrdfModule]] = field(default_factory=dict)
    quantizers: dict[str, type[QuantizerModule]] = field(default_factory=dict)
    #: the light forms (a kind with other options: ``sphere_karis``) by their spelling;
    #: ``lights`` holds the kinds (modules.LightModule.kind)
    forms: dict[str, type[LightModule]] = field(default_factory=dict)
    #: composed pairs by key (an LRU)
    pairs: OrderedDict[str, CachedPair] = field(default_factory=OrderedDict, repr=False)
    _identities: dict[type[Module], _Identity] = field(default_factory=dict, repr=False)

    def __repr__(self) -> str:
        """Short, for it is in help()'s signatures as a default argument (the dataclass's
        repr listed every module class): ``DEFAULT_REGISTRY`` or the counts."""
        if self is globals().get("DEFAULT_REGISTRY"):
            return "DEFAULT_REGISTRY"
        return (f"Registry(lights={len(self.lights)}, diffuse={len(self.diffuse)}, "
                f"specular={len(self.specular)}, quantizers={len(self.quantizers)})")

    def register(self, module: type[Module], check_glsl: bool = True) -> type[Module]:
        """Add a module class (usable as a decorator), replacing one of the same name.
        Its declaration is checked, then its snippets are compiled by glslang unless
        ``check_glsl`` is false (the built-ins are checked by ``validate --all``): the
        check the validation layer installed (:data:`GLSL_CHECK`)."""
        check_declaration(module)
        if check_glsl:
            if not GLSL_CHECK:
                raise RuntimeError("no GLSL check is installed: import shadergen (its "
                                   "module_check installs one) before registering")
            GLSL_CHECK[0](module)
        table = self._table(module)
        table[module.name] = module
        self._identities.pop(module, None)
        return module

    def _table(self, module: type[Module]) -> dict[str, Any]:
        if issubclass(module, LightModule):
            return self.forms if module.kind else self.lights
        if issubclass(module, BrdfModule):
            return self.diffuse if module.role == "diffuse" else self.specular
        return self.quantizers

    def light(self, name: str, options: Mapping[str, str] | None = None) -> type[LightModule]:
        """The light of a kind (``sphere``) or of a form's spelling (``sphere_karis``),
        with ``options`` chosen over the ones the name says (``light("sphere",
        {"approximation": "karis"})`` is ``light("sphere_karis")``). The one place a
        name becomes a light: every entry point (scene files, the CLI's counts, the
        Python API) looks lights up here."""
        if not isinstance(name, str):
            raise UserError(f"light must be a name, got {name!r}")
        module = self.lights.get(name) or self.forms.get(name)
        if module is None:  # an alias (three.js's "point"), else unknown
            every = self.light_forms()
            known = aliases("light", every)
            if name not in known:
                raise unknown_name("light", name, [*every, *known])
            module = every[known[name]]
        if not options:
            return module
        kind = self.lights.get(module.kind_name())
        if kind is None:
            raise UserError(f"light {name!r} is a form of {module.kind_name()!r}, which this "
                            "registry does not hold")
        chosen = kind.resolve_options({**dict(module.chosen_options()), **options})
        spelled = spelling(kind.name, chosen, kind.chosen_options())
        found = kind if spelled == kind.name else self.forms.get(spelled)
        if found is None or found.kind_name() != kind.name:
            raise UserError(f"the {kind.name} light has no form "
                            f"{', '.join(f'{a}={o}' for a, o in chosen)} in this registry")
        return found

    def light_forms(self) -> dict[str, type[LightModule]]:
        """Every light by its spelling: each kind, then its forms, in registry order
        (the order of a pair's light groups)."""
        out: dict[str, type[LightModule]] = {}
        for name, module in self.lights.items():
            out[name] = module
            rank = {combo: i for i, combo in
                    enumerate(itertools.product(*module.options.values()))}
            forms = sorted((f for f in self.forms.values() if f.kind == name),
                           key=lambda f: rank.get(tuple(o for _, o in f.chosen_options()),
                                                  len(rank)))
            out.update((f.name, f) for f in forms)
        # a form whose kind was replaced by one without it still has its place
        out.update((n, f) for n, f in self.forms.items() if n not in out)
        return out

    def brdf(self, role: str, name: str) -> type[BrdfModule]:
        return _pick(self.diffuse if role == "diffuse" else self.specular, role, name)

    def quantizer(self, name: str) -> type[QuantizerModule]:
        return _pick(self.quantizers, "quantizer", name)

    def light_order(self, name: str) -> int:
        """Where a light (a kind or a form's spelling) sorts in a pair: by kind in
        registry order, a kind's forms after it in the order of its options."""
        return list(self.light_forms()).index(self.light(name).name)

    def modules(self) -> list[type[Module]]:
        return [*self.light_forms().values(), *self.diffuse.values(),
                *self.specular.values(), *self.quantizers.values()]

    def copy(self) -> Registry:
        """A new registry holding the same modules (and its own, empty cache)."""
        return Registry(dict(self.lights), dict(self.diffuse), dict(self.specular),
                        dict(self.quantizers), dict(self.forms))

    # -- identity -----------------------------------------------------------------

    def digest(self, module: type[Module]) -> str:
        """"" for an unmodified built-in, else a digest of the module's declaration
        and of every snippet file it may read (re-read when a file changes on disk)."""
        known = self._identities.get(module)
        if known is None or known.stamps != _stamps(known.paths):
            paths = tuple(module.all_snippet_paths())
            known = _Identity(paths, _stamps(paths), _digest(module))
            self._identities[module] = known
        if module in _BUILTIN_DIGESTS and _BUILTIN_DIGESTS[module] == known.digest:
            return ""
        return known.digest

    # -- the pair cache ------------------------------------------------------------

    def cached(self, key: str) -> CachedPair | None:
        pair = self.pairs.get(key)
        if pair is not None:
            self.pairs.move_to_end(key)
        return pair

    def remember(self, pair: CachedPair) -> None:
        self.pairs[pair.key] = pair
        if len(self.pairs) > _CACHE_SIZE:
            self.pairs.popitem(last=False)


def _pick(table: dict[str, Any], what: str, name: str) -> Any:
    if not isinstance(name, str):
        raise UserError(f"{what} must be a name, got {name!r}")
    known = aliases(what, table)
    try:
        return table[known.get(name, name)]
    except KeyError:
        raise unknown_name(what, name, [*table, *known]) from None


def _stamps(paths: tuple[Path, ...]) -> tuple[tuple[int, int], ...]:
    """Modification time and size of each file (-1 for one that has gone)."""
    out = []
    for path in paths:
        try:
            st = os.stat(path)
        except OSError:
            out.append((-1, -1))
        else:
            out.append((st.st_mtime_ns, st.st_size))
    return tuple(out)


def _digest(module: type[Module]) -> str:
    """The declaration (every class attribute a subclass sets, in a stable text form)
    and the snippet files' bytes."""
    h = hashlib.sha256()
    h.update(f"{module.__module__}.{module.__qualname__}\n".encode())
    for klass in module.__mro__:
        if klass in (LightModule, BrdfModule, QuantizerModule, Module, object):
            continue
        for name, value in sorted(vars(klass).items()):
            if name.startswith("__") or name == "snippet_dir":
                continue  # where the files are does not matter, what they hold does
            h.update(f"{klass.__qualname__}.{name}={_stable(value)}\n".encode())
    for path in module.all_snippet_paths():
        h.update(Path(path).name.encode() + b"\n" + Path(path).read_bytes())
    return h.hexdigest()[:16]


def _stable(value: Any) -> str:
    """A text for a class attribute that does not change between processes."""
    if isinstance(value, (classmethod, staticmethod)):
        value = value.__func__
    code = getattr(value, "__code__", None)
    if code is not None:
        return hashlib.sha256(code.co_code + repr(code.co_consts).encode()).hexdigest()[:16]
    if callable(value) and hasattr(value, "__qualname__"):
        return f"{getattr(value, '__module__', '')}.{value.__qualname__}"
    if isinstance(value, (frozenset, set)):
        return repr(sorted(map(str, value)))
    if isinstance(value, dict):
        return repr({k: _stable(v) for k, v in sorted(value.items())})
    if isinstance(value, (tuple, list)):
        return "(" + ",".join(_stable(v) for v in value) + ")"
    text = repr(value)
    # a dataclass holding a function (Derived.compute): its repr names an address
    if " at 0x" in text:
        fields = getattr(value, "__dataclass_fields__", None)
        if fields:
            return repr({k: _stable(getattr(value, k)) for k in fields})
    return text


def _builtin() -> Registry:
    registry = Registry()
    for module in (*BUILTIN_LIGHTS, *BUILTIN_DIFFUSE, *BUILTIN_SPECULAR, *BUILTIN_QUANTIZERS):
        registry.register(module, check_glsl=False)
    return registry


#: the registry every API call uses unless given another one
DEFAULT_REGISTRY = _builtin()

#: each built-in's digest as shipped: a built-in whose files still match keeps the
#: structural key it always had
_BUILTIN_DIGESTS: dict[type[Module], str] = {m: _digest(m) for m in DEFAULT_REGISTRY.modules()}
