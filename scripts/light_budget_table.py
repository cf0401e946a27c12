"""Print, as a Markdown table, how many lights fit each target's guarantees.

For every built-in diffuse x specular pair in its default formula variants (and the
toon steps on two of them), every target and every incident light kind: the largest
number of lights of that kind, plus one ambient light, whose pair stays within all
five budgets of ``shadergen.compose.limits`` (in practice the fragment uniform vectors).
Found by binary search on the count over ``limits()``; only the interface is built,
no GLSL. Targets whose columns agree everywhere share one column.
docs/lights.md ("What a target can hold") holds this table; tests/test_docs.py checks
that it is current.

    .venv/bin/python scripts/light_budget_table.py
"""

from __future__ import annotations

import sys
from collections.abc import Callable

from shadergen.api_checks import MAX_LIGHTS
from shadergen.compose.interface import interface
from shadergen.compose.limits import GUARANTEED, limits
from shadergen.compose.plan import plan
from shadergen.compose.spec import spec_of
from shadergen.material import Material, material
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.targets import TARGETS

KINDS = ("directional", "positional", "spot")
DIFFUSE = ("lambert", "minnaert", "oren_nayar")
SPECULAR = (None, "phong", "blinn_phong", "cook_torrance")
TOON = (("lambert", None), ("lambert", "blinn_phong"))


def materials() -> list[tuple[str, Material]]:
    """(row label, material) for each row of the table."""
    reg = DEFAULT_REGISTRY
    rows = []
    for diffuse in DIFFUSE:
        for specular in SPECULAR:
            rows.append((_label(diffuse, specular), material(diffuse, specular)))
    for diffuse, specular in TOON:
        rows.append((_label(diffuse, specular) + " + " + reg.quantizer("toon").title,
                     material(diffuse, specular, toon=True)))
    return rows


def _label(diffuse: str, specular: str | None) -> str:
    reg = DEFAULT_REGISTRY
    parts = [reg.brdf("diffuse", diffuse).title]
    if specular is not None:
        parts.append(reg.brdf("specular", specular).title)
    return " + ".join(parts)


def fits(mat: Material, kind: str, count: int, target: str) -> bool:
    """Whether ``count`` lights of ``kind`` plus one ambient fit every budget."""
    spec = spec_of(mat, {"ambient": 1, kind: count}, target, "highp", DEFAULT_REGISTRY)
    budgets = limits(interface(plan(spec, DEFAULT_REGISTRY)), target)
    return all(b["used"] <= b["guaranteed"] for b in budgets.values())


def largest(ok: Callable[[int], bool], ceiling: int = MAX_LIGHTS) -> int:
    """The largest n in [0, ceiling] with ok(n), for ok true up to some n, false after."""
    if not ok(1):
        return 0
    low, high = 1, 2
    while high <= ceiling and ok(high):
        low, high = high, high * 2
    high = min(high, ceiling + 1)  # ok(low), not ok(high) (or past the ceiling)
    while high - low > 1:
        mid = (low + high) // 2
        low, high = (mid, high) if ok(mid) else (low, mid)
    return low


def table() -> str:
    rows = materials()
    cells: dict[str, list[str]] = {}
    for target in TARGETS:
        cells[target] = [" / ".join(str(largest(lambda n, m=mat, k=kind, t=target:
                                                fits(m, k, n, t)))
                                    for kind in KINDS) for _, mat in rows]
    groups: list[list[str]] = []  # targets whose columns are the same
    for target in TARGETS:
        for group in groups:
            if cells[group[0]] == cells[target]:
                group.append(target)
                break
        else:
            groups.append([target])
    head = [f"{', '.join(g)} ({GUARANTEED[g[0]]['fragment_uniform_vectors']})"
            for g in groups]
    lines = ["| material | " + " | ".join(head) + " |",
             "| --- | " + " | ".join("---:" for _ in groups) + " |"]
    for i, (label, _) in enumerate(rows):
        lines.append(f"| {label} | " + " | ".join(cells[g[0]][i] for g in groups) + " |")
    kinds = " / ".join(KINDS)
    text = (f"Most lights of one kind ({kinds}), with one ambient light, that a pair "
            "holds within the target's guarantees (in brackets: its fragment uniform "
            "vectors, the budget the lights fill); counted by the GLSL ES 1.00 Appendix A "
            "packing.\n\n" + "\n".join(lines) + "\n")
    if all(len(set(column)) == 1 for column in cells.values()):
        text += ("\nEvery row is the same: the BRDF and toon parameters are floats, which "
                 "the packing puts in the w column beside the vec3 light uniforms, and the "
                 "vec3 a specular term adds (Ks) tips no count here.\n")
    return text


def main() -> int:
    sys.stdout.write(table())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
