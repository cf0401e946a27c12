// stage.js: the output stage's formulas in float64 (shadergen/output/stages.py's
// references), for the one colour no pair draws: the background, which a frame clears to
// the stage's value of its linear colour (the page recomputes it when setExposure changes
// the exposure). The pairs run the stage's GLSL; this is its formula, as Output.apply is.

const stageMul = (m, v) => m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
const stageClamp01 = (v) => v.map((x) => Math.min(Math.max(x, 0), 1));
const stageTranspose = (m) => m[0].map((_, j) => m.map((row) => row[j]));

const ACES_INPUT = [[0.59719, 0.35458, 0.04823], [0.07600, 0.90834, 0.01566], [0.02840, 0.13383, 0.83777]];
const ACES_OUTPUT = [[1.60475, -0.53108, -0.07367], [-0.10208, 1.10813, -0.00605], [-0.00327, -0.07276, 1.07602]];
const AGX_SRGB_TO_2020 = [[0.6274, 0.3293, 0.0433], [0.0691, 0.9195, 0.0113], [0.0164, 0.0880, 0.8956]];
const AGX_2020_TO_SRGB = [[1.6605, -0.5876, -0.0728], [-0.1246, 1.1329, -0.0083], [-0.0182, -0.1006, 1.1187]];
// the inset and outset as three.js's GLSL writes their columns
const AGX_INSET = stageTranspose([[0.856627153315983, 0.137318972929847, 0.11189821299995],
  [0.0951212405381588, 0.761241990602591, 0.0767994186031903],
  [0.0482516061458583, 0.101439036467562, 0.811302368396859]]);
const AGX_OUTSET = stageTranspose([[1.1271005818144368, -0.1413297634984383, -0.14132976349843826],
  [-0.11060664309660323, 1.157823702216272, -0.11060664309660294],
  [-0.016493938717834573, -0.016493938717834257, 1.2519364065950405]]);
const AGX_MIN_EV = -12.47393, AGX_MAX_EV = 4.026069;

function toneNeutral(x) {
  let c = x.map((v) => Math.max(v, 0));
  const start = 0.8 - 0.04, desaturation = 0.15;
  const low = Math.min(...c);
  const offset = low < 0.08 ? low - 6.25 * low * low : 0.04;
  c = c.map((v) => v - offset);
  const peak = Math.max(...c);
  if (peak < start) return c;
  const d = 1 - start;
  const newPeak = 1 - (d * d) / (peak + d - start);
  const g = 1 - 1 / (desaturation * (peak - newPeak) + 1);
  return c.map((v) => v * (newPeak / peak) * (1 - g) + newPeak * g);
}

function toneAgx(x) {
  let c = stageMul(AGX_INSET, stageMul(AGX_SRGB_TO_2020, x));
  c = c.map((v) => Math.min(Math.max((Math.log2(Math.max(v, 1e-10)) - AGX_MIN_EV) / (AGX_MAX_EV - AGX_MIN_EV), 0), 1));
  c = c.map((v) => {
    const v2 = v * v, v4 = v2 * v2;
    return 15.5 * v4 * v2 - 40.14 * v4 * v + 31.96 * v4 - 6.868 * v2 * v + 0.4298 * v2 + 0.1191 * v - 0.00232;
  });
  c = stageMul(AGX_OUTSET, c).map((v) => Math.pow(Math.max(v, 0), 2.2));
  return stageClamp01(stageMul(AGX_2020_TO_SRGB, c));
}

/** Each tone map of the catalogue (shadergen.output.TONE_MAPS), exposed linear RGB to display-linear. */
export const STAGE_TONE_MAPS = {
  none: stageClamp01,
  reinhard: (x) => x.map((v) => Math.max(v, 0) / (1 + Math.max(v, 0))),
  aces: (x) => stageClamp01(x.map((v) => {
    const p = Math.max(v, 0);
    return (p * (2.51 * p + 0.03)) / (p * (2.43 * p + 0.59) + 0.14);
  })),
  aces_hill: (x) => {
    const v = stageMul(ACES_INPUT, x.map((c) => Math.max(c, 0)));
    const fit = v.map((c) => (c * (c + 0.0245786) - 0.000090537) / (c * (0.983729 * c + 0.4329510) + 0.238081));
    return stageClamp01(stageMul(ACES_OUTPUT, fit));
  },
  neutral: toneNeutral,
  agx: toneAgx,
};

const srgbExact = (v) => (v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055);

/** Each encoding of the catalogue (shadergen.output.ENCODINGS), display-linear to the values written. */
export const STAGE_ENCODINGS = {
  linear: (x) => x.slice(),
  srgb: (x) => stageClamp01(x).map(srgbExact),
  gamma22: (x) => stageClamp01(x).map((v) => Math.pow(v, 1 / 2.2)),
  srgb_sqrt: (x) => stageClamp01(stageClamp01(x).map((v) => {
    const s1 = Math.sqrt(v), s2 = Math.sqrt(s1), s3 = Math.sqrt(s2);
    return 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3;
  })),
};

/** What the stage `output` ({tone_map, encoding, exposure}) makes of the linear colour
 *  `rgb` ([r, g, b]), before any dither: Output.apply's value. */
export function stageValue(output, rgb) {
  const tone = STAGE_TONE_MAPS[output.tone_map], encode = STAGE_ENCODINGS[output.encoding];
  if (!tone || !encode) {
    throw new Error(`output stage ${JSON.stringify(output)}: this runtime knows the tone maps ${Object.keys(STAGE_TONE_MAPS).join(", ")} and the encodings ${Object.keys(STAGE_ENCODINGS).join(", ")}`);
  }
  const exposed = Array.from(rgb, (v) => Math.min(v * output.exposure, 3.4e38));
  return encode(tone(exposed));
}
