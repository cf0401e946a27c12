// three.js: a bridge to three.js. A pair becomes a THREE.RawShaderMaterial whose uniforms
// are bound from its manifest on each draw: matP, matVM and matN from three's camera and
// object (camera space, as every pair lights), the material's values, and the lights of
// the three.js scene being drawn, moved into camera space by a LightFrame. Nothing is
// compiled or allocated per frame but the uniforms' values. three.js is never imported:
// the caller passes its own THREE. Given a function or a set of pairs instead of one, the
// material takes the pair for the scene's light counts on the first draw and on any draw
// after they change, and three.js builds that pair's program (material.needsUpdate), as
// it does for its own materials when a scene's lights change.
//
// three.js lights in the pair's conventions (docs/web.md, "three.js"):
//   * colour: light.color * light.intensity (linear: three keeps Color in linear sRGB),
//     times options.intensityScale (default 1);
//   * AmbientLight -> ambient; DirectionalLight -> directional, direction = position -
//     target (towards the light);
//   * PointLight -> positional (distance 0) or positional_windowed (range = distance):
//     three's 1 / d^decay * saturate(1 - (d / distance)^4)^2, with decay 2 (others are
//     refused: every pair's point light falls as 1 / d^2);
//   * SpotLight -> spot or spot_windowed: direction = target - position, angle_max =
//     angle, angle_min = angle * (1 - penumbra) (degrees; three's smoothstep between
//     their cosines is the pair's cone).

import { shown } from "./checks.js";
import { normalMatrix } from "./matrices.js";
import { LightFrame } from "./lights.js";
import { MANIFEST_VERSION, flat } from "./programs.js";
import { materialValue } from "./values.js";

/** A pair's mesh streams (manifest attributes' `mesh`) by three.js's attribute names. */
const THREE_ATTRIBUTES = Object.freeze({
  positions: "position", normals: "normal", texcoords: "uv", texcoords1: "uv1", colors: "color",
  tangents: "tangent",
});
const ITEM_SIZE = { float: 1, vec2: 2, vec3: 3, vec4: 4 };

function lightColor(light, scale) {
  const k = light.intensity * scale;
  return [light.color.r * k, light.color.g * k, light.color.b * k];
}

function worldPosition(object) {
  const e = object.matrixWorld.elements;
  return [e[12], e[13], e[14]];
}

