"""The variant matrix: every material structure × light subset × count × target.

Diffuse choices are 'none' plus every diffuse model in each of its formula variants, the
same for specular; toon on and off; every non-empty subset of the light kinds with 1 and
with 3 lights of each kind present; every target. The light-loop form is checked on the
pairs with 3 lights per kind (default formula variants), the mediump forms on the ES
targets, the output stage's every tone map x encoding on one material (output_specs), and
the material structures beside the terms: Kd's sources, double-sided, the maps and alpha
modes (matrix_materials.py).
Pairs that would light nothing (no BRDF and no ambient light) are refused by the
composer and counted apart.
"""

from __future__ import annotations

import contextlib
import hashlib
import itertools
import multiprocessing
import os
import shutil
import tempfile
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .compose import PairSpec, compose
from .errors import UserError
from .glslang import validate_files
from .material import MaterialStructure
from .matrix_filter import Only, modules_of
from .matrix_materials import kd_source_specs
from .output import DITHERS, ENCODINGS, TONE_MAPS, Output
from .registry import DEFAULT_REGISTRY, Registry
from .signals import let_signals_in, signals_held
from .targets import TARGETS, get_target

TermChoice = tuple[str, tuple[tuple[str, str], ...]] | None


def term_choices(table: dict, with_variants: bool = True) -> list[TermChoice]:
    choices: list[TermChoice] = [None]
    for name, module in table.items():
        axes = list(module.options.items())
        if not with_variants or not axes:
            choices.append((name, module.resolve_options(None)))
            continue
        for combo in itertools.product(*[opts for _, opts in axes]):
            choices.append((name, tuple((axis, o) for (axis, _), o in zip(axes, combo))))
    return choices


def light_choices(registry: Registry, with_variants: bool = True) -> list[str]:
    """The lights the matrix walks, by spelling: every kind, and with ``with_variants``
    every form of its options too (the area lights' approximations), as
    :func:`term_choices` walks a BRDF's variants (the default option otherwise)."""
    return list(registry.light_forms() if with_variants else registry.lights)


def light_subsets(registry: Registry, counts: Sequence[int] = (1, 3),
                  with_variants: bool = True) -> list[tuple[tuple[str, int], ...]]:
    """Every subset of the light kinds, each kind ``n`` times for each ``n`` of
    ``counts``. A bounded kind (positional_windowed) differs from its unbounded kind
    only in its radiance call: it is not a kind of its own here, but each subset
    that has a kind with a bounded form comes again, at the last count only, with
    every such kind bounded. A kind's options (:func:`light_choices`) are walked as
    the extended lights' own entries."""
    bounded = {m.bounded_kind: m.name for m in registry.lights.values()
               if m.bounded_kind in registry.lights}
    # an extended light (sphere: samples or a specular incidence) comes alone, and with
    # one light of every other kind: its code is apart from theirs (docs/design.md); each
    # of its options does (the area lights' approximations)
    chosen = registry.light_forms() if with_variants else registry.lights
    extended = [k for k, m in chosen.items()
                if m.samples or m.specular_to_light is not None]
    kinds = [k for k in chosen if k not in bounded and k not in extended]
    out = [((k, n),) for k in extended for n in counts]
    out += [tuple(sorted([(k, 1)] + [(o, 1) for o in kinds],
                         key=lambda kv: registry.light_order(kv[0]))) for k in extended]
    for r in range(1, len(kinds) + 1):
        for subset in itertools.combinations(kinds, r):
            swapped = tuple(registry.light(k).bounded_kind if registry.light(k).bounded_kind
                            in bounded else k for k in subset)
            for n in counts:
                out.append(tuple((k, n) for k in subset))
                if swapped != subset and n == counts[-1]:
                    order = sorted(swapped, key=registry.light_order)
                    out.append(tuple((k, n) for k in order))
    return out


