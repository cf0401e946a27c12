"""Signals held back while a command forks worker processes (validate --all's pool)."""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator

#: the signals a command stops on (cli.py's handler)
STOPPING = {signal.SIGINT, signal.SIGTERM}


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Ctrl-C and SIGTERM held back while a pool forks its workers: a handler that ran
    between a fork and multiprocessing's note of the child missed that child when it
    stopped the workers, and the child, waiting for work that never came, kept the
    command's stderr open (a hang, seen twice under load). Delivered when released."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    signal.pthread_sigmask(signal.SIG_BLOCK, STOPPING)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, STOPPING)


def let_signals_in() -> None:
    """A worker's first step: it was forked with the signals held; let them in."""
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, STOPPING)
