// lights.js: one frame's light values, moved into camera space once per (kind, field)
// and handed to every Material of the frame.

import { shown, finiteNumbers, need, sabotageSet } from "./checks.js";
import { identity4, transformPoint, transformDirection, transformVector } from "./matrices.js";
import { derivedValue } from "./expressions.js";
import { PARAM_TRANSFORMS } from "./kinds.js";
import { flat, uniformValue } from "./programs.js";

/** One frame's light values in camera space, computed once per (kind, field). */
export class LightFrame {
  constructor(lights, matV, options = {}) {
    if (!Array.isArray(lights)) throw new Error(`LightFrame: lights is ${shown(lights)}, not an array of {kind, params}`);
    for (const [i, l] of lights.entries()) {
      if (typeof l !== "object" || l === null || typeof l.kind !== "string" || typeof l.params !== "object" || l.params === null) {
        throw new Error(`LightFrame: lights[${i}] is ${shown(l)}, not {kind, params}`);
      }
    }
    finiteNumbers(matV, 16, "LightFrame: matV (a column-major 4x4)");
    this.lights = lights;
    // debugSabotage "scene_space_lights": lights left in scene space (tests only)
    this.matV = sabotageSet(options).has("scene_space_lights") ? identity4() : matV;
    this._cache = new Map();
    this._checked = new Set();
  }

  /** Refuse lights of a kind the pair does not have (they would be left out unseen). */
  check(manifest) {
    if (this._checked.has(manifest)) return;
    const have = manifest.lights || {};
    for (const kind of new Set(this.lights.map((l) => l.kind))) {
      if (!have[kind]) {
        const count = this.lights.filter((l) => l.kind === kind).length;
        const its = Object.entries(have).map(([k, n]) => `${n} ${k}`).join(", ") || "none";
        throw new Error(`pair ${manifest.name} has no ${kind} light; the frame has ${count} (the pair's lights: ${its})`);
      }
    }
    this._checked.add(manifest);
  }

  value(u) {
    const f = u.feed;
    const key = `${f.kind}\u0000${f.field}\u0000${f.how}`;
    let out = this._cache.get(key);
    if (out) return out;
    const lights = this.lights.filter((l) => l.kind === f.kind);
    const count = u.array_length || 1;
    if (lights.length !== count) throw new Error(`${u.name}: the pair has ${count} ${f.kind} light(s), the scene ${lights.length}`);
    out = flat(lights.map((l, i) => {
      if (f.how === "derived") return derivedValue(f, l.params);
      const move = Object.hasOwn(PARAM_TRANSFORMS, f.how) ? PARAM_TRANSFORMS[f.how] : undefined;
      if (move === undefined) throw new Error(`${u.name}: a light feed with how = ${f.how} is not one this runtime knows`);
      const what = `${u.name}: ${f.kind}.${f.field}${count > 1 ? ` (${f.kind} light ${i})` : ""}`;
      const v = uniformValue(need(l.params[f.field], what), u.type, what);
      if (move === "point") return transformPoint(this.matV, v);
      if (move === "direction") {
        if (!(Math.hypot(...v) > 0)) throw new Error(`${what} is ${shown(v)}: a direction of length 0 points nowhere`);
        return transformDirection(this.matV, v);
      }
      if (move === "vector") return transformVector(this.matV, v);
      return v;
    }), u, count);
    this._cache.set(key, out);
    return out;
  }
}
