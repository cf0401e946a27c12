"""The output stage's modules as data: each tone map and each encoding declares its
GLSL function (in ``<stem>.glsl`` beside this file), its float64 reference and its
stiff inputs (where a float32 evaluation is hardest: a knee, a branch, the far range).

A tone map takes exposed linear RGB (any value >= 0) to display-referred linear RGB
in [0, 1]; an encoding takes that to the values written to an 8-bit target. The
references are the published formulas in float64 (numpy), never a copy of the GLSL's
guards: the measured error is the GLSL form's against the formula.
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import numpy as np

HERE = Path(__file__).resolve().parent


class StageModule:
    """One tone map or one encoding."""

    name: ClassVar[str]  # what users write: "aces"
    title: ClassVar[str]  # what people read
    summary: ClassVar[str] = ""
    #: the GLSL function of ``<stem>.glsl`` (vec3 -> vec3); "" for the identity
    function: ClassVar[str] = ""
    stem: ClassVar[str] = ""
    #: inputs (per channel) where the GLSL form is hardest, with why
    stiff: ClassVar[tuple[tuple[float, str], ...]] = ()

    @classmethod
    def path(cls) -> Path | None:
        return HERE / f"{cls.stem}.glsl" if cls.function else None

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        raise NotImplementedError


# -- tone maps ---------------------------------------------------------------------------


class ToneMap(StageModule):
    pass


class Clamp(ToneMap):
    name, title, function, stem = "none", "none (clamp)", "toneMapClamp", "tonemap_none"
    summary = "clamp(x, 0, 1): what an 8-bit target does anyway; highlights clip at 1"
    stiff = ((1.0, "the clip"),)

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        return np.clip(x, 0.0, 1.0)


class Reinhard(ToneMap):
    name, title, function, stem = "reinhard", "Reinhard", "toneMapReinhard", "tonemap_reinhard"
    summary = "x / (1 + x) per channel (Reinhard et al. 2002): never reaches 1"
    stiff = ((1e-6, "near 0: x"), (1e4, "far: 1 - 1/x"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        x = np.maximum(x, 0.0)
        return x / (1.0 + x)


class AcesNarkowicz(ToneMap):
    name, title, function, stem = "aces", "ACES filmic (Narkowicz 2015)", "toneMapAces", \
        "tonemap_aces"
    summary = "saturate(x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14)): a fit of the RRT + ODT"
    stiff = ((7.24, "where the curve reaches 1"), (64.0, "the fp16 guard"),
             (1e-4, "near 0: 0.21 x"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        x = np.maximum(x, 0.0)
        return np.clip(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0)


#: Hill's matrices, rows as his HLSL writes them (mul(M, colour))
ACES_INPUT = np.array([[0.59719, 0.35458, 0.04823], [0.07600, 0.90834, 0.01566],
                       [0.02840, 0.13383, 0.83777]])
ACES_OUTPUT = np.array([[1.60475, -0.53108, -0.07367], [-0.10208, 1.10813, -0.00605],
                        [-0.00327, -0.07276, 1.07602]])


class AcesHill(ToneMap):
    name, title, function, stem = "aces_hill", "ACES filmic (Hill's RRT + ODT fit)", \
        "toneMapAcesHill", "tonemap_aces_hill"
    summary = "Stephen Hill's fitted RRT + ODT between his input and output matrices"
    stiff = ((0.0, "the fit's f(0) < 0 (clamped)"), (1e-3, "b / v, e / v large"),
             (300.0, "v^2 past fp16's largest"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        v = np.maximum(x, 0.0) @ ACES_INPUT.T
        fit = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081)
        return np.clip(fit @ ACES_OUTPUT.T, 0.0, 1.0)


class Neutral(ToneMap):
    name, title, function, stem = "neutral", "Khronos PBR Neutral", "toneMapNeutral", \
        "tonemap_neutral"
    summary = "the colour kept up to 0.76, then its peak compressed towards 1, desaturated"
    stiff = ((0.08, "the offset's branch"), (0.76 + 0.04, "compression starts"),
             (1e4, "far: 1 - d^2 / peak"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        c = np.maximum(np.asarray(x, dtype=np.float64), 0.0)
        start, desaturation = 0.8 - 0.04, 0.15
        low = c.min(axis=-1, keepdims=True)
        offset = np.where(low < 0.08, low - 6.25 * low * low, 0.04)
        c = c - offset
        peak = c.max(axis=-1, keepdims=True)
        d = 1.0 - start
        new_peak = 1.0 - d * d / (peak + d - start)
        with np.errstate(divide="ignore", invalid="ignore"):
            scaled = c * (new_peak / peak)
        g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0)
        mixed = scaled * (1.0 - g) + new_peak * g
        return np.where(peak < start, c, mixed)


#: three.js r160's matrices as rows (the first two as three.js comments them; the inset
#: and outset as its GLSL's columns, hence .T)
AGX_SRGB_TO_2020 = np.array([[0.6274, 0.3293, 0.0433], [0.0691, 0.9195, 0.0113],
                             [0.0164, 0.0880, 0.8956]])
AGX_2020_TO_SRGB = np.array([[1.6605, -0.5876, -0.0728], [-0.1246, 1.1329, -0.0083],
                             [-0.0182, -0.1006, 1.1187]])
AGX_INSET = np.array([[0.856627153315983, 0.137318972929847, 0.11189821299995],
                      [0.0951212405381588, 0.761241990602591, 0.0767994186031903],
                      [0.0482516061458583, 0.101439036467562, 0.811302368396859]]).T
AGX_OUTSET = np.array([[1.1271005818144368, -0.1413297634984383, -0.14132976349843826],
                       [-0.11060664309660323, 1.157823702216272, -0.11060664309660294],
                       [-0.016493938717834573, -0.016493938717834257,
                        1.2519364065950405]]).T
AGX_MIN_EV, AGX_MAX_EV = -12.47393, 4.026069


class Agx(ToneMap):
    name, title, function, stem = "agx", "AgX (three.js r160)", "toneMapAgx", "tonemap_agx"
    summary = "log2 over 16.5 EV about 0.18, a sigmoid, back to linear in rec. 2020"
    stiff = ((1.8e-4, "the log's lower end"), (0.18, "middle grey"),
             (16.3, "the log's upper end"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        c = np.asarray(x, dtype=np.float64) @ AGX_SRGB_TO_2020.T @ AGX_INSET.T
        c = np.clip((np.log2(np.maximum(c, 1e-10)) - AGX_MIN_EV) / (AGX_MAX_EV - AGX_MIN_EV),
                    0.0, 1.0)
        x2 = c * c
        x4 = x2 * x2
        c = (15.5 * x4 * x2 - 40.14 * x4 * c + 31.96 * x4 - 6.868 * x2 * c + 0.4298 * x2
             + 0.1191 * c - 0.00232)
        c = np.power(np.maximum(c @ AGX_OUTSET.T, 0.0), 2.2)
        return np.clip(c @ AGX_2020_TO_SRGB.T, 0.0, 1.0)


# -- encodings ---------------------------------------------------------------------------


class Encoding(StageModule):
    pass


def srgb_exact(x: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1's encoding, float64, of values in [0, 1]."""
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)


