"""``python -m bench``: every measure of the benchmark, printed as tables; ``--json FILE`` too."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--smoke", action="store_true",
                   help="tiny sizes (64x64, 3 frames, no whole-matrix validation): checks "
                   "that the benchmark runs, judges no timing")
    p.add_argument("--json", metavar="FILE", help="also write the numbers as JSON")
    p.add_argument("--markdown", metavar="FILE",
                   help="also write the tables as Markdown; in a file that has the "
                   "bench:begin/end markers (BENCHMARKS.md), only between them")
    p.add_argument("--frames", type=int, help="timed frames per contender and scene")
    p.add_argument("--size", type=int, help="frame width and height in pixels")
    p.add_argument("--threads", default="1", metavar="N",
                   help="llvmpipe rasteriser threads (LP_NUM_THREADS, default 1: on a shared "
                   "machine a frame split over every core waits for the slowest one)")
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m bench ARGS`` is ``shadergen bench ARGS``: the same flag checks
    (commands/_common.py), one-line errors with exit status 2, Ctrl-C handling."""
    from shadergen.cli import main as shadergen_main

    return shadergen_main(["bench", *(sys.argv[1:] if argv is None else argv)])


def run(args: argparse.Namespace) -> int:
    # before the first GL context: llvmpipe reads it when the driver starts
    if args.threads:
        os.environ.setdefault("LP_NUM_THREADS", str(args.threads))
    from shadergen.files import write_file

    from . import report
    from .run import FULL, SMOKE
    from .run import run as run_all

    settings = SMOKE if args.smoke else FULL
    if args.frames is not None:
        settings = replace(settings, frames=args.frames)
    if args.size is not None:
        settings = replace(settings, size=args.size)

    def log(message: str) -> None:
        if not args.quiet:
            print(f"bench: {message}", file=sys.stderr, flush=True)

    results = run_all(settings, log)
    results["command"] = _command_line()
    text = report.markdown(results)
    print(text, end="")
    # written whole or not at all (a full disk is a one-line error, not a cut file)
    if args.json:
        write_file(args.json, json.dumps(results, indent=2, ensure_ascii=False) + "\n")
    if args.markdown:
        path = Path(args.markdown)
        old = path.read_text(encoding="utf-8") if path.is_file() else ""
        write_file(path, report.update(old, text))
    return 0


def _command_line() -> str:
    """How this run was started, for the record (BENCHMARKS.md quotes it)."""
    if Path(sys.argv[0]).name == "shadergen":
        return " ".join(["shadergen", *sys.argv[1:]])
    return " ".join(["python -m bench", *sys.argv[1:]])


if __name__ == "__main__":
    sys.exit(main())
