"""The three.js figure (docs/three.png): tests/web/three_materials.html in headless Chromium
twice, side by side: left, every object a shadergen pair through the three.js bridge;
right, the Blinn-Phong objects three.js's own MeshPhongMaterial and the toon ones its
MeshToonMaterial (the Oren-Nayar + Cook-Torrance column stays shadergen's). Prints, for
each pair of spheres, three's centre pixel over shadergen's (docs/web.md quotes them):

    .venv/bin/python scripts/three_figure.py docs/three.png
"""

from __future__ import annotations

import base64
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from shadergen.cli import main  # noqa: E402
from shadergen.web import runtime_files  # noqa: E402
from tests.web.conftest import CHROMIUM_ARGS, chromium_path  # noqa: E402
from tests.web.serve import NODE_MODULES, serve  # noqa: E402

WEB = ROOT / "tests" / "web"
SIZE = (400, 300)
CAPTIONS = ("shadergen pairs in three.js (threeMaterial)",
            "three.js: MeshPhongMaterial | (shadergen) | MeshToonMaterial")
SPHERES = {0: "Lambert + Blinn-Phong / MeshPhongMaterial", 2: "toon / MeshToonMaterial"}


def site(folder: Path) -> None:
    shutil.copy(WEB / "three_materials.html", folder / "index.html")
    shutil.copytree(NODE_MODULES / "three" / "build", folder / "three")
    (folder / "shadergen").mkdir()
    for name, content in runtime_files().items():
        (folder / "shadergen" / name).write_bytes(content)
    scene = WEB / "scenes" / "three_materials.toml"
    assert main(["web", str(scene), "-o", str(folder / "page")]) == 0


def drawn(page, url: str, **query: str) -> tuple[np.ndarray, list[list[int]]]:
    """The canvas as uint8 RGB (first row at the top) and each object's centre pixel."""
    page.goto(url + "index.html?" + "&".join(f"{k}={v}" for k, v in
                                             {"size": f"{SIZE[0]}x{SIZE[1]}", **query}.items()))
    failed = page.evaluate("() => shadergenPage.ready.then(() => null, (e) => String(e && e.message || e))")
    assert failed is None, failed
    r = page.evaluate("() => shadergenPage.readPixels()")
    rgba = np.frombuffer(base64.b64decode(r["rgba"]), dtype=np.uint8)
    image = rgba.reshape(r["height"], r["width"], 4)[::-1, :, :3].copy()
    return image, page.evaluate("() => shadergenPage.centres()")


def figure(out: Path) -> None:
    from PIL import Image, ImageDraw
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        folder = Path(tmp)
        site(folder)
        browser = p.chromium.launch(executable_path=chromium_path(), args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": SIZE[0], "height": SIZE[1]},
                                    device_scale_factor=1)
            with serve(folder) as url:
                ours, centres = drawn(page, url)
                theirs, _ = drawn(page, url, own="1")
        finally:
            browser.close()
    for i, what in SPHERES.items():
        x, y = centres[i]
        a, b = ours[y, x].astype(float), theirs[y, x].astype(float)
        ratio = " ".join(f"{t / s:.3f}" for s, t in zip(a, b))
        print(f"{what}: centre pixel ({x}, {y}) shadergen {a.astype(int).tolist()}, "
              f"three.js {b.astype(int).tolist()}, three / shadergen (r g b) {ratio}")
    caption = 22
    sheet = Image.new("RGB", (2 * SIZE[0] + 8, SIZE[1] + caption), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (image, text) in enumerate(zip((ours, theirs), CAPTIONS)):
        left = k * (SIZE[0] + 8)
        sheet.paste(Image.fromarray(image), (left, caption))
        draw.text((left + 6, 5), text, fill=(0, 0, 0))
    sheet.save(out, optimize=True)
    print(f"wrote {out}")


if __name__ == "__main__":
    figure(Path(sys.argv[1] if len(sys.argv) > 1 else "three.png"))