class Linear(Encoding):
    name, title = "linear", "linear (no encoding)"
    summary = "the values as they are: for a target that encodes on write (GL_SRGB8_ALPHA8)"

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        return np.asarray(x, dtype=np.float64)


class Srgb(Encoding):
    name, title, function, stem = "srgb", "sRGB (exact, IEC 61966-2-1)", "encodeSrgb", \
        "encode_srgb"
    summary = "12.92 x up to 0.0031308, 1.055 x^(1/2.4) - 0.055 above"
    stiff = ((0.0031308, "the knee"), (1e-5, "the linear part"), (1.0, "white"))
    reference = staticmethod(srgb_exact)


class Gamma22(Encoding):
    name, title, function, stem = "gamma22", "pow(x, 1/2.2)", "encodeGamma22", "encode_gamma22"
    summary = "a pure power: one pow, too bright in the darks"
    stiff = ((1e-3, "the darks, where it departs from sRGB most"),)

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        return np.power(np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0), 1.0 / 2.2)


class SrgbSqrt(Encoding):
    name, title, function, stem = "srgb_sqrt", "sqrt-based (Taylor 2012)", "encodeSrgbSqrt", \
        "encode_srgb_sqrt"
    summary = "0.585 sqrt(x) + 0.783 x^(1/4) - 0.368 x^(1/8): three sqrt, no pow"
    stiff = ((1e-4, "the darks"), (1.0, "white"))

    @staticmethod
    def reference(x: np.ndarray) -> np.ndarray:
        s1 = np.sqrt(np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0))
        s2 = np.sqrt(s1)
        s3 = np.sqrt(s2)
        return np.clip(0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, 0.0, 1.0)


