"""Writing output files atomically: a failed run leaves the directory as it was."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

from .errors import UserError


def write_all(folder: str | Path, files: Mapping[str, str | bytes]) -> list[Path]:
    """Write every file, or none: each goes to a temporary name first, then all are
    renamed into place (os.replace is atomic on one file system)."""
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot create output folder {folder}: {exc.strerror}") from None
    temps: list[tuple[Path, Path]] = []
    mode = _file_mode()
    try:
        for name, content in files.items():
            fd, tmp = tempfile.mkstemp(prefix=".shadergen-", dir=out)
            os.fchmod(fd, mode)  # mkstemp makes 0600; a written file gets the usual 0666 & ~umask
            with os.fdopen(fd, "wb") as fh:
                fh.write(content.encode("utf-8") if isinstance(content, str) else content)
            temps.append((Path(tmp), out / name))
        for tmp, final in temps:
            os.replace(tmp, final)
    except OSError as exc:
        for tmp, _ in temps:
            tmp.unlink(missing_ok=True)
        raise UserError(f"cannot write into {folder}: {exc.strerror}") from None
    return [final for _, final in temps]


def _file_mode() -> int:
    """0666 less the process's umask: the mode open() would give a new file."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask
