"""validate --all's filters (--diffuse, --specular, --light, --uses): which pairs of the
matrix (matrix.py) a run keeps, each name checked against the registry."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from .compose import PairSpec
from .errors import UserError, unknown_name
from .modules import Module
from .registry import Registry, aliases


def modules_of(spec: PairSpec, registry: Registry) -> list[type[Module]]:
    """The modules a pair is composed from: its BRDFs, its quantizer, its lights."""
    m = spec.material
    out: list[type[Module]] = [registry.brdf(role, term[0]) for role, term in
                               (("diffuse", m.diffuse), ("specular", m.specular)) if term]
    if m.quantizer:
        out.append(registry.quantizer(m.quantizer))
    return out + [registry.light(kind) for kind, _ in spec.lights]


@dataclass(frozen=True)
class Only:
    """validate --all's filters, each a set of names (empty: no filter): a pair is kept
    when it has one of each filter's names. ``diffuse``, ``specular``: its model
    ("none": no such term); ``lights``: a light it has (a kind is every form of it:
    ``sphere`` is ``sphere_karis`` too); ``uses``: a module of any role it is made of."""

    diffuse: frozenset[str] = frozenset()
    specular: frozenset[str] = frozenset()
    lights: frozenset[str] = frozenset()
    uses: frozenset[type[Module]] = frozenset()

    def __bool__(self) -> bool:
        return any((self.diffuse, self.specular, self.lights, self.uses))

    def keeps(self, spec: PairSpec, registry: Registry) -> bool:
        m = spec.material
        for names, term in ((self.diffuse, m.diffuse), (self.specular, m.specular)):
            if names and (term[0] if term else "none") not in names:
                return False
        if self.lights and not any(k in self.lights or registry.light(k).kind_name()
                                   in self.lights for k, _ in spec.lights):
            return False
        return not self.uses or any(mod in self.uses for mod in modules_of(spec, registry))


def only(registry: Registry, diffuse: Sequence[str] = (), specular: Sequence[str] = (),
         light: Sequence[str] = (), uses: Sequence[str] = ()) -> Only:
    """The filters, each name checked against ``registry`` (an alias becomes its module's
    name); an unknown one is a UserError naming the flag and the value written."""
    def brdfs(role: str, names: Sequence[str]) -> frozenset[str]:
        with _flag(f"--{role}"):
            return frozenset("none" if n == "none" else registry.brdf(role, n).name
                             for n in names)

    with _flag("--light"):
        kinds = frozenset(registry.light(n).name for n in light)
    every: dict[str, type[Module]] = {**registry.light_forms(), **registry.diffuse,
                                      **registry.specular, **registry.quantizers}
    every.update({a: every[n] for table, known in (("light", registry.light_forms()),
                                                   ("diffuse", registry.diffuse),
                                                   ("specular", registry.specular))
                  for a, n in aliases(table, known).items()})
    for name in uses:
        if name not in every:
            raise unknown_name("module", name, every, "--uses")
    return Only(brdfs("diffuse", diffuse), brdfs("specular", specular), kinds,
                frozenset(every[n] for n in uses))


@contextlib.contextmanager
def _flag(flag: str) -> Iterator[None]:
    try:
        yield
    except UserError as exc:
        raise UserError(f"{flag}: {exc}") from None