def specs(registry: Registry = DEFAULT_REGISTRY, targets: Sequence[str] | None = None,
          with_variants: bool = True, counts: Sequence[int] = (1, 3),
          precision: str = "highp", light_variants: bool | None = None
          ) -> Iterator[PairSpec]:
    """Every structure x light subset x target. ``with_variants``: every BRDF variant
    and every light option (the default ones otherwise); ``light_variants`` sets the
    lights' apart (None: as ``with_variants``)."""
    lights_walked = with_variants if light_variants is None else light_variants
    quantizers: list[str | None] = [None, *registry.quantizers]
    for diffuse in term_choices(registry.diffuse, with_variants):
        for specular in term_choices(registry.specular, with_variants):
            # a coloured term (its own colour) has no S for a quantizer to step
            coloured = specular is not None and registry.specular[specular[0]].coloured()
            for quantizer in [None] if coloured else quantizers:
                structure = MaterialStructure(diffuse, specular, quantizer, "uniform")
                for lights in light_subsets(registry, counts, lights_walked):
                    for target in targets or list(TARGETS):
                        yield PairSpec(structure, lights, target, precision)


def loop_specs(registry: Registry = DEFAULT_REGISTRY,
               targets: Sequence[str] | None = None) -> Iterator[PairSpec]:
    """The light-loop form (``compose(..., light_loops=True)``) of the pairs with 3 lights
    of each kind, every model in its default variants, every target: the loop changes
    only main()'s light blocks, whatever the BRDF's formula variant. A light's options
    are walked (each area approximation loops its own code: the quadratures' samples
    inside the loop over lights). Structures with no BRDF are left out: they have no
    light loop (compose gives their unrolled pair)."""
    for spec in specs(registry, targets, with_variants=False, counts=(3,),
                      light_variants=True):
        if spec.material.diffuse is not None or spec.material.specular is not None:
            yield PairSpec(spec.material, spec.lights, spec.target, spec.precision, True)


def mediump_specs(registry: Registry = DEFAULT_REGISTRY,
                  targets: Sequence[str] | None = None) -> Iterator[PairSpec]:
    """The mediump pairs of the ES targets, one light of each kind present: every
    combination of snippets in its mediump form (``*_mediump.glsl``) in both ES
    dialects; the light counts change only array indices, which the highp pairs cover."""
    es = [t for t in targets or list(TARGETS) if get_target(t).es]
    if es:
        yield from specs(registry, es, counts=(1,), precision="mediump")


def output_specs(registry: Registry = DEFAULT_REGISTRY, targets: Sequence[str] | None = None,
                 precision: str = "highp") -> Iterator[PairSpec]:
    """The output stage (docs/output.md): every tone map x encoding on ``targets`` (in
    mediump, their ES ones) on one material, Lambert + Blinn-Phong under one directional
    light: the stage follows the shading, whatever computed it; and every dither after
    each encoding (it reads gl_FragCoord alone, whatever the tone map)."""
    terms = [(n, registry.brdf(role, n).resolve_options(None))
             for role, n in (("diffuse", "lambert"), ("specular", "blinn_phong"))]
    structure = MaterialStructure(*terms, None, "uniform")
    for target in targets or list(TARGETS):
        if precision == "highp" or get_target(target).es:
            forms = [(t, e, "none") for t, e in itertools.product(TONE_MAPS, ENCODINGS)]
            forms += [("none", e, d) for e in ENCODINGS for d in DITHERS if d != "none"]
            for form in forms:
                yield PairSpec(structure, (("directional", 1),), target, precision,
                               output=form)


