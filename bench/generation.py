"""What generating costs: compose per pair (cache miss and hit), a cold
``shadergen generate`` process, and ``shadergen validate`` wall time.

Process times are quoted beside a bare ``python -c pass`` started the same way,
interleaved with it, so a loaded machine shows as a slow baseline rather than
as a slow generator.
"""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import shadergen as sg

from .scenes import Scene


def shadergen_command() -> list[str]:
    """The installed console script next to this interpreter, else ``python -m shadergen``."""
    script = Path(sys.executable).with_name("shadergen")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "shadergen"]


def compose_times(scenes: Sequence[Scene], repeats: int, batch: int = 100) -> list[dict[str, Any]]:
    """Per scene: median seconds of a compose that misses the cache (the cache
    emptied first; templates and snippets already loaded) and of one that hits it
    (timed over ``batch`` calls, as one call is below the clock's resolution)."""
    rows = []
    for scene in scenes:
        cold, warm = [], []
        for _ in range(repeats):
            sg.clear_cache()
            start = time.perf_counter()
            sg.compose(scene.material, scene.lights)
            cold.append(time.perf_counter() - start)
            start = time.perf_counter()
            for _ in range(batch):
                sg.compose(scene.material, scene.lights)
            warm.append((time.perf_counter() - start) / batch)
        rows.append({"scene": scene.number, "cold_s": statistics.median(cold),
                     "warm_s": statistics.median(warm)})
    return rows


def first_compose_time() -> float:
    """A compose in a fresh interpreter after ``import shadergen``: the first one also
    loads the Jinja templates and the snippet files."""
    code = ("import time, shadergen as s; t = time.perf_counter(); "
            "s.compose(s.material('lambert'), {'directional': 1}); "
            "print(time.perf_counter() - t)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    return float(done.stdout.strip())


def _timed(cmd: Sequence[str]) -> float:
    start = time.perf_counter()
    subprocess.run(list(cmd), capture_output=True, check=True)
    return time.perf_counter() - start


def generate_process_times(repeats: int) -> dict[str, Any]:
    """``shadergen generate --light directional -o TMP`` against ``python -c pass``."""
    gen, bare = [], []
    with tempfile.TemporaryDirectory(prefix="shadergen-bench-") as tmp:
        cmd = [*shadergen_command(), "generate", "--light", "directional", "-o", tmp]
        _timed(cmd)  # the first run warms the file cache and writes .pyc files
        for _ in range(repeats):
            gen.append(_timed(cmd))
            bare.append(_timed([sys.executable, "-c", "pass"]))
    return {"command": "shadergen generate --light directional -o DIR",
            "generate_s": statistics.median(gen), "python_start_s": statistics.median(bare),
            "runs": repeats}


_SUMMARY = re.compile(r"(\d+) pairs, (\d+) sources")


def validate_time(smoke: bool, files: Sequence[Path] = ()) -> dict[str, Any]:
    """Wall time of ``shadergen validate --all`` (the whole variant matrix on all
    cores), or in smoke mode of ``shadergen validate FILES`` on the given files."""
    if smoke:
        cmd = [*shadergen_command(), "validate", *map(str, files)]
        label = f"shadergen validate ({len(files)} files)"
    else:
        cmd = [*shadergen_command(), "validate", "--all", "--no-progress"]
        label = "shadergen validate --all --no-progress"
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{label} failed:\n{done.stdout}{done.stderr}")
    out: dict[str, Any] = {"command": label, "seconds": seconds, "cores": os.cpu_count(),
                           "summary": done.stdout.strip().splitlines()[-1]}
    # highp, then the ES targets' mediump pairs: the sum is what glslang checked
    found = _SUMMARY.findall(done.stdout.strip().splitlines()[-1]) if done.stdout.strip() else []
    if found:
        out["pairs"] = sum(int(p) for p, _ in found)
        out["sources"] = sum(int(s) for _, s in found)
    return out
