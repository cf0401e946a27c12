"""How a pair writes several lights of a kind: its light form.

``unrolled``: one block per light. ``loops``: one ``for`` loop over the kind's uniform
arrays. ``loopsK``: a loop whose body handles K lights (a partial unroll), the count's
remainder unrolled after it. ``auto`` picks one by cost (:func:`choose`).

The cost model, fitted to ``python -m bench.forms`` on llvmpipe (BENCHMARKS.md, "Light
forms against N"): an unrolled pair's first draw (the driver compiles at the first draw)
is FIXED + E (PER_LIGHT + PER_TOKEN s) + PER_PAIR E^2 seconds, E the light evaluations it
writes out and s the tokens of the code each one inlines; a loop's stays at 0.1-0.3 s
whatever N. Per frame the unrolled form is the fastest up to about 32 lights (a plain loop
up to 1.4x its time, loops4 up to 1.4x), so ``auto`` unrolls while the model, times
PREDICTION_MARGIN, predicts a first draw within FIRST_DRAW_BUDGET (up to 21 positional
lights under Lambert + Blinn-Phong, 15 under Oren-Nayar + Cook-Torrance) and writes loops4
past it, where unrolling costs seconds to minutes before the first frame.
"""

from __future__ import annotations

import re
from functools import lru_cache

from ..errors import UserError
from ..lightset import LightCounts
from ..material import MaterialStructure
from ..modules import BrdfModule, LightModule
from ..registry import DEFAULT_REGISTRY, Registry
from ..templating import read_snippet

FORMS = ("auto", "unrolled", "loops")
_PARTIAL = re.compile(r"^loops([0-9]{1,3})$")
#: the largest K of a loopsK form
MAX_STEP = 64

#: (light_loops, light_step) of a form
Form = tuple[bool, int]

_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|[0-9.]+(?:[eE][-+]?[0-9]+)?|[-+*/=<>!&|]+|[(),;{}]")
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)

# -- the cost model, fitted to `python -m bench.forms` (BENCHMARKS.md, "Light forms") ----
#: first draw auto allows an unrolled pair (the goal: <= 1 s at any N)
FIRST_DRAW_BUDGET = 1.0
#: the fit's largest under-prediction (measured / predicted 1.58, Oren-Nayar +
#: Cook-Torrance at 24 lights, where llvmpipe's compile jumped 2.1x from 16 to 20 lights):
#: auto unrolls while this times the prediction is within the budget
PREDICTION_MARGIN = 1.6
#: lights per pass of the loop auto writes past the budget
LOOP_STEP = 4
# fitted to 22 unrolled first draws (N 1 to 128, both BRDFs) on an idle machine: llvmpipe
# on 2 cores with nothing else running, predicted / measured 0.63 to 1.24 (the earlier
# constants, 0.26, 0.031, 3.4e-5, 0.0011, came from a machine under a load of 5, which
# made first draws 2-5x slower)
FIXED = 0.092  # s: program, link and the JIT of both stages, lights aside
PER_LIGHT = 0.0053  # s per unrolled light evaluation
PER_TOKEN = 3.62e-5  # s per unrolled light evaluation and token of the functions it inlines
PER_PAIR = 6.18e-4  # s per squared evaluation: the JIT's passes grow faster than the code


def parse_form(text: object, argument: str = "light_form") -> str:
    """The form named by ``text`` (auto, unrolled, loops, loopsK with 2 <= K <= 64),
    or a UserError naming what was written."""
    if isinstance(text, str):
        if text in FORMS:
            return text
        m = _PARTIAL.match(text)
        if m and 2 <= int(m.group(1)) <= MAX_STEP:
            return text
    raise UserError(f"{argument} = {text!r} is not a light form; choose from: "
                    f"{', '.join(FORMS)}, or loopsK (a loop of K lights per pass, "
                    f"2 <= K <= {MAX_STEP})")


def form_of(name: str, structure: MaterialStructure, counts: LightCounts, target: str,
            registry: Registry | None = None) -> Form:
    """(light_loops, light_step) for a form name; ``auto`` is :func:`choose`'s."""
    if name == "auto":
        return choose(structure, counts, target, registry)
    if name == "unrolled":
        return (False, 1)
    if name == "loops":
        return (True, 1)
    m = _PARTIAL.match(name)
    assert m is not None, name
    return (True, int(m.group(1)))


def form_name(form: Form) -> str:
    loops, step = form
    if not loops:
        return "unrolled"
    return "loops" if step == 1 else f"loops{step}"


def choose(structure: MaterialStructure, counts: LightCounts, target: str,
           registry: Registry | None = None) -> Form:
    """The form ``auto`` writes: ``unrolled`` while :func:`unrolled_first_draw` predicts
    a first draw within FIRST_DRAW_BUDGET / PREDICTION_MARGIN, else ``loops4`` (a kind with fewer than 4
    lights stays unrolled in it). The target does not enter: every target compiles on
    the same driver; it bounds N through its uniform budget (limits.py)."""
    registry = registry or DEFAULT_REGISTRY
    lit = structure.diffuse is not None or structure.specular is not None
    incident = [n for kind, n in counts if not registry.light(kind).ambient] if lit else []
    if max(incident, default=0) < LOOP_STEP:
        return (False, 1)  # no kind to loop over: loops4 would be the unrolled pair
    if PREDICTION_MARGIN * unrolled_first_draw(sum(incident),
                                               code_size(structure, counts, registry)) \
            <= FIRST_DRAW_BUDGET:
        return (False, 1)
    return (True, LOOP_STEP)


def unrolled_first_draw(evaluations: int, size: int) -> float:
    """Predicted first draw (seconds) of an unrolled pair that evaluates ``evaluations``
    lights with functions of ``size`` tokens (:func:`code_size`): the fitted
    FIXED + E (PER_LIGHT + PER_TOKEN size) + PER_PAIR E^2."""
    e = evaluations
    return FIXED + e * (PER_LIGHT + PER_TOKEN * size) + PER_PAIR * e * e


def code_size(structure: MaterialStructure, counts: LightCounts, registry: Registry) -> int:
    """GLSL tokens (names, numbers, operators) of the snippets a pair's lights and BRDF
    terms read: what the driver inlines once per unrolled light."""
    lights = tuple(registry.light(kind) for kind, _ in counts)
    terms = tuple((registry.brdf(role, term[0]), term[1]) for role, term in
                  (("diffuse", structure.diffuse), ("specular", structure.specular)) if term)
    return _size(lights, terms)


@lru_cache(maxsize=256)
def _size(lights: tuple[type[LightModule], ...],
          terms: tuple[tuple[type[BrdfModule], tuple[tuple[str, str], ...]], ...]) -> int:
    """code_size of these module classes (a module changed on disk keeps its estimate)."""
    paths = set()
    for light in lights:
        paths.update(light.snippet_paths((), "highp"))
    for module, options in terms:
        paths.update(module.snippet_paths(options, "highp"))
    return sum(_tokens(read_snippet(p)) for p in sorted(paths))


@lru_cache(maxsize=256)
def _tokens(source: str) -> int:
    return len(_TOKEN.findall(_COMMENT.sub(" ", source)))
