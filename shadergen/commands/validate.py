"""``shadergen validate``: glslang on files, or on the whole variant matrix."""

from __future__ import annotations

import argparse
import os
import sys

from ..errors import UserError, ValidationFailure, escape_controls
from ..targets import get_target
from ._progress import wanted

#: exit status when glslangValidator cannot run at all (missing, a shared library
#: missing, a crash): no shader was judged, so neither 0 nor 1 (1: a shader is invalid,
#: 2: bad input)
TOOL_FAILED = 3
#: --jobs past this many worker processes per core is refused (each is a whole Python)
MAX_JOBS_PER_CORE = 8
#: validate --all's filters (shadergen/matrix.py's Only), by flag
FILTERS = ("diffuse", "specular", "light", "uses")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("validate", help="check GLSL files, or every variant, with glslang",
                       description="Run glslangValidator on .vert/.frag files, or with --all "
                       "compose and check every diffuse x specular x toon choice x non-empty "
                       "light subset (1 and 3 lights of each kind) x target. Exit status 1 if glslang "
                       "rejects a source, 2 for bad input, 3 if glslangValidator cannot run.")
    p.add_argument("files", nargs="*", metavar="FILE")
    p.add_argument("--all", action="store_true", help="the whole variant matrix")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: cores)")
    p.add_argument("--target", action="append", help="with --all: only this target; repeatable")
    only = p.add_argument_group(
        "filters of --all", "each repeatable; a pair is kept when it has one of each "
        "filter's names (--diffuse lambert --light spot: the Lambert pairs with a spot)")
    only.add_argument("--diffuse", action="append", default=[], metavar="NAME",
                      help="only the pairs of this diffuse model (none: no diffuse term)")
    only.add_argument("--specular", action="append", default=[], metavar="NAME",
                      help="only the pairs of this specular model (none: no specular term)")
    only.add_argument("--light", action="append", default=[], metavar="KIND",
                      help="only the pairs with a light of this kind (a kind is each of "
                      "its forms: sphere is sphere_karis too)")
    only.add_argument("--uses", action="append", default=[], metavar="NAME",
                      help="only the pairs made with this module, of any role (a module "
                      "that --module FILE.py loads, say)")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar (it shows only when stderr is a terminal and the "
                   "CI variable is not set)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    # here, not at the top: every CLI start imports each command (a cold generate too)
    from ..glslang import ToolUnavailable

    try:
        return _run(args)
    except ToolUnavailable as exc:  # the tool's failure, not the user's: one line, status 3
        if getattr(args, "debug", False):
            raise
        print(f"shadergen validate: cannot validate: {exc}", file=sys.stderr)
        return TOOL_FAILED


def _run(args: argparse.Namespace) -> int:
    from ..glslang import validate_files, validator
    from ..matrix import validate_all
    from ..matrix_filter import only
    from ..registry import DEFAULT_REGISTRY

    if args.all == bool(args.files):
        raise UserError("give FILE... or --all (not both)")
    if not args.all:  # each ignored on files, silently
        for flag, given in (("--target", args.target), ("--jobs", args.jobs)):
            if given is not None:
                raise UserError(f"{flag} goes with --all (a file's stage comes from its name, "
                                "its dialect from its #version)")
        for flag in FILTERS:
            if getattr(args, flag):
                raise UserError(f"--{flag} goes with --all: it narrows the variant matrix")
    if args.all:
        for t in args.target or []:
            get_target(t)
        if args.jobs is not None and args.jobs < 1:
            raise UserError(f"--jobs {args.jobs} must be at least 1")
        cores = os.cpu_count() or 1
        if args.jobs is not None and args.jobs > MAX_JOBS_PER_CORE * cores:
            # 10^20 overflowed a C int in multiprocessing; 10^6 forked for minutes
            raise UserError(f"--jobs {args.jobs} is more than {MAX_JOBS_PER_CORE} per core "
                            f"({MAX_JOBS_PER_CORE * cores} on these {cores} cores)")
        keep = only(DEFAULT_REGISTRY, args.diffuse, args.specular, args.light, args.uses)
        # each name is known by now (a module's name or an alias): shown as written
        said = "".join(f" --{flag} {name}" for flag in FILTERS for name in getattr(args, flag))
        validator()  # a validator that cannot run stops here, not in every worker
        summary = validate_all(jobs=args.jobs, progress=wanted(args.no_progress),
                               targets=args.target, keep=keep, only=said)
        print(summary.line())
        if summary.failures:
            details = "\n".join(f"{name}:\n{msg}" for name, msg in summary.failures[:20])
            raise ValidationFailure(f"{len(summary.failures)} sources failed\n{details}")
        return 0
    results = validate_files(args.files)
    failed = [r for r in results if not r.ok]
    for r in results:  # a name's escape sequences or newlines printed raw before
        print(f"{'ok  ' if r.ok else 'FAIL'} {_shown(r.path)}")
    print(f"{len(results)} files: {len(results) - len(failed)} valid, {len(failed)} failed")
    if failed:
        raise ValidationFailure("\n".join(f"{_shown(r.path)}:\n{r.messages}" for r in failed))
    return 0


def _shown(path: str) -> str:
    """A file name as given, its control characters escaped (never cut: it is a listing)."""
    return escape_controls(os.fsdecode(path))
