"""``python -m bench.gltf_three``: the glTF sphere grid's frame time, shadergen's pairs
against three.js's own MeshStandardMaterial program, in one headless Chromium.

The asset is tests/gltf/scenes.py's 4 x 4 sphere grid under one KHR_lights_punctual
light (``--asset grid``, the default), its maps plane (``--asset maps``: normal,
metallic-roughness, emissive and base colour maps) or its alpha planes (``--asset alpha``:
opaque, masked and two blended). Three contenders draw it at the same size in one page (tests/web/pages/
gltf_bench.html), each on its own WebGL2 context made with the same attributes, sRGB
output, no antialiasing: **shadergen** (the Scene of the shadergen.js and data.js that
``shadergen web ASSET --encoding srgb --gltf-brdf mix`` writes, the page's own draw),
**three.js** (GLTFLoader, MeshStandardMaterial as it stands) and **three.js neutral**
(its multiscatter and geometry_roughness departures from glTF off, as
gltf_three.html's NEUTRAL: the program that draws what shadergen draws). Chromium is
launched as the browser tests launch it (tests/web/conftest.py), so WebGL runs on
SwiftShader, on the CPU.

**First draw**: a contender's first draw in the process (its program compiled and linked
there, the draw and a 1-pixel readPixels that waits for it), after a MeshBasicMaterial
quad on a context of its own has paid for the GL's start; shadergen's first, then
three.js's, then the neutral one's. **First draw again**: the median of COMPILES - 1 more,
each contender made again on a new context, in rounds: Chromium's GPU process may keep
what it compiled across contexts, so these can be lower than a page's first load. **Frame**: a
draw and a 1-pixel readPixels; WARMUP untimed rounds, then FRAMES rounds that draw the
contenders back to back, starting one further along each round; the ratio is the median
of the per-round ratios shadergen / that contender, with its quartiles (a machine that
slows between rounds cancels out), as BENCHMARKS.md's method does.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "tests" / "web" / "pages" / "gltf_bench.html"
#: the page's contenders, in its order, and what the table calls them
LABELS = {"shadergen": "shadergen (mix)", "three": "three.js",
          "three_neutral": "three.js, departures off"}
OURS = "shadergen"


def quartiles(values: Sequence[float]) -> tuple[float, float, float]:
    if len(values) < 2:
        return (values[0],) * 3
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return q1, q2, q3


def cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def site(asset: Path) -> tuple[Path, Path]:
    """The served folder (three.js, its loader and the glTF file, as gltf_three.site
    makes it) with the bench page and ``shadergen web``'s output of ``asset`` in it;
    returns the folder and the page's path in it."""
    from shadergen.cli import main as shadergen
    from tests.web.gltf_three import site as three_site

    served = three_site()
    shutil.copy(asset, served / "files" / asset.name)
    web = served / f"web-{asset.stem}"
    args = ["web", str(asset), "-o", str(web), "--encoding", "srgb", "--gltf-brdf", "mix"]
    with contextlib.redirect_stdout(io.StringIO()):  # its "wrote ..." line
        done = shadergen(args)
    if done != 0:
        raise SystemExit(f"shadergen {' '.join(args)} failed")
    page = served / "gltf_bench.html"
    shutil.copy(PAGE, page)
    return served, page


def rows_of(names: Sequence[str], first: dict[str, list[float]],
            times: dict[str, list[float]], means: dict[str, float]) -> list[dict[str, Any]]:
    """A row per contender: its first draws, its frames' quartiles and the per-round
    ratio shadergen / it with its quartiles."""
    rows = []
    for n in names:
        q1, median, q3 = quartiles(times[n])
        r1, ratio, r3 = quartiles([a / b for a, b in zip(times[OURS], times[n])])
        again = statistics.median(first[n][1:]) if len(first[n]) > 1 else None
        rows.append({"name": n, "label": LABELS.get(n, n), "first_draw_ms": first[n][0],
                     "first_draw_again_ms": again, "first_draws_ms": first[n],
                     "median_ms": median, "q1_ms": q1, "q3_ms": q3, "ours_over_it": ratio,
                     "ratio_q1": r1, "ratio_q3": r3, "mean_level": means[n]})
    return rows


#: the assets by name: what the table calls each, and how tests/gltf/scenes.py makes it
ASSETS = {"grid": "glTF sphere grid", "maps": "glTF maps plane", "alpha": "glTF alpha planes"}


def make_asset(name: str, folder: Path, light: str) -> Path:
    from tests.gltf import scenes

    if name == "maps":
        return scenes.maps_plane(folder)
    if name == "alpha":
        return scenes.alpha_planes(folder)
    return scenes.sphere_grid(folder, [light])


