// values.js: a material's values as its pair's manifest reads them. Two shapes are taken,
// per term:
//   * flat, the names of a scene file's [objects.material] and of `--param`:
//     {ka, kd, ks, sigma2, ns} (a term may be named, as a scene file does: diffuse:
//     "oren_nayar", and must then be the pair's);
//   * nested, as `shadergen web` writes scene.json: {kd, diffuse: {model, params: {sigma2}}}.
// A value missing is refused with the shape this pair takes, in its manifest's names.

import { shown, need } from "./checks.js";
import { derivedValue } from "./expressions.js";
import { PARAM_TRANSFORMS } from "./kinds.js";
import { uniformValue } from "./programs.js";

const TYPE_SHOWN = { float: "number", vec2: "[x, y]", vec3: "[r, g, b]", vec4: "[r, g, b, a]" };

/** The material values a pair takes, flat, as text for an error or a page: "{ka: [r, g, b]
 *  (ambient colour Ka (linear RGB)), kd: ..., ns: number (blinn_phong: shininess exponent)}". */
export function materialShape(manifest) {
  const fields = new Map();
  for (const u of manifest?.uniforms || []) {
    const f = u.feed;
    if (f?.source !== "material") continue;
    const whose = f.model ? `${f.model}: ` : "";
    if (f.how === "derived") {
      for (const input of f.inputs || []) {
        if (!fields.has(input)) fields.set(input, `number (${whose}${input}${f.units?.[input] ? `, ${f.units[input]}` : ""})`);
      }
    } else if (f.how === "texture") fields.set(f.field, "a Texture (" + u.meaning + ")");
    else if (!fields.has(f.field)) fields.set(f.field, `${TYPE_SHOWN[u.type] || u.type} (${whose}${u.meaning})`);
  }
  return `{${[...fields].map(([name, what]) => `${name}: ${what}`).join(", ")}}`;
}

/** The names of an object's keys, for an error: "{kd, shininess}". */
function keysShown(values) {
  return `{${Object.keys(values).join(", ")}}`;
}

function missingValue(manifest, values, uniform, what) {
  const how = " (flat, as a scene file's [objects.material] and --param name them), the material has ";
  return new Error(`${uniform}: ${what}; pair ${manifest.name} takes ${materialShape(manifest)}` + how + keysShown(values));
}

/** Where a term's parameters are read: `values[term].params` (nested), the term's own
 *  table `values[term + "_params"]` (a scene file's specular_params = { ns = 64 }), or
 *  `values` (flat). */
function termParams(manifest, values, u) {
  const f = u.feed, term = values[f.term], table = values[`${f.term}_params`];
  if (table !== undefined) {
    if (table === null || typeof table !== "object" || Array.isArray(table)) {
      throw new Error(`${u.name}: the material's ${f.term}_params is ${shown(table)}, not a table of the ${f.model} term's values ({${f.field}: ...})`);
    }
    if (Object.hasOwn(table, f.field) && Object.hasOwn(values, f.field)) {
      throw new Error(`${u.name}: the material gives ${f.field} twice, as ${f.field} and in ${f.term}_params; give it once`);
    }
    if (Object.hasOwn(table, f.field) || (f.inputs || []).some((i) => Object.hasOwn(table, i))) return table;
  }
  if (term === undefined || term === null || typeof term === "string") {
    if (typeof term === "string" && term !== f.model) {
      throw new Error(`${u.name}: the material's ${f.term} is ${term}, the pair's is ${f.model}`);
    }
    return values;
  }
  if (typeof term !== "object") {
    throw new Error(`${u.name}: the material's ${f.term} is ${shown(term)}, not "${f.model}" or {model: "${f.model}", params}`);
  }
  if (term.model !== f.model) throw new Error(`${u.name}: the material's ${f.term} is ${term.model}, the pair's is ${f.model}`);
  return need(term.params, `${u.name}: the material's ${f.term}.params`);
}

/** The value of one `material` uniform `u` (a manifest uniform, feed.source "material",
 *  not a texture) from the material's values, in either shape, checked. */
export function materialValue(manifest, values, u) {
  const f = u.feed;
  const plain = Object.hasOwn(PARAM_TRANSFORMS, f.how) && PARAM_TRANSFORMS[f.how] === "";
  if (!plain && f.how !== "derived") {
    throw new Error(`${u.name}: a material feed with how = ${f.how} is not one this runtime knows`);
  }
  const params = f.term ? termParams(manifest, values, u) : values;
  const where = params === values ? "the material" : `the material's ${f.term}.params`;
  if (f.how === "derived") {
    const absent = (f.inputs || []).filter((i) => params[i] === undefined);
    if (absent.length) throw missingValue(manifest, values, u.name, `${where} has no ${absent.join(", ")}`);
    return derivedValue(f, params);
  }
  if (params[f.field] === undefined) throw missingValue(manifest, values, u.name, `${where} has no ${f.field}`);
  const what = f.term ? `${u.name}: ${f.model}.${f.field}` : `${u.name}: material.${f.field}`;
  return uniformValue(params[f.field], u.type, what);
}
