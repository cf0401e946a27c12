"""GPU objects shared by the materials of one context: programs and textures.

A program is compiled once per composer key (material structure × light
counts × target): changing a parameter value or moving a light never
recompiles, it only writes uniforms. :attr:`Resources.compilations` counts the
programs actually built, so tests and the viewer can show it.
"""

from __future__ import annotations

from pathlib import Path

import moderngl
import numpy as np

from ..compose import ShaderPair
from ..maps import Sampling

GL_SRGB8_ALPHA8 = 0x8C43  # sampling decodes sRGB to linear, as Kd is linear RGB
DEFAULT_SAMPLING = Sampling()
#: maps.MIN_FILTERS' and MAG_FILTERS' names as GL's
GL_FILTERS = {"nearest": moderngl.NEAREST, "linear": moderngl.LINEAR,
              "nearest_mipmap_nearest": moderngl.NEAREST_MIPMAP_NEAREST,
              "linear_mipmap_nearest": moderngl.LINEAR_MIPMAP_NEAREST,
              "nearest_mipmap_linear": moderngl.NEAREST_MIPMAP_LINEAR,
              "linear_mipmap_linear": moderngl.LINEAR_MIPMAP_LINEAR}


class Resources:
    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self._programs: dict[str, moderngl.Program] = {}
        self._textures: dict[tuple[Path, bool, Sampling], moderngl.Texture] = {}
        self._images: dict[Path, np.ndarray] = {}  # held images by the path they stand at
        self.compilations = 0

    def program(self, pair: ShaderPair) -> moderngl.Program:
        """The linked program of ``pair``, compiled on the first request for its key."""
        prog = self._programs.get(pair.key)
        if prog is None:
            prog = self.ctx.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
            self.compilations += 1
            self._programs[pair.key] = prog
        return prog

    @property
    def program_count(self) -> int:
        return len(self._programs)

    def add_image(self, path: str | Path, rgba: np.ndarray) -> None:
        """Hold an image (RGBA8 (h, w, 4), row 0 at the top) for :meth:`texture` to give
        at ``path`` instead of reading a file there (a glTF file's images)."""
        self._images[Path(path).resolve()] = rgba

    def texture(self, path: str | Path, srgb: bool = True,
                sampling: Sampling = DEFAULT_SAMPLING) -> moderngl.Texture:
        """An image file as a texture with mipmaps, loaded once per path and colour space:
        ``srgb``, decoded to linear by the sampler (a colour: Kd, emission); else its
        bytes as they are (data: a normal or metallic-roughness map); filtered and wrapped
        as ``sampling`` says (a mirrored repeat is drawn as a repeat: moderngl has no
        mirrored wrap).

        Rows are flipped so that texcoord (0, 0) is the image's bottom-left corner,
        the OpenGL convention that OBJ and glTF loaders (trimesh) follow."""
        key = Path(path).resolve()
        tex = self._textures.get((key, srgb, sampling))
        if tex is None:
            from .loading import texture_rgba

            # the header's checks first, as the CLI's scene check: a missing file, a
            # folder, an unreadable image, one past Pillow's decoding budget or of 32-bit
            # pixels is one line, not a trace
            held = self._images.get(key)
            rgba = (held if held is not None else texture_rgba(key, path))[::-1]
            tex = self.upload(rgba, srgb)
            if sampling.mipmaps:
                tex.build_mipmaps()
            tex.filter = (GL_FILTERS[sampling.min_filter], GL_FILTERS[sampling.mag_filter])
            tex.repeat_x = sampling.wrap_s != "clamp_to_edge"
            tex.repeat_y = sampling.wrap_t != "clamp_to_edge"
            self._textures[(key, srgb, sampling)] = tex
        return tex

    def upload(self, rgba: np.ndarray, srgb: bool) -> moderngl.Texture:
        """RGBA8 rows (row 0 at the bottom) as a texture: SRGB8_ALPHA8 for a colour; a data
        map's bytes over 255 as 32-bit floats, which llvmpipe filters in float (its
        RGBA8 bilinear filter weighs with 8 bits, which moved a smooth metal's highlights
        under a normal map by up to 59 levels against Chromium's; tests/web/
        test_gltf_three_maps.py)."""
        size = (rgba.shape[1], rgba.shape[0])
        if srgb:
            return self.ctx.texture(size, 4, np.ascontiguousarray(rgba).tobytes(),
                                    internal_format=GL_SRGB8_ALPHA8)
        data = np.ascontiguousarray(rgba, dtype=np.float32) / np.float32(255.0)
        return self.ctx.texture(size, 4, data.tobytes(), dtype="f4")

    def release(self) -> None:
        for prog in self._programs.values():
            prog.release()
        for tex in self._textures.values():
            tex.release()
        self._programs.clear()
        self._textures.clear()