@dataclass
class Summary:
    pairs: int = 0
    sources: int = 0
    valid: int = 0
    refused: int = 0
    failures: list[tuple[str, str]] = field(default_factory=list)
    seconds: float = 0.0
    #: the mediump pairs, counted apart (their failures are in ``failures`` too)
    mediump: Summary | None = None
    #: the pairs (of every form) made with a module that is not an unmodified built-in
    #: (loaded by --module, or a built-in's snippet edited), and those modules' names
    user_pairs: int = 0
    user_modules: tuple[str, ...] = ()
    #: what the filters kept, as the command line said it ("" for the whole matrix)
    only: str = ""

    def add(self, other: Summary) -> None:
        for name in ("pairs", "sources", "valid", "refused", "failures"):
            setattr(self, name, getattr(self, name) + getattr(other, name))

    def counts(self) -> str:
        failed = len(self.failures) - (len(self.mediump.failures) if self.mediump else 0)
        return (f"{self.pairs} pairs, {self.sources} sources checked by glslang: "
                f"{self.valid} valid, {failed} failed, "
                f"{self.refused} refused as unlit")

    def line(self) -> str:
        text = f"validate --all{self.only}: {self.counts()} (no BRDF, no ambient)"
        if self.mediump is not None:
            text += f"; mediump on the ES targets, 1 light per kind: {self.mediump.counts()}"
        if self.user_modules:
            text += (f"; {self.user_pairs} pairs of every form use a loaded module "
                     f"({', '.join(self.user_modules)})")
        return f"{text} in {self.seconds:.1f} s"


#: the registry the workers compose from: set before the pool forks them, so that
#: user modules loaded from files (not importable by name) reach them too
_REGISTRY: Registry = DEFAULT_REGISTRY


#: per worker process, glslang's verdict (ok, messages) on each code already checked: a
#: vertex shader is the same code for many pairs, which differ only in its header's comments
#: (kept by digest: the codes themselves would hold megabytes)
_VERDICTS: dict[bytes, tuple[bool, str]] = {}


def code_of(source: str) -> str:
    """``source`` with its leading comment lines blanked (the header that names the pair,
    its key and title), so that two sources equal in code are equal here. The lines stay,
    so glslang's line numbers do; a comment line ending in a backslash (a line splice)
    ends the blanking, as everything after it would change meaning."""
    lines = source.split("\n")
    for i, line in enumerate(lines):
        if line.startswith("#version") or not line.strip():
            continue
        if not line.startswith("//") or line.endswith("\\"):
            break
        lines[i] = ""
    return "\n".join(lines)


#: validate_all's folder, made by the parent process before the pool forks: a worker's
#: chunk writes inside it, so that the parent removes every file even when Ctrl-C stops
#: the workers mid-chunk (a worker's own temporary folder outlived it then)
_WORKDIR: str | None = None


@contextlib.contextmanager
def _chunk_folder() -> Iterator[str]:
    """A folder for one chunk's sources: inside _WORKDIR when validate_all set it, else
    a temporary folder of its own."""
    if _WORKDIR is None:
        with tempfile.TemporaryDirectory(prefix="shadergen-matrix-") as tmp:
            yield tmp
        return
    tmp = tempfile.mkdtemp(dir=_WORKDIR)
    try:
        yield tmp
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def check_chunk(chunk: Sequence[PairSpec]) -> Summary:
    """Compose and validate a chunk of specs (runs in a worker process). Each source
    counts as checked; glslang reads only the codes this process has not seen."""
    summary = Summary()
    with _chunk_folder() as tmp:
        sources: list[tuple[str, str, bytes]] = []  # (owner, file name, digest of its code)
        codes: dict[bytes, str] = {}
        for spec in chunk:
            summary.pairs += 1
            try:
                # every variant is checked, also those over a target's guaranteed
                # budget (compose refuses them by default; a known device may hold them)
                pair = compose(spec.material, dict(spec.lights), spec.target, spec.precision,
                               registry=_REGISTRY, light_loops=spec.light_loops,
                               allow_over_limits=True,
                               output=Output.of_form(spec.output) if spec.output else None)
            except UserError:
                summary.refused += 1
                continue
            for ext, source in (("vert", pair.vertex), ("frag", pair.fragment)):
                code = code_of(source)
                digest = hashlib.blake2b(f"{ext}\n{code}".encode(), digest_size=16).digest()
                codes.setdefault(digest, code)
                sources.append((pair.name, f"{pair.name}.{ext}", digest))
        new: dict[bytes, Path] = {}
        for _, name, code in sources:
            if code not in _VERDICTS and code not in new:
                path = Path(tmp) / str(len(new)) / name  # a folder each: names may repeat
                path.parent.mkdir()
                path.write_text(codes[code], encoding="utf-8")
                new[code] = path
        for (code, path), result in zip(new.items(), validate_files(list(new.values()))):
            # the messages name the file as "\0", and each source that shares them its own
            _VERDICTS[code] = (result.ok, result.messages.replace(str(path), "\0"))
        ok_pairs = {owner for owner, _, _ in sources}
        for owner, name, code in sources:
            summary.sources += 1
            ok, messages = _VERDICTS[code]
            if not ok:
                summary.failures.append((name, messages.replace("\0", name)))
                ok_pairs.discard(owner)
        summary.valid += len(ok_pairs)
    return summary


def validate_all(jobs: int | None = None, progress: bool = False,
                 targets: Sequence[str] | None = None, chunk_size: int = 40,
                 registry: Registry = DEFAULT_REGISTRY, keep: Only | None = None,
                 only: str = "") -> Summary:
    """The matrix of ``registry``'s modules through glslang, in parallel: the whole, or
    the pairs ``keep`` keeps (``only``: the flags that said so, for the summary). With
    ``progress``, a bar with a count and an ETA on stderr (the command decides when:
    commands/_progress.py)."""
    from tqdm import tqdm

    global _REGISTRY, _WORKDIR
    _REGISTRY = registry
    start = time.perf_counter()
    # the bar comes first: listing and filtering the pairs takes seconds on a loaded machine
    bar = tqdm(total=0, unit="pair", desc="validate", mininterval=1.0, leave=False,
               disable=not progress, dynamic_ncols=True)
    bar.set_postfix_str("listing the pairs")
    highp = [*specs(registry, targets), *loop_specs(registry, targets),
             *output_specs(registry, targets), *kd_source_specs(registry, targets)]
    mediump = [*mediump_specs(registry, targets), *output_specs(registry, targets, "mediump")]
    if keep:
        highp = [s for s in highp if keep.keeps(s, registry)]
        mediump = [s for s in mediump if keep.keeps(s, registry)]
        if not highp and not mediump:
            bar.close()
            raise UserError(f"no pair of the matrix has{only}: the filters leave nothing "
                            "to validate")
    chunks = [(False, highp[i:i + chunk_size]) for i in range(0, len(highp), chunk_size)]
    chunks += [(True, mediump[i:i + chunk_size]) for i in range(0, len(mediump), chunk_size)]
    total, medium = Summary(), Summary()
    user = {m for m in registry.modules() if registry.digest(m)}
    if user:
        total.user_modules = tuple(sorted({m.name for m in user}))
        total.user_pairs = sum(any(m in user for m in modules_of(s, registry))
                               for s in highp + mediump)
    total.only = only
    jobs = jobs or os.cpu_count() or 1
    bar.total = len(highp) + len(mediump)
    bar.set_postfix_str("")
    with tempfile.TemporaryDirectory(prefix="shadergen-matrix-") as work:
        _WORKDIR = work
        pool = ProcessPoolExecutor(max_workers=jobs, initializer=let_signals_in,
                                   mp_context=multiprocessing.get_context("fork"))
        try:
            with signals_held():  # the workers are forked in here
                parts = pool.map(check_chunk, [chunk for _, chunk in chunks])
            for (is_mediump, _), part in zip(chunks, parts):
                (medium if is_mediump else total).add(part)
                bar.update(part.pairs)
        except BaseException:  # Ctrl-C, SIGTERM (cli.py stopped the workers), a failure:
            # waiting would join the pool's feeder, maybe blocked on workers that are gone
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        else:
            pool.shutdown(wait=True)
        finally:
            _WORKDIR = None
            bar.close()
    total.failures += medium.failures
    total.mediump = medium if mediump else None
    total.seconds = time.perf_counter() - start
    return total
