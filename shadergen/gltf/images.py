"""Images decoded with Pillow to (h, w, 4) uint8 RGBA, from a bufferView, a data URI or
a file beside the .gltf. The size is checked from the header before the pixels are
decoded, so a 100,000 x 100,000 PNG of a few kB is refused, not unpacked."""

from __future__ import annotations

import io
import warnings

import numpy as np
from PIL import Image

from ..errors import escape_controls
from .checks import GltfError, integer, item
from .read import Document

#: the most pixels decoded from one image (8k x 8k, 256 MB as RGBA)
MAX_PIXELS = 8192 * 8192


def read_image(doc: Document, i: int, where: str) -> np.ndarray:
    """Image ``i``'s pixels, read-only (``doc`` keeps them: one decode per image)."""
    if i in doc.images:
        return doc.images[i]
    _, image = item(doc.gltf.images, i, where, "images")
    at = f"image {i}"
    if image.bufferView is not None:
        data = doc.buffer_view(integer(image.bufferView, f"{at}.bufferView"),
                               f"{at}.bufferView")
    elif image.uri is not None:
        data = doc.uri_bytes(image.uri, at)
    else:
        raise GltfError(f"{at} has neither a uri nor a bufferView")
    doc.images[i] = decode(data, at)
    return doc.images[i]


def decode(data: bytes | memoryview, at: str) -> np.ndarray:
    too_large = f"{at} has more than {MAX_PIXELS} pixels"
    try:
        with warnings.catch_warnings():
            # Pillow warns past 89 M pixels and refuses past 179 M; our own limit is lower
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as img:
                width, height = img.size
                if width * height > MAX_PIXELS:
                    raise GltfError(f"{too_large} ({width} x {height})")
                pixels = np.asarray(img.convert("RGBA"), dtype=np.uint8).copy()
    except GltfError:
        raise
    except Image.DecompressionBombError:
        raise GltfError(too_large) from None
    except Exception as exc:  # noqa: BLE001 - Pillow raises many kinds on a bad image
        detail = escape_controls(str(exc))[:100]
        raise GltfError(f"{at} does not decode as an image ({type(exc).__name__}: "
                        f"{detail})") from None
    pixels.setflags(write=False)
    return pixels
