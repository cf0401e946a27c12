"""Errors a user can cause, kept apart from bugs of ours.

Everything that a user writes (a flag, a scene file, a module of their own, an
argument of the Python API) and that we refuse raises a subclass of
:class:`UserError`. The CLI prints its message on one line and exits with
status 2; anything else is a bug and keeps its traceback.

Messages echo what the user wrote through :func:`show`, the one helper that
quotes, escapes and shortens user values, so that a message stays one short line
whatever was written (a newline, a NUL byte, a 100,000-number colour).
"""

from __future__ import annotations

import difflib
import math
import os
import re
from collections.abc import Iterable, Mapping

#: the longest echo of one user value in a message, in characters (about)
SHOWN_CHARS = 80
#: the most items of a list echoed before it is cut: "[1, 2, 3, ... (100000 items)]"
SHOWN_ITEMS = 6
#: the longest message line the CLI prints; anything past it is cut
MESSAGE_CHARS = 600

_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")


class UserError(ValueError):
    """Bad input: the message names what the user wrote and what is accepted."""


class ComposeError(RuntimeError):
    """A template could not be rendered: a bug in a module or a template."""


class ValidationFailure(RuntimeError):
    """glslang rejected a source (CLI exit status 1)."""


def show(value: object, limit: int = SHOWN_CHARS) -> str:
    """``value`` as a message echoes it: strings quoted with control characters escaped
    (``'kd=1\\n2'``), numbers as ``%g``, lists as ``[1, 2]``; the result is one line of
    about ``limit`` characters at most, long values cut in the middle with their size."""
    if isinstance(value, str):
        text = repr(value)
        if len(text) > limit:
            keep = max(limit - 24, 8)
            text = f"{text[:keep * 2 // 3]}...{text[-(keep // 3):]} ({len(value)} characters)"
        return text
    if isinstance(value, bytes):
        return show(value.decode("utf-8", "backslashreplace"), limit)
    if isinstance(value, bool) or value is None:
        return str(value).lower() if isinstance(value, bool) else "None"
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, int):
        return _integer(value, limit)
    if hasattr(value, "tolist") and hasattr(value, "shape"):  # numpy arrays and scalars
        try:
            return show(value.tolist(), limit)  # type: ignore[union-attr]
        except Exception:  # noqa: BLE001 - an odd array-like: fall back to its repr
            pass
    if isinstance(value, Mapping):
        items = list(value.items())
        shown = [f"{show(k, limit // 3)}: {show(v, limit // 3)}" for k, v in items[:SHOWN_ITEMS]]
        return _joined("{", shown, len(items), "}", limit)
    if isinstance(value, (list, tuple)):
        shown = [show(v, limit // 2) for v in value[:SHOWN_ITEMS]]
        return _joined("[", shown, len(value), "]", limit)
    try:
        text = str(value)
    except Exception:  # noqa: BLE001 - a value whose str() fails: say what it is
        text = f"<{type(value).__name__}>"
    return _clip(escape_controls(text), limit)


def _integer(value: int, limit: int) -> str:
    try:
        text = str(value)
    except ValueError:  # more digits than Python converts (sys.get_int_max_str_digits)
        return f"<an integer of about {int(value.bit_length() * math.log10(2))} digits>"
    if len(text) <= limit:
        return text
    return f"{text[:12]}... ({len(text.lstrip('-'))} digits)"


def _joined(open_: str, shown: list[str], total: int, close: str, limit: int) -> str:
    out, length = [], 0
    for text in shown:
        if length + len(text) > limit and out:
            break
        out.append(text)
        length += len(text) + 2
    if len(out) < total:
        return f"{open_}{', '.join(out)}, ... ({total} items){close}"
    return f"{open_}{', '.join(out)}{close}"


def _clip(text: str, limit: int) -> str:
    if len(text) <= limit:
        return text
    keep = max(limit - 24, 8)
    return f"{text[:keep * 2 // 3]}...{text[-(keep // 3):]} ({len(text)} characters)"


def escape_controls(text: str) -> str:
    """Newlines, tabs, NUL and other control characters written as escapes (``\\n``)."""
    return _CONTROL.sub(lambda m: repr(m.group())[1:-1], text)


def show_path(path: object, limit: int = 2 * SHOWN_CHARS) -> str:
    """A path as messages echo it: unquoted (``scene file not found: x.toml``), control
    characters escaped, long ones cut in the middle."""
    try:
        text = os.fsdecode(path)  # type: ignore[arg-type]
    except TypeError:
        text = str(path)
    return _clip(escape_controls(text), limit)


def one_line(message: str, limit: int = MESSAGE_CHARS) -> str:
    """A message as the CLI prints it: control characters escaped, at most ``limit``
    characters. Every message goes through here, the last guard of "one line"."""
    return _clip(escape_controls(str(message)), limit)


def type_name(value: object) -> str:
    """``a str``, ``an int``, ``None``: what a value is, for "must be ..." messages."""
    if value is None:
        return "None"
    name = type(value).__name__
    return f"{'an' if name[:1].lower() in 'aeiou' else 'a'} {name}"


def unknown_name(what: str, given: object, choices: Iterable[str], where: str = "") -> UserError:
    """`unknown diffuse 'lamber' (did you mean 'lambert'?); choose from: …`."""
    options = sorted(choices)
    close = (difflib.get_close_matches(given, options, n=1)
             if isinstance(given, str) and len(given) <= 100 else [])
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    # show: what the user wrote, quoted, with any newline or control character escaped
    prefix = f"{where}: " if where else ""
    # a user's empty Registry() has no choices: say so rather than end in ": "
    listed = ", ".join(options) if options else "none (the registry holds no such module)"
    return UserError(f"{prefix}unknown {what} {show(given)}{hint}; choose from: {listed}")


def message_of(exc: BaseException) -> str:
    """An exception's message, even from a user's class whose __str__ raises."""
    try:
        return str(exc)
    except Exception:  # noqa: BLE001 - the user's class: any failure of it is theirs
        return "(its message cannot be read: its __str__ raised)"
