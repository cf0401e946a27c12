"""Errors a user can cause, kept apart from bugs of ours.

Everything that a user writes (a flag, a scene file, a module of their own) and
that we refuse raises a subclass of :class:`UserError`. The CLI prints its
message on one line and exits with status 2; anything else is a bug and keeps
its traceback.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class UserError(ValueError):
    """Bad input: the message names what the user wrote and what is accepted."""


class ComposeError(RuntimeError):
    """A template could not be rendered: a bug in a module or a template."""


class ValidationFailure(RuntimeError):
    """glslang rejected a source (CLI exit status 1)."""


def unknown_name(what: str, given: str, choices: Iterable[str], where: str = "") -> UserError:
    """`unknown diffuse 'lamber' (did you mean 'lambert'?); choose from: …`."""
    options = sorted(choices)
    close = difflib.get_close_matches(given, options, n=1) if isinstance(given, str) else []
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    # repr: what the user wrote, quoted, with any newline or control character escaped
    prefix = f"{where}: " if where else ""
    return UserError(f"{prefix}unknown {what} {given!r}{hint}; choose from: {', '.join(options)}")
