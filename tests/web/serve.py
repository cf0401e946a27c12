"""A static http server on 127.0.0.1 for the browser tests that load ES modules: a page
from file:// may import no module, so those pages are served (as a user must serve them).
The npm packages the tests use (tests/web/npm, pinned, installed by scripts/setup.sh)."""

from __future__ import annotations

import functools
import http.server
import os
import shutil
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

NPM = Path(__file__).resolve().parent / "npm"
NODE_MODULES = NPM / "node_modules"


def npm_package(name: str) -> Path:
    """The folder of an npm package of tests/web/npm; a test skips without it (under CI,
    which runs scripts/setup.sh and so `npm ci` there, it fails)."""
    folder = NODE_MODULES / name
    if not (folder / "package.json").is_file():
        why = (f"npm package {name} is not installed in {NPM} (scripts/setup.sh runs "
               "`npm ci` there; it needs npm)")
        if os.environ.get("CI") or shutil.which("npm"):
            pytest.fail(why)
        pytest.skip(why + ": npm is not installed")
    return folder


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002
        pass


@contextmanager
def serve(folder: Path) -> Iterator[str]:
    """Serve ``folder`` over http while the block runs; yields its base URL."""
    handler = functools.partial(_Quiet, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()
