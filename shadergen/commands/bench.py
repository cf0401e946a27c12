"""``shadergen bench``: the benchmark (``python -m bench``), from a source checkout.

The benchmark lives in the repository's ``bench/`` folder, beside the package,
and is not installed: it reads hand-written shaders and needs the checkout's
layout. ``register`` imports nothing heavy, so every other command starts as fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path
from types import ModuleType

from ..errors import UserError
from ._common import (check_frames, check_framebuffer, check_output_file, check_threads,
                      whole_number)

#: the checkout's root: the folder holding the ``shadergen`` package and ``bench``
CHECKOUT = Path(__file__).resolve().parent.parent.parent


def register(sub: argparse._SubParsersAction) -> None:
    text = dict(help="benchmark generated shaders against hand-written ones and an "
                "über-shader (from a source checkout)",
                description="Frame times on llvmpipe (generated / hand-written / "
                "über-shader), SPIR-V instruction counts, generation cost and "
                "recompilations during an animation; prints tables (BENCHMARKS.md). "
                "Same as `python -m bench` in the checkout.")
    try:
        module: ModuleType | None = _bench_module()
    except UserError:
        module = None
    if module is None:
        # no checkout here (an installed package): whatever follows `bench`, --help and
        # flags included, reaches `run`, which says so in one line (exit status 2), and
        # every other command still works
        p = sub.add_parser("bench", add_help=False, **text)
        p.__class__ = _takes_everything(type(p))
    else:
        p = sub.add_parser("bench", **text)
        module.add_arguments(p)
        for action in p._actions:  # the validators render, view and accuracy use too
            if action.dest in ("frames", "size", "threads"):
                action.type = whole_number
    p.set_defaults(run=run)


def _check_arguments(args: argparse.Namespace) -> None:
    """The shared bounds (commands/_common.py), and the outputs writable, before minutes
    of measuring."""
    check_frames(getattr(args, "frames", None))
    size = getattr(args, "size", None)
    if size is not None:
        check_framebuffer(size)
    threads = getattr(args, "threads", None)
    check_threads(threads if isinstance(threads, int) else None)
    check_output_file(getattr(args, "json", None), "--json")
    markdown = check_output_file(getattr(args, "markdown", None), "--markdown")
    if markdown is not None and markdown.is_file():
        _check_markers(markdown, args.markdown)


def _check_markers(path: Path, given: str) -> None:
    """Both bench markers or neither: with one, the tables would replace the whole file
    (BENCHMARKS.md with its end marker lost was overwritten)."""
    from bench.report import BEGIN, END

    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"--markdown {given}: cannot read it to place the tables: "
                        f"{getattr(exc, 'strerror', None) or exc}") from None
    has_begin, has_end = BEGIN in text, END in text
    if has_begin != has_end or (has_begin and text.index(END) < text.index(BEGIN)):
        raise UserError(f"--markdown {given}: has {'the bench:begin' if has_begin else 'the bench:end'}"
                        f" marker without {'a bench:end' if has_begin else 'a bench:begin'} "
                        "marker after it; the tables would replace the whole file: fix the "
                        "markers, or name another file")


def _takes_everything(parser_class: type[argparse.ArgumentParser]) -> type:
    """The parser class, except that every argument is left to ``run`` (as ``rest``):
    outside a checkout there are no flags to check, and ``run`` says why in one line."""

    class TakesEverything(parser_class):  # type: ignore[misc, valid-type]
        def parse_known_args(self, args=None, namespace=None):  # type: ignore[no-untyped-def]
            parsed, _ = super().parse_known_args([], namespace)  # the defaults: run, ...
            parsed.rest = list(sys.argv[1:] if args is None else args)
            return parsed, []

    return TakesEverything


def _checkout_has_bench() -> bool:
    return (CHECKOUT / "bench" / "__main__.py").is_file()


def _bench_module() -> ModuleType:
    """``bench.__main__`` of this checkout (refusing a ``bench`` found elsewhere)."""
    if not _checkout_has_bench():
        raise UserError(f"the benchmark is not installed with the package: it runs from a "
                        f"source checkout of shadergen (no bench/ folder next to {CHECKOUT})")
    if str(CHECKOUT) not in sys.path:
        sys.path.append(str(CHECKOUT))
    module = importlib.import_module("bench.__main__")
    if Path(module.__file__ or "").resolve().parent != CHECKOUT / "bench":
        raise UserError(f"shadergen bench: the importable 'bench' is {module.__file__}, not "
                        f"this checkout's {CHECKOUT / 'bench'}")
    return module


def run(args: argparse.Namespace) -> int:
    from ..glslang import ToolUnavailable

    module = _bench_module()
    _check_arguments(args)
    try:
        return int(module.run(args))
    except ToolUnavailable as exc:  # glslangValidator or spirv-opt cannot run: status 3
        if getattr(args, "debug", False):
            raise
        print(f"shadergen bench: cannot run: {exc}", file=sys.stderr)
        return 3