def measure(size: tuple[int, int], frames: int, warmup: int, light: str,
            compiles: int = 3, asset_name: str = "grid") -> dict[str, Any]:
    """Everything the table says, from one Chromium process."""
    from playwright.sync_api import sync_playwright

    from tests.web.conftest import CHROMIUM_ARGS, chromium_path
    from tests.web.serve import serve

    exe = chromium_path()
    if exe is None:
        raise SystemExit("Chromium is not installed (Debian/Ubuntu: apt-get install chromium)")
    started = time.perf_counter()
    load_start = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        asset = make_asset(asset_name, Path(tmp), light)
        served, page_file = site(asset)
        said: list[str] = []
        with sync_playwright() as p, serve(served) as url:
            browser = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
            try:
                page = browser.new_context(viewport={"width": size[0], "height": size[1]},
                                           device_scale_factor=1).new_page()
                page.on("console", lambda m: said.append(f"{m.type}: {m.text}"))
                page.on("pageerror", lambda e: said.append(f"pageerror: {e}"))
                query = f"gltf=files/{asset.name}&web=web-{asset.stem}&size={size[0]}x{size[1]}"
                page.goto(f"{url}{page_file.name}?{query}")
                failed = page.evaluate("() => bench.ready.then(() => null, "
                                       "(e) => String(e && e.message || e))")
                if failed is not None:
                    raise SystemExit(f"the bench page failed: {failed}; console: {said}")
                names: list[str] = page.evaluate("() => bench.names")
                first: dict[str, list[float]] = {n: [] for n in names}
                for _ in range(compiles):
                    for n in names:
                        first[n].append(page.evaluate("(n) => bench.first(n)", n))
                times: dict[str, list[float]] = {n: [] for n in names}
                for r in range(warmup + frames):
                    order = names[r % len(names):] + names[:r % len(names)]
                    drawn = {n: page.evaluate("(n) => bench.frame(n)", n) for n in order}
                    if r >= warmup:
                        for n in names:
                            times[n].append(drawn[n])
                means = {n: page.evaluate("(n) => bench.mean(n)", n) for n in names}
                gl = page.evaluate("() => [bench.renderer, bench.version]")
                version = browser.version
            finally:
                browser.close()
    errors = [s for s in said if s.startswith(("error", "pageerror"))]
    if errors:
        raise SystemExit(f"the bench page reported errors: {errors}")
    blank = [n for n in names if means[n] <= 0]
    if blank:
        raise SystemExit(f"{', '.join(blank)} drew nothing (every pixel black)")
    rows = rows_of(names, first, times, means)
    return {"size": list(size), "frames": frames, "warmup": warmup, "light": light,
            "asset": asset_name,
            "compiles": compiles,
            "rows": rows, "machine": {
                "cpu": cpu(), "cores": os.cpu_count(),
                "system": f"{platform.system()} {platform.release()}",
                "browser": f"Chromium {version}", "args": CHROMIUM_ARGS,
                "gl_renderer": gl[0], "gl_version": gl[1],
                "commit": subprocess.run(["git", "describe", "--always", "--dirty"],
                                         cwd=ROOT, capture_output=True, text=True).stdout.strip(),
                "load_average_at_start": load_start, "load_average_at_end": os.getloadavg()[0]},
            "seconds": time.perf_counter() - started}


def table(results: dict[str, Any]) -> list[str]:
    m = results["machine"]
    w, h = results["size"]
    asset = results.get("asset", "grid")
    what = ASSETS[asset] + (f", {results['light']} light" if asset == "grid" else "")
    lines = [f"{what}, {w}x{h}: median of "
             f"{results['frames']} frames per contender, interleaved after "
             f"{results['warmup']} untimed rounds",
             f"{m['browser']} ({' '.join(m['args'])}); {m['gl_renderer']}; {m['gl_version']}",
             f"{m['cpu']}, {m['cores']} cores, {m['system']}; load average "
             f"{m['load_average_at_start']:.2f} at the start, {m['load_average_at_end']:.2f} "
             f"at the end; tree {m['commit']}; {results['seconds']:.0f} s in all",
             "mean 8-bit level of a frame (the same scene drawn): " + ", ".join(
                 f"{r['label']} {r['mean_level']:.2f}" for r in results["rows"]), "",
             "| contender | first draw | first draw again | frame median | frame quartiles "
             "| shadergen / it (quartiles) |",
             "| --- | ---: | ---: | ---: | ---: | ---: |"]
    for r in results["rows"]:
        ratio = ("-" if r["name"] == OURS else
                 f"{r['ours_over_it']:.3f} ({r['ratio_q1']:.3f}-{r['ratio_q3']:.3f})")
        again = "-" if r["first_draw_again_ms"] is None else f"{r['first_draw_again_ms']:.1f} ms"
        lines.append(f"| {r['label']} | {r['first_draw_ms']:.1f} ms | {again} "
                     f"| {r['median_ms']:.2f} ms | {r['q1_ms']:.2f}-{r['q3_ms']:.2f} ms "
                     f"| {ratio} |")
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.gltf_three",
                                description=__doc__.splitlines()[0])
    p.add_argument("--size", default="512x512", help="canvas WxH (default 512x512)")
    p.add_argument("--frames", type=int, default=51, help="timed rounds (default 51)")
    p.add_argument("--warmup", type=int, default=5, help="untimed rounds first (default 5)")
    p.add_argument("--light", default="directional",
                   help="the grid's light (tests/gltf/scenes.py's GRID_LIGHTS; default "
                        "directional)")
    p.add_argument("--asset", choices=list(ASSETS), default="grid",
                   help="the scene: the sphere grid (default), the maps plane, the alpha "
                        "planes (tests/gltf/scenes.py)")
    p.add_argument("--compiles", type=int, default=3,
                   help="first draws per contender, each on a new context (default 3)")
    p.add_argument("--json", type=Path, help="write the results here too")
    args = p.parse_args(argv)
    try:
        w, h = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        p.error(f"--size takes WxH, not {args.size!r}")
    if args.frames < 1 or args.compiles < 1:
        p.error("--frames and --compiles must be at least 1")
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    results = measure((w, h), args.frames, args.warmup, args.light, args.compiles,
                      args.asset)
    print("\n".join(table(results)))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
