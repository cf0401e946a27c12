"""Loading a user's modules from a Python file (``--module FILE.py``, a scene's
``modules = [...]``).

The file is run as a module of its own; the classes it decorates with
``@shadergen.register`` go into the registry being loaded (the default one unless
another is given). A module's snippets sit beside the file, as for a built-in.
"""

from __future__ import annotations

import contextvars
import hashlib
import importlib.util
import os
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from . import module_check  # noqa: F401 - installs the GLSL check registration runs
from .api_checks import check_registry_argument
from .errors import UserError, message_of, show
from .files import check_path_text
from .modules import Module
from .registry import DEFAULT_REGISTRY, Registry

#: the registry ``register()`` adds to while a file is being loaded
ACTIVE: contextvars.ContextVar[Registry | None] = contextvars.ContextVar("registry",
                                                                         default=None)


@contextmanager
def loading_into(registry: Registry) -> Iterator[None]:
    token = ACTIVE.set(registry)
    try:
        yield
    finally:
        ACTIVE.reset(token)


def register(module: type[Module]) -> type[Module]:
    """Register a module (also a class decorator): into the registry a file is being
    loaded into, else the default registry. Registering a name again replaces the
    earlier module of that name; the pairs that use it get a new key."""
    return (ACTIVE.get() or DEFAULT_REGISTRY).register(module)


def load_file(path: str | Path, registry: Registry = DEFAULT_REGISTRY) -> list[type[Module]]:
    """Run ``path`` and return the modules it registered into ``registry``."""
    if not isinstance(path, (str, os.PathLike)):  # None, a list: os.fspath's TypeError
        raise UserError(f"load_modules(path) = {show(path)} must be a path (a str), not a "
                        f"{type(path).__name__}")
    registry = check_registry_argument(registry, "load_modules(registry)") or DEFAULT_REGISTRY
    if "\0" in str(path):
        raise UserError(f"module file {str(path)!r}: the path contains a NUL byte")
    p = check_path_text(path, "module file")  # a name past 255 bytes: pathlib raised
    if p.suffix != ".py":
        raise UserError(f"module file {path}: must be a Python file (.py)")
    if not p.is_file():
        raise UserError(f"module file not found: {path}" if not p.exists()
                        else f"module file {path} is not a file")
    resolved = p.resolve()
    # os.fsencode: a name of bytes that are not UTF-8 (surrogates in str) is still a name
    digest = hashlib.sha256(os.fsencode(resolved)).hexdigest()[:12]
    name = f"shadergen_user_{resolved.stem}_{digest}"
    spec = importlib.util.spec_from_file_location(name, resolved)
    if spec is None or spec.loader is None:
        raise UserError(f"module file {path}: cannot be loaded as Python")
    before = set(map(id, registry.modules()))
    code = importlib.util.module_from_spec(spec)
    sys.modules[name] = code
    try:
        with loading_into(registry):
            spec.loader.exec_module(code)
    except UserError as exc:
        sys.modules.pop(name, None)
        raise UserError(f"module file {path}: {exc}") from None
    except SyntaxError as exc:
        sys.modules.pop(name, None)
        where = f":{exc.lineno}" if exc.lineno else ""  # a NUL byte has no line
        raise UserError(f"module file {path}{where}: syntax error: {exc.msg}") from None
    except KeyboardInterrupt:
        sys.modules.pop(name, None)
        raise
    except BaseException as exc:  # the user's code failed: say where, in one line
        # BaseException: a module's sys.exit(0) ended the command silently with status 0,
        # and a GeneratorExit or bare BaseException was a traceback
        sys.modules.pop(name, None)
        frames = [f for f in traceback.extract_tb(exc.__traceback__)
                  if Path(f.filename).resolve() == resolved]
        where = f":{frames[-1].lineno}" if frames else ""
        if isinstance(exc, SystemExit):
            said = f"called sys.exit({exc.code!r}) while it was loaded"
        else:
            text = message_of(exc)
            said = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
        raise UserError(f"module file {path}{where}: {said}") from None
    added = [m for m in registry.modules() if id(m) not in before]
    if not added:
        raise UserError(f"module file {path} registers no module: decorate a LightModule or "
                        "BrdfModule subclass with @shadergen.register")
    return added