function threeLight(light, scale) {
  const what = `${light.type} ${JSON.stringify(light.name || "")}`;
  if (!(typeof light.intensity === "number" && Number.isFinite(light.intensity) && light.intensity >= 0)) {
    throw new Error(`${what}: intensity is ${shown(light.intensity)}, not a finite number >= 0`);
  }
  const color = lightColor(light, scale);
  if (light.isAmbientLight) return { kind: "ambient", params: { color } };
  const position = worldPosition(light);
  const towards = (a, b) => [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  if (light.isDirectionalLight) {
    return { kind: "directional", params: { direction: towards(worldPosition(light.target), position), color } };
  }
  if (!light.isPointLight && !light.isSpotLight) {
    throw new Error(`${what}: a ${light.type} is not a light shadergen's pairs have (AmbientLight, DirectionalLight, PointLight, SpotLight)`);
  }
  if (light.decay !== 2) {
    throw new Error(`${what}: decay is ${shown(light.decay)}; a pair's point and spot lights fall as 1 / d^2 (decay 2)`);
  }
  if (!(Number.isFinite(light.distance) && light.distance >= 0)) {
    throw new Error(`${what}: distance is ${shown(light.distance)}, not a finite number >= 0 (0: no range)`);
  }
  const range = light.distance > 0 ? { range: light.distance } : {};
  const windowed = light.distance > 0 ? "_windowed" : "";
  if (light.isPointLight) return { kind: `positional${windowed}`, params: { position, color, ...range } };
  const degrees = 180 / Math.PI;
  return { kind: `spot${windowed}`, params: {
    position, direction: towards(position, worldPosition(light.target)), color, ...range,
    angle_min: light.angle * (1 - light.penumbra) * degrees, angle_max: light.angle * degrees,
  } };
}

/** The visible lights of a three.js scene as the pair's lights, in scene (world) space:
 *  [{kind, params}], in the order three.js traverses them (docs/web.md, "three.js"). */
export function threeLights(scene, options = {}) {
  if (typeof scene?.traverseVisible !== "function") {
    throw new Error(`threeLights: scene is ${shown(scene)}, not a THREE.Scene (an Object3D)`);
  }
  const scale = options.intensityScale ?? 1;
  if (!(typeof scale === "number" && Number.isFinite(scale) && scale >= 0)) {
    throw new Error(`threeLights: options.intensityScale is ${shown(scale)}, not a finite number >= 0`);
  }
  const lights = [];
  scene.traverseVisible((object) => { if (object.isLight) lights.push(threeLight(object, scale)); });
  return lights;
}

/** `geometry` with each attribute the pair reads (aPosition, aNormal, ...) as an alias
 *  of three's own (position, normal, uv, color, tangent), sharing its buffer. */
export function threeGeometry(pair, geometry) {
  if (typeof geometry?.getAttribute !== "function") {
    throw new Error(`threeGeometry: geometry is ${shown(geometry)}, not a THREE.BufferGeometry`);
  }
  for (const a of checkedPair(pair).manifest.attributes) {
    if (geometry.getAttribute(a.name)) continue;
    const name = THREE_ATTRIBUTES[a.mesh] || a.mesh;
    const attribute = geometry.getAttribute(name);
    if (!attribute) throw new Error(`geometry ${JSON.stringify(geometry.name || "")} has no ${name} attribute, which ${a.name} (${a.meaning}) reads`);
    if (attribute.itemSize !== ITEM_SIZE[a.type]) {
      throw new Error(`geometry ${JSON.stringify(geometry.name || "")}: ${name} has ${attribute.itemSize} numbers a vertex; ${a.name} is a ${a.type}`);
    }
    geometry.setAttribute(a.name, attribute);
  }
  return geometry;
}

function checkedPair(pair) {
  const manifest = pair?.manifest;
  if (typeof manifest !== "object" || manifest === null || manifest.manifest_version !== MANIFEST_VERSION) {
    throw new Error(`pair is ${shown(pair)}: not {vertex, fragment, manifest} with a version ${MANIFEST_VERSION} manifest (JSON.parse of the pair's .json)`);
  }
  for (const stage of ["vertex", "fragment"]) {
    if (typeof pair[stage] !== "string" || !pair[stage].startsWith("#version ")) {
      throw new Error(`pair ${manifest.name}: ${stage} is ${shown(pair[stage])}, not the GLSL text of its .${stage.slice(0, 4)} file`);
    }
  }
  return pair;
}

/** A uniform's value as three.js uploads it: a number for one float or int, else the
 *  Float32Array (three's uniform setters take arrays as they are). */
function threeValue(u, data) {
  return data.length === 1 && !u.array_length ? data[0] : data;
}

function fixedValues(THREE, manifest, values) {
  if (typeof values !== "object" || values === null) {
    throw new Error(`pair ${manifest.name}: material values are ${shown(values)}, not an object (ka, kd, ks, sigma2, ns, ...)`);
  }
  const fixed = new Map();
  for (const u of manifest.uniforms) {
    if (u.feed.how === "texture") {
      const texture = values[u.feed.field];
      if (!(texture instanceof THREE.Texture)) {
        throw new Error(`${u.name}: material.${u.feed.field} is ${shown(texture)}, not a THREE.Texture`);
      }
      fixed.set(u.name, texture);
    } else if (u.feed.source === "material") {
      fixed.set(u.name, threeValue(u, flat([materialValue(manifest, values, u)], u, 1)));
    }
  }
  return fixed;
}

/** The light counts of a list of lights, as a manifest's `lights`: {kind: n}. */
function countsOf(lights) {
  const counts = {};
  for (const l of lights) counts[l.kind] = (counts[l.kind] || 0) + 1;
  return counts;
}

/** Light counts as one key, as pair names write them: "ambient1+directional1+positional2". */
function countsKey(counts) {
  return Object.entries(counts || {}).filter(([, n]) => n > 0).sort(([a], [b]) => (a < b ? -1 : 1))
    .map(([k, n]) => `${k}${n}`).join("+") || "none";
}

/** `pairs` as a function of the scene's light counts: a pair (always that one), a
 *  function (counts) => pair, or an array or object of pairs (the one whose manifest's
 *  lights are the counts). Returns [pick, the pair to start with or null]. */
function pairPicker(pairs) {
  if (typeof pairs === "function") return [(counts) => pairs(counts), null];
  if (pairs?.manifest) return [() => pairs, checkedPair(pairs)];
  const list = Array.isArray(pairs) ? pairs : (typeof pairs === "object" && pairs !== null ? Object.values(pairs) : null);
  if (!list || list.length === 0) {
    throw new Error(`threeMaterial: pairs is ${shown(pairs)}, not a pair, a function (counts) => pair, or an array or object of pairs`);
  }
  const byKey = new Map();
  for (const p of list) {
    const key = countsKey(checkedPair(p).manifest.lights);
    if (byKey.has(key)) throw new Error(`threeMaterial: pairs ${byKey.get(key).manifest.name} and ${p.manifest.name} both have the lights ${key}`);
    byKey.set(key, p);
  }
  const pick = (counts) => {
    const p = byKey.get(countsKey(counts));
    if (!p) throw new Error(`threeMaterial: no pair for the scene's lights ${countsKey(counts)} (the pairs have ${[...byKey.keys()].join(", ")})`);
    return p;
  };
  return [pick, list[0]];
}

/** A THREE.RawShaderMaterial that draws `pairs` ({vertex, fragment, manifest}) with the
 *  material `values` (flat: {ka, kd, ks, sigma2, ns, ...}) under the lights of the scene
 *  three.js draws; `material.userData.shadergen.setValues(values)` changes the values.
 *  `pairs` may also be a function (counts) => pair, or an array or object of pairs: on a
 *  draw whose scene's light counts ({ambient: 1, positional: 2, ...}) are not the current
 *  pair's, the material takes the pair for them (the function's, or the one whose
 *  manifest has those lights) and three.js builds its program anew, as it does for its
 *  own materials when a scene's lights change.
 *  options: intensityScale (threeLights), exposure (a pair with an output stage: its
 *  uExposure, default 1), debugSabotage (tests only). */
export function threeMaterial(THREE, pairs, values, options = {}) {
  if (typeof THREE?.RawShaderMaterial !== "function") {
    throw new Error(`threeMaterial: THREE is ${shown(THREE)}, not the three.js module (import * as THREE from "three")`);
  }
  const [pick, first] = pairPicker(pairs);
  const body = (text) => text.slice(text.indexOf("\n") + 1); // three writes the #version line
  const uniforms = {}; // one object for every pair: three reads it anew with each program
  const material = new THREE.RawShaderMaterial({ uniforms });
  let pair = null, manifest = null, fixed = null;
  let given = values;
  const fixedOf = new Map(); // pair -> its material values as uniform values
  const fixedFor = (p) => {
    if (!fixedOf.has(p)) fixedOf.set(p, fixedValues(THREE, p.manifest, given));
    return fixedOf.get(p);
  };
  const use = (next) => {
    if (next === pair) return;
    checkedPair(next);
    fixed = fixedFor(next);
    pair = next;
    manifest = next.manifest;
    for (const u of manifest.uniforms) if (!Object.hasOwn(uniforms, u.name)) uniforms[u.name] = { value: null };
    material.name = manifest.name;
    material.vertexShader = body(next.vertex);
    material.fragmentShader = body(next.fragment);
    material.glslVersion = manifest.target === "es100" ? THREE.GLSL1 : THREE.GLSL3;
    material.needsUpdate = true; // a new program, from this draw
  };
  const switches = pairs !== first; // a function or a collection: the pair follows the lights
  if (first && switches) for (const p of Object.values(pairs)) fixedFor(p); // the values fit every pair
  if (first) use(first);
  let last = null; // this frame's lights in camera space: one LightFrame a frame and camera
  material.onBeforeRender = (renderer, scene, camera, geometry, object) => {
    const frameNumber = renderer.info.render.frame;
    if (!last || last.frame !== frameNumber || last.camera !== camera || last.scene !== scene) {
      const lights = threeLights(scene, options);
      last = { frame: frameNumber, camera, scene, lights: new LightFrame(lights, camera.matrixWorldInverse.elements, options),
               key: countsKey(countsOf(lights)), counts: countsOf(lights) };
    }
    if (!pair || (switches && countsKey(manifest.lights) !== last.key)) {
      const next = pick(last.counts);
      if (next !== pair && countsKey(checkedPair(next).manifest.lights) !== last.key) {
        throw new Error(`threeMaterial: the pair for the scene's lights ${last.key} is ${next.manifest.name}, whose lights are ${countsKey(next.manifest.lights)}`);
      }
      use(next);
    }
    last.lights.check(manifest);
    threeGeometry(pair, geometry);
    const matVM = object.modelViewMatrix.elements;
    for (const u of manifest.uniforms) {
      const f = u.feed, uniform = uniforms[u.name];
      if (f.how === "matrix" && f.source === "camera") uniform.value = camera.projectionMatrix.elements;
      else if (f.how === "matrix" && f.source === "camera+object") uniform.value = matVM;
      else if (f.how === "normal_matrix") uniform.value = Float32Array.from(normalMatrix(matVM));
      else if (f.source === "light") uniform.value = threeValue(u, last.lights.value(u));
      else if (f.source === "output" && f.field === "exposure") uniform.value = options.exposure ?? 1;
      else if (fixed.has(u.name)) uniform.value = fixed.get(u.name);
      else throw new Error(`uniform ${u.name}: feed ${JSON.stringify(f)} is not one this bridge knows`);
    }
    material.uniformsNeedUpdate = true; // a material shared by objects: their matrices differ
  };
  material.userData.shadergen = {
    get pair() { return pair; },
    setValues(newValues) {
      const before = new Map(fixedOf);
      fixedOf.clear();
      given = newValues;
      try {
        for (const p of before.keys()) fixedFor(p);
      } catch (e) {
        fixedOf.clear();
        for (const [p, v] of before) fixedOf.set(p, v);
        throw e;
      }
      if (pair) fixed = fixedOf.get(pair);
    },
  };
  return material;
}
