"""The pre-check on light counts: the fragment uniform vectors a light set's uniforms
alone take (packed as shadergen/compose/limits.py packs them), and the refusal, before
anything is composed, of a set no target's budget holds, naming the most lights of its
largest kind that would fit."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

from ..errors import UserError
from ..targets import Target
from .limits import (DEVICE_CEILING_VECTORS, Shape, _lower_bound, _min_rows, _most, _remedy,
                     guaranteed, packing_shape)

if TYPE_CHECKING:
    from ..registry import Registry


def light_vectors(counts: Mapping[str, int] | Iterable[tuple[str, int]],
                  registry: Registry, lit: bool = True) -> int:
    """The fragment uniform vectors the light uniforms alone take (their modules'
    ``uniforms()``, one array element per light), packed by the algorithm: the least any
    pair with these lights needs, whatever its material adds (adding variables never
    lowers the count; the tests check it on random sets). Past DEVICE_CEILING_VECTORS
    this is the cheap lower bound instead, so that a million lights build no grid.
    ``lit=False`` counts only ambient lights (all a material without a BRDF keeps)."""
    items = counts.items() if isinstance(counts, Mapping) else counts
    blocks: list[tuple[Shape, int]] = []
    for kind, count in items:
        module = registry.light(kind)
        if count <= 0 or not (lit or module.ambient):
            continue
        for u in module.uniforms():
            shape = packing_shape(u.glsl_type)
            if shape is not None:
                blocks.append((shape, shape.rows * count))
    blocks.sort(key=lambda b: (b[0].order, -b[1]))
    bound = _lower_bound(blocks)
    return bound if bound > DEVICE_CEILING_VECTORS else _min_rows(blocks)


def check_light_counts(counts: Mapping[str, int] | Iterable[tuple[str, int]],
                       registry: Registry, target: str | Target, allow_over: bool = False,
                       lit: bool = True) -> None:
    """Refuse, before anything is composed, light counts whose uniforms alone do not fit
    ``target``'s fragment uniform guarantee (with ``allow_over``: the most any driver
    offers). O(light kinds) and no memory per light; never a refusal that check_limits
    would not make on the composed pair."""
    items = list(counts.items() if isinstance(counts, Mapping) else counts)
    need = light_vectors(items, registry, lit)
    name = target if isinstance(target, str) else target.name
    limit = guaranteed(name)["fragment_uniform_vectors"]
    said = ", ".join(f"{n} {kind}" for kind, n in items if n)
    if need > DEVICE_CEILING_VECTORS:
        raise UserError(f"lights {said} need at least {need} fragment uniform vectors; no GL "
                        f"implementation offers more than {DEVICE_CEILING_VECTORS}, no target "
                        f"guarantees more than {_most('fragment_uniform_vectors')}: use fewer "
                        "lights")
    if need > limit and not allow_over:
        raise UserError(f"{name} guarantees {limit} fragment uniform vectors; lights {said} "
                        f"need at least {need}: "
                        f"{_remedy('fragment_uniform_vectors', need, name)}"
                        f"{_most_of(items, registry, lit, limit)}")


def _most_of(items: list[tuple[str, int]], registry: Registry, lit: bool, limit: int) -> str:
    """How many lights of the set's most numerous kind the budget holds beside the
    others, counting the light uniforms alone (the material's own come on top)."""
    kind, count = max(((k, n) for k, n in items if n), key=lambda kv: kv[1])
    others = [(k, n) for k, n in items if k != kind]
    low, high = 0, count  # light_vectors grows with the count: bisect its last fit
    while low < high:
        mid = (low + high + 1) // 2
        if light_vectors(others + [(kind, mid)], registry, lit) <= limit:
            low = mid
        else:
            high = mid - 1
    where = " beside the others" if any(n for _, n in others) else ""
    return f"; their uniforms alone leave room for at most {low} {kind}{where}"


__all__ = ["check_light_counts", "light_vectors"]
