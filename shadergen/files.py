"""Writing output files atomically: a failed run leaves the directory as it was.

The files of one call (a pair's .vert, .frag and .json) are written as one unit:
each goes to a temporary name first, then all are renamed into place while the
process holds an exclusive lock (``fcntl.flock``) on the output folder itself, so
that concurrent runs writing the same names never leave a mix of two runs' files.
No lock file is left behind: the lock is on the folder's own descriptor.

:func:`check_file_name` is the one rule for names a user chooses (``--name``, a
scene's ``name``): a plain file name in the output folder, printable, one line.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path

from .errors import UserError, show, show_path

#: the longest base name accepted (NAME_MAX is 255 bytes; suffixes and temp names need room)
MAX_NAME_BYTES = 200

TEMP_PREFIX = ".shadergen-"


def name_problem(name: str) -> str | None:
    """Why ``name`` is not a plain file name, or None."""
    if not name:
        return "is empty"
    if any(ord(c) < 32 or ord(c) == 127 or c in "\u2028\u2029\x85" for c in name):
        return "holds a control character (a newline, a tab, a NUL byte)"
    if "/" in name or "\\" in name:
        return "holds a '/': it must name a file in the output folder"
    if name.startswith("."):
        return "starts with '.' (a hidden file, or a way out of the output folder)"
    if name != name.strip():
        return "starts or ends with a space"
    try:
        size = len(name.encode("utf-8"))
    except UnicodeEncodeError:
        return "is not valid text (a lone surrogate)"
    if size > MAX_NAME_BYTES:
        return f"is longer than {MAX_NAME_BYTES} bytes"
    return None


def fit_name(name: str, limit: int = MAX_NAME_BYTES - 8) -> str:
    """``name`` as a base name of at most ``limit`` bytes (room for a suffix: ``.json``):
    as it is when it fits, else its head and 12 hex digits of its SHA-256 (a pair's name
    of 271 characters -> 192 bytes; distinct names stay distinct). For the names shadergen
    makes from a structure, which nobody chose and may be long; a name the user chose
    is checked as written (:func:`check_file_name`)."""
    data = name.encode("utf-8", "surrogatepass")
    if len(data) <= limit:
        return name
    import hashlib

    digest = hashlib.sha256(data).hexdigest()[:12]
    head = data[:limit - len(digest) - 1].decode("utf-8", "ignore").rstrip(" .-")
    return f"{head}-{digest}"


def check_file_name(name: object, what: str) -> str:
    """``name`` if it is a plain file name, else a UserError naming ``what``."""
    if not isinstance(name, str):
        raise UserError(f"{what} = {show(name)} must be a string")
    problem = name_problem(name)
    if problem:
        raise UserError(f"{what} {show(name)} must be a plain file name: it {problem}")
    return name


def check_path_text(path: object, what: str) -> Path:
    """A path a user wrote, as a Path; NUL bytes and "" refused (the OS cannot take them)."""
    text = os.fspath(path) if isinstance(path, os.PathLike) else path
    if isinstance(text, bytes):
        text = os.fsdecode(text)
    if not isinstance(text, str):
        raise UserError(f"{what} = {show(path)} must be a path")
    if not text:
        raise UserError(f"{what}: the path is empty")
    if "\0" in text:
        raise UserError(f"{what} {show(text)}: a path cannot hold a NUL byte")
    try:  # pathlib's exists() and is_dir() raise this one (they ignore only "not found")
        os.stat(text)
    except OSError as exc:
        if exc.errno == errno.ENAMETOOLONG:
            raise UserError(f"{what} {show(text)}: the path is too long for the file system "
                            "(a name past 255 bytes, or the whole past 4096)") from None
    return Path(text)


@contextlib.contextmanager
def folder_lock(folder: Path) -> Iterator[None]:
    """An exclusive flock on ``folder`` (its own descriptor: no lock file), held while
    the body runs. Where the file system has no flock, the body runs unlocked."""
    try:
        import fcntl
    except ImportError:  # not POSIX
        yield
        return
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        yield
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
        except OSError:  # no flock on this file system (some network mounts)
            pass
        yield
    finally:
        os.close(fd)  # closing releases the lock


def write_all(folder: str | Path, files: Mapping[str, str | bytes]) -> list[Path]:
    """Write every file, or none: each goes to a temporary name first, then all are
    renamed into place (os.replace is atomic on one file system) under the folder's lock.
    On any failure (Ctrl-C included) the temporary files are removed, and so is the
    folder if this call made it."""
    given = check_path_text(folder, "output folder")
    for name in files:
        check_file_name(name, "output file name")
    out = resolved(given, "output folder")  # one name for the folder: a link's target
    if out.exists() and not out.is_dir():
        raise UserError(f"output folder {show_path(folder)} is a file, not a folder")
    for name in files:
        target = out / name
        if target.exists() and not (target.is_file() or target.is_symlink()):
            # rename would put the file in its place: as root, over /dev/full itself
            raise UserError(f"{show_path(target)} exists and is not a regular file (a "
                            "folder, device, pipe or socket)")
    made = _missing_parents(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot create output folder {show_path(folder)}: "
                        f"{exc.strerror}") from None
    temps: list[tuple[Path, Path]] = []
    mode = _file_mode()
    done = False
    try:
        with folder_lock(out):
            for name, content in files.items():
                final = _through_link(out / name, given / name)
                fd, tmp = tempfile.mkstemp(prefix=TEMP_PREFIX, dir=final.parent)
                temps.append((Path(tmp), final))
                os.fchmod(fd, mode)  # mkstemp makes 0600; the usual 0666 & ~umask instead
                with os.fdopen(fd, "wb") as fh:
                    fh.write(content.encode("utf-8") if isinstance(content, str) else content)
            with _signals_held():  # the renames run to the end: all files or none
                for tmp, final in temps:
                    os.replace(tmp, final)
        done = True
    except OSError as exc:
        raise UserError(f"cannot write into {show_path(folder)}: {exc.strerror}") from None
    finally:
        if not done:
            for tmp, _ in temps:
                with contextlib.suppress(OSError):
                    tmp.unlink()
            for path in made:  # deepest first; only the folders this call made, if empty
                with contextlib.suppress(OSError):
                    path.rmdir()
    return [given / name for name in files]


def resolved(path: Path, what: str) -> Path:
    """``path`` with every symbolic link and ``..`` resolved, once: the folder each later
    step names (``e/../e`` stays reachable while e is renamed; a link to a folder stays a
    link, its target is written). A link that leads back to itself is refused."""
    real = Path(os.path.realpath(path))
    if real.is_symlink():  # realpath stops at a loop
        raise UserError(f"{what} {show_path(path)} is a symbolic link that leads back to "
                        "itself")
    return real


def _through_link(path: Path, given: Path) -> Path:
    """Where a file written as ``path`` goes: a symbolic link's target (the file it
    names is replaced, the user's link stays a link), else ``path``."""
    if not path.is_symlink():
        return path
    real = Path(os.path.realpath(path))
    if real.is_symlink():  # a loop: the link itself is replaced by the file
        return path
    if real.exists() and not real.is_file():
        raise UserError(f"{show_path(given)} is a link to {show_path(real)}, which is not a "
                        "regular file (a folder, device, pipe or socket)")
    if not real.parent.is_dir():
        raise UserError(f"{show_path(given)} is a link into folder {show_path(real.parent)}, "
                        "which does not exist")
    return real


def write_file(path: str | Path, content: str | bytes) -> Path:
    """One output file, written as :func:`write_all` writes (all of it or nothing)."""
    path = Path(path)
    return write_all(path.parent, {path.name: content})[0]


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM wait (delivered right after) while the body runs."""
    import signal
    import threading

    held = {signal.SIGINT, signal.SIGTERM}
    if not hasattr(signal, "pthread_sigmask") or \
            threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _missing_parents(path: Path) -> list[Path]:
    """``path`` and its ancestors that do not exist yet, deepest first."""
    missing = []
    for p in (path, *path.parents):
        if p.exists():
            break
        missing.append(p)
    return missing


def _file_mode() -> int:
    """0666 less the process's umask: the mode open() would give a new file."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask
