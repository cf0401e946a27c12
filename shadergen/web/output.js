// output.js: the output stage at run time (docs/output.md). A pair for the screen may
// end in exposure, a tone map and an encoding; its exposure is the uniform uExposure
// (feed source "output"), so a page changes it with no new program.

import { shown } from "./checks.js";
import { stageValue } from "./stage.js";

/** The largest exposure taken (shadergen.output.MAX_EXPOSURE). */
export const MAX_EXPOSURE = 65536;

function checkedExposure(value, what) {
  if (typeof value !== "number" || !(value > 0 && value <= MAX_EXPOSURE)) {
    throw new Error(`${what} is ${shown(value)}, not a number above 0 and at most ${MAX_EXPOSURE} (a linear scale, 1: as shaded)`);
  }
  return value;
}

/** The value of an output feed of `material` (its exposure, 1 until set). */
export function outputValue(material, feed) {
  if (feed.field !== "exposure") throw new Error(`output feed ${JSON.stringify(feed)} is not one this runtime knows`);
  return new Float32Array([checkedExposure(material.exposure ?? 1, "the material's exposure")]);
}

/** Set the exposure of every object of `scene` (a Scene of scenes.js), drawn from its
 *  next draw(); the background, which no pair draws, becomes the stage's value of its
 *  linear colour at that exposure (stage.js, the formulas of Output.apply). */
export function setExposure(scene, value) {
  scene.exposure = checkedExposure(value, "setExposure(value)");
  for (const obj of scene.objects) obj.material.exposure = scene.exposure;
  if (scene.output && scene.linearBackground) {
    scene.background = stageValue({ ...scene.output, exposure: scene.exposure }, scene.linearBackground);
  }
}

/** The page's output stage: {tone_map, encoding, exposure}, or null (linear output). */
export function outputOf(data) {
  return data?.scene?.output ?? null;
}
