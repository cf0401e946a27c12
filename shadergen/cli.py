"""``shadergen`` command line: one sub-command per module of ``shadergen.commands``.

Bad input ends with one line on stderr and exit status 2; a shader that glslang
rejects with its messages and status 1; ``--debug`` shows tracebacks.

What keeps stderr to that one line, whatever the input:

* every message goes through :func:`shadergen.errors.one_line` (control characters
  escaped, length capped);
* Python warnings of the libraries (numpy, glfw, Pillow) are recorded, not printed;
  ``--debug`` prints them;
* Ctrl-C (SIGINT) is handled from the first line of :func:`main`: the work stops, the
  temporary files go, and the command exits with status 130 and the single line
  ``shadergen COMMAND: interrupted``; worker processes forked by a command stop
  quietly. A second Ctrl-C exits at once.
"""

from __future__ import annotations

import errno
import os
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any, NoReturn

from .errors import one_line

#: exit status of a command stopped by Ctrl-C (128 + SIGINT), as shells report it
INTERRUPTED = 130
#: exit status of a command stopped by SIGTERM (128 + 15: `timeout`, `kill`, a CI runner)
TERMINATED = 143

_state: dict[str, Any] = {"pid": None, "interrupted": False}


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C's KeyboardInterrupt is, so that the same clean-up runs
    (the default action killed the process at once: `timeout 5 shadergen validate --all`
    left its folder of shaders in the temporary directory)."""


def _on_sigint(signum: int, frame: object) -> None:
    status = TERMINATED if signum == signal.SIGTERM else INTERRUPTED
    if os.getpid() != _state["pid"]:  # a worker process forked by a command: stop quietly
        os._exit(status)
    if _state["interrupted"]:  # the second signal: no more waiting for clean-up
        os._exit(status)
    _state["interrupted"] = True
    # from here on the process is leaving: errors of helper threads that the interrupt
    # causes (a process pool's manager thread finding its workers gone) are not news
    threading.excepthook = lambda args: None
    sys.unraisablehook = lambda args: None
    _stop_workers()
    raise Terminated if signum == signal.SIGTERM else KeyboardInterrupt


def _stop_workers() -> None:
    """Terminate the worker processes of this process (validate --all's pool), so that
    the pool's shutdown does not wait for every queued task."""
    mp = sys.modules.get("multiprocessing")
    if mp is None:
        return
    try:
        for child in mp.active_children():
            child.terminate()
    except Exception:  # noqa: BLE001 - best effort, inside a signal handler
        pass


@contextmanager
def _interrupt_handling() -> Iterator[None]:
    """Install the SIGINT handler for the duration of one main() call (main thread only;
    the previous handler comes back afterwards, for callers that run main in-process)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    saved = dict(_state)
    hooks = threading.excepthook, sys.unraisablehook
    _state.update(pid=os.getpid(), interrupted=False)
    for sig in previous:
        signal.signal(sig, _on_sigint)
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler if handler is not None else signal.SIG_DFL)
        if not _state["interrupted"]:  # else the process is leaving: keep them quiet
            threading.excepthook, sys.unraisablehook = hooks
        _state.update(saved)


def _parser_class() -> type:
    import argparse

    class _Parser(argparse.ArgumentParser):
        def error(self, message: str) -> NoReturn:  # one line, not usage + message
            self.exit(2, f"{self.prog}: error: {one_line(message)}\n")

    return _Parser


#: what ``shadergen --help`` says above the commands
DESCRIPTION = ("Write GLSL vertex/fragment shader pairs from light and BRDF modules, check "
               "them with glslang, draw them, and measure their accuracy and speed. "
               "'shadergen COMMAND --help' tells more about a command.")
EPILOG = ("Exit status: 0 done, 1 a shader rejected or out of tolerance, 2 bad input (one "
          "line on stderr), 3 glslangValidator cannot run, 130 interrupted. "
          "Docs: docs/cli.md.")


def build_parser() -> Any:
    import importlib
    import pkgutil

    from . import __version__, commands

    parser_class = _parser_class()
    parser = parser_class(prog="shadergen", description=DESCRIPTION, epilog=EPILOG)
    parser.add_argument("--version", action="version", version=f"shadergen {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=parser_class)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(sub)
    for command in sub.choices.values():
        command.add_argument("--module", action="append", default=[], metavar="FILE.py",
                             help="load the light or BRDF modules a Python file registers "
                             "(repeatable)")
    return parser


def script() -> NoReturn:
    """The ``shadergen`` command (and ``python -m shadergen``): :func:`main`, then out. A
    command stopped by Ctrl-C or SIGTERM leaves at once once it has said so, without the
    interpreter's exit, which joins the threads a stopped process pool leaves (its feeder
    may be blocked writing to workers that are gone: a hang)."""
    status = main()
    if status in (INTERRUPTED, TERMINATED):
        try:
            sys.stderr.flush()
        finally:
            os._exit(status)
    sys.exit(status)


def main(argv: Sequence[str] | None = None) -> int:
    with _interrupt_handling(), _guarded_stdout():
        command = "shadergen"
        try:
            parser = build_parser()
            try:
                args = parser.parse_args(argv)
            except SystemExit:  # --help, --version, a usage error: argparse has printed
                _flush_stdout()
                raise
            if args.command is None:
                parser.print_help()
                _flush_stdout()
                return 2
            command = f"shadergen {args.command}"
            status = _run(args, command)
            _flush_stdout()  # a full disk shows here, not as a lost line at exit
            return status
        except StdoutFailed as exc:  # `shadergen list > /dev/full`
            _say(f"{command}: error: cannot write to standard output: {exc}")
            _silence_stdout()
            return 2
        except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (Terminated)
            return _stopped(command, exc)
        except BrokenPipeError:  # `shadergen list | head -1`: the reader left, say nothing
            _silence_stdout()
            return 1
        except Exception as exc:  # one the signal's KeyboardInterrupt turned into
            stop = _signal_under(exc) if _state["interrupted"] else None
            if stop is None:
                raise
            return _stopped(command, stop)


def _stopped(command: str, exc: KeyboardInterrupt) -> int:
    """The one line of a command stopped by Ctrl-C (or SIGTERM), and its status."""
    sig, status, said = (signal.SIGTERM, TERMINATED, "terminated") \
        if isinstance(exc, Terminated) else (signal.SIGINT, INTERRUPTED, "interrupted")
    signal.signal(sig, signal.SIG_IGN)  # the line below, then out
    _say(f"{command}: {said}")
    return status


def _signal_under(exc: BaseException) -> KeyboardInterrupt | None:
    """The KeyboardInterrupt (or Terminated) the signal handler raised that ``exc`` was
    caused by: Python 3.11 turns one raised while a class is made (a dataclass field's
    __set_name__, as pygltflib's import runs) into a RuntimeError."""
    seen: set[int] = set()
    cause: BaseException | None = exc
    while cause is not None and id(cause) not in seen:
        if isinstance(cause, KeyboardInterrupt):
            return cause
        seen.add(id(cause))
        cause = cause.__cause__ or cause.__context__
    return None


def _run(args: Any, command: str) -> int:
    import warnings

    from .errors import ComposeError, UserError, ValidationFailure, show_path
    from .glslang import ToolUnavailable
    from .user_modules import load_file

    with warnings.catch_warnings(record=True) as caught:
        # the libraries' warnings (numpy overflow, GLFWError, Pillow) are kept off stderr:
        # a failure says what went wrong in its one line; --debug shows them
        warnings.simplefilter("always")
        try:
            for path in args.module:
                load_file(path)
            return int(args.run(args) or 0)
        except UserError as exc:
            if args.debug:
                raise
            _say(f"{command}: error: {exc}")
            return 2
        except ValidationFailure as exc:
            if args.debug:
                raise
            # glslang's own messages, several lines by design (the first names the source)
            print(f"{command}: {exc}", file=sys.stderr)
            return 1
        except ComposeError as exc:  # a module or template of ours is broken: say so plainly
            if args.debug:
                raise
            _say(f"{command}: internal error: {exc} (rerun with --debug)")
            return 1
        except ToolUnavailable as exc:  # glslang cannot run (a --module's snippet check)
            if args.debug:
                raise
            _say(f"{command}: {exc}")
            return 3
        except PermissionError as exc:  # a path the checks before the work could not see
            if args.debug:     # into (a folder without search permission): bad input too
                raise
            where = show_path(exc.filename) if exc.filename is not None else "a file"
            _say(f"{command}: error: {where}: {exc.strerror or 'permission denied'}")
            return 2
        finally:
            if args.debug:
                for w in caught:
                    warnings.showwarning(w.message, w.category, w.filename, w.lineno)


def _say(line: str) -> None:
    print(one_line(line), file=sys.stderr, flush=True)


class StdoutFailed(Exception):
    """Standard output cannot be written (a full disk, a closed descriptor). Not an
    OSError: argparse's help swallows those, and exited 0 having printed nothing."""


class _GuardedStdout:
    """sys.stdout during one main() call: a write or flush that fails raises StdoutFailed
    (a closed pipe stays a BrokenPipeError: the reader left, which is no error)."""

    def __init__(self, stream: Any) -> None:
        self._stream = stream

    def _guard(self, call: Any, *args: Any) -> Any:
        try:
            return call(*args)
        except BrokenPipeError:
            raise
        except (OSError, ValueError) as exc:
            raise StdoutFailed(getattr(exc, "strerror", None) or str(exc)) from None

    def write(self, text: str) -> int:
        return int(self._guard(self._stream.write, text))

    def flush(self) -> None:
        self._guard(self._stream.flush)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


@contextmanager
def _guarded_stdout() -> Iterator[None]:
    saved = sys.stdout
    if isinstance(saved, _GuardedStdout):
        yield
        return
    # None: descriptor 1 was closed at start (`shadergen list >&-`), and print() dropped
    # every line without a word, exit 0
    sys.stdout = _GuardedStdout(saved if saved is not None  # type: ignore[assignment]
                                else _ClosedStream())
    try:
        yield
    finally:
        sys.stdout = saved


class _ClosedStream:
    """Standard output when the process started without descriptor 1."""

    def write(self, text: str) -> int:
        raise OSError(errno.EBADF, "it is closed (no file descriptor 1)")

    def flush(self) -> None:
        pass

    def fileno(self) -> int:
        raise OSError(errno.EBADF, "no file descriptor 1")


def _flush_stdout() -> None:
    if sys.stdout is not None:
        sys.stdout.flush()


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    sys.exit(main())
