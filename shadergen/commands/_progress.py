"""Progress on stderr for the commands that run past a few seconds (``validate --all``,
``accuracy``): a tqdm bar with a count, the step under way and an ETA.

It shows only where someone watches: stderr is a terminal, the ``CI`` variable is not
set (CI runners set it), and ``--no-progress`` was not given. Elsewhere nothing is
written, so a log or a pipe holds the command's results alone.
"""

from __future__ import annotations

import os
import sys
from typing import Any, TextIO


def wanted(no_progress: bool, stream: TextIO | None = None) -> bool:
    """Whether a bar goes on ``stream`` (stderr): a terminal, no CI, no --no-progress."""
    if no_progress or os.environ.get("CI", "").strip().lower() not in ("", "0", "false"):
        return False
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):  # closed, or no descriptor behind it
        return False


def bar(total: int, desc: str, unit: str, show: bool) -> Any:
    """A tqdm bar on stderr, or one that writes nothing when ``show`` is false."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, disable=not show, file=sys.stderr,
                dynamic_ncols=True, mininterval=0.5, leave=False)


class Steps:
    """A bar over ``total`` steps, fed by a measuring function's ``progress(what)``
    callback, which it calls as each step starts: a call ends the step before it and
    names the new one; :meth:`close` ends the last."""

    def __init__(self, total: int, desc: str, show: bool) -> None:
        self._bar = bar(total, desc, "step", show)
        self._open = False

    def __call__(self, what: str) -> None:
        if self._open:
            self._bar.update(1)
        self._open = True
        self._bar.set_postfix_str(what)

    def close(self) -> None:
        if self._open:
            self._bar.update(1)
            self._open = False
        self._bar.close()

    def __enter__(self) -> Steps:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
