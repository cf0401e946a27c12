"""Calls into a module's accuracy hooks (``reference``, ``error_budget``, ...), checked.

A user module's hook is the user's code: an exception it raises, or a value that is not
numbers of the shape the harness reads, was a traceback from deep inside the harness
(numpy's broadcasting error, an AttributeError of the user's own). Here it becomes one
UserError naming the module, the hook and the user's line. shadergen's own modules are
trusted: their failures stay bugs, with their tracebacks.
"""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError, show


def is_builtin(module: type) -> bool:
    return module.__module__.split(".", 1)[0] == "shadergen"


def call(module: type, hook: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """``fn(*args, **kwargs)``, a UserError naming the module and its line if a user
    module's hook raises."""
    try:
        return fn(*args, **kwargs)
    except UserError:
        raise
    except Exception as exc:  # noqa: BLE001 - the user's code: say where, in one line
        if is_builtin(module):
            raise
        said = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
        raise UserError(f"module {_name(module)}: its {hook} raised {said}{_where(module, exc)}") \
            from None


def values(module: type, hook: str, value: Any, n: int, width: int | None = None, *,
           nonnegative: bool = False) -> np.ndarray:
    """``value`` as float64 (n,) or (n, width), a UserError for a user module's hook that
    gave something else, NaN or inf (or a negative error, with ``nonnegative``)."""
    if is_builtin(module):  # trusted, and kept as it is (a view the caller may write)
        return np.asarray(value, dtype=np.float64)
    shape = (n,) if width is None else (n, width)
    try:
        arr = np.array(np.broadcast_to(np.asarray(value, dtype=np.float64), shape))
    except (TypeError, ValueError):
        got = f"shape {np.shape(value)}" if isinstance(value, np.ndarray) else show(value)
        raise UserError(f"module {_name(module)}: its {hook} gave {got} for {n} samples; "
                        f"it must give numbers of shape {shape}") from None
    bad = ~np.isfinite(arr) | ((arr < 0) if nonnegative else False)
    if bad.any():
        count = int(bad.any(axis=-1).sum()) if arr.ndim > 1 else int(bad.sum())
        what, rule = (("NaN, inf or a negative error", "an error is a finite number >= 0")
                      if nonnegative else
                      ("NaN or inf", "where the formula has no value, give its limit"))
        raise UserError(f"module {_name(module)}: its {hook} gave {what} at {count} of {n} "
                        f"samples; {rule}")
    return arr


def _name(module: type) -> str:
    return repr(getattr(module, "name", module.__name__))


def _where(module: type, exc: BaseException) -> str:
    """`` (m.py:12)``: the innermost line of the module's own file, if any."""
    source = getattr(sys.modules.get(module.__module__), "__file__", None)
    if source is None:
        return ""
    frames = [f for f in traceback.extract_tb(exc.__traceback__)
              if Path(f.filename).resolve() == Path(source).resolve()]
    if not frames:
        return ""
    return f" ({Path(source).name}:{frames[-1].lineno})"