# -- dithering ---------------------------------------------------------------------------


class Dither(StageModule):
    """After the encoding, before the 8-bit write: an offset per pixel. Its reference
    takes the pixels' window coordinates (gl_FragCoord.xy, n x 2) as well."""

    @staticmethod
    def reference(x: np.ndarray, xy: np.ndarray | None = None) -> np.ndarray:
        raise NotImplementedError


class NoDither(Dither):
    name, title = "none", "none"
    summary = "the encoded values as they are: the target rounds each to its nearest level"

    @staticmethod
    def reference(x: np.ndarray, xy: np.ndarray | None = None) -> np.ndarray:
        return np.asarray(x, dtype=np.float64)


def bayer_matrix(size: int = 8) -> np.ndarray:
    """Bayer's ordered-dither matrix (size a power of 2), integers 0 to size^2 - 1, by its
    recursion M_2n = [[4 M_n, 4 M_n + 2], [4 M_n + 3, 4 M_n + 1]] (rows are y)."""
    m = np.zeros((1, 1), dtype=np.int64)
    while len(m) < size:
        m = np.block([[4 * m, 4 * m + 2], [4 * m + 3, 4 * m + 1]])
    return m


class Bayer(Dither):
    name, title, function, stem = "bayer", "ordered dithering (Bayer 8 x 8)", "ditherBayer", \
        "dither_bayer"
    summary = "+-1/2 level from an 8 x 8 Bayer matrix: the levels average to the value per tile"
    stiff = ((0.0, "black stays 0"), (1.0, "white stays 1"), (0.5 / 255.0, "half a level"))

    @staticmethod
    def reference(x: np.ndarray, xy: np.ndarray | None = None) -> np.ndarray:
        """x (n, 3) plus (M[y % 8, x % 8] / 64 + 1/128 - 1/2) / 255 at each pixel's
        window coordinates xy (n, 2; pixel centres at +0.5)."""
        x = np.asarray(x, dtype=np.float64)
        if xy is None:
            raise ValueError("the dither's reference needs the pixels' coordinates")
        ij = np.floor(np.asarray(xy, dtype=np.float64)).astype(np.int64) % 8
        b = bayer_matrix(8)[ij[:, 1], ij[:, 0]] / 64.0
        return x + ((b + 1.0 / 128.0 - 0.5) / 255.0)[:, None]


TONE_MAPS: dict[str, type[ToneMap]] = {
    m.name: m for m in (Clamp, Reinhard, AcesNarkowicz, AcesHill, Neutral, Agx)}
ENCODINGS: dict[str, type[Encoding]] = {m.name: m for m in (Linear, Srgb, Gamma22, SrgbSqrt)}
DITHERS: dict[str, type[Dither]] = {m.name: m for m in (NoDither, Bayer)}
