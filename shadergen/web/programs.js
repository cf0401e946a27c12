// programs.js: a pair's manifest checked and its program linked, once per context and
// key; a uniform's value checked, flattened to float32 and uploaded by its type.

import { shown, isArrayLike, FLOAT32_MAX, isWebGL2 } from "./checks.js";
import { transpose } from "./matrices.js";

export const MANIFEST_VERSION = 2;

const COMPONENTS = { float: 1, vec2: 2, vec3: 3, vec4: 4, mat3: 9, mat4: 16 };

const programCaches = new WeakMap();

function compile(gl, type, source, what) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    throw new Error(`${what}: ${gl.getShaderInfoLog(shader)}`);
  }
  return shader;
}

const LIMITS = {
  vertex_uniform_vectors: "MAX_VERTEX_UNIFORM_VECTORS",
  fragment_uniform_vectors: "MAX_FRAGMENT_UNIFORM_VECTORS",
  varying_vectors: "MAX_VARYING_VECTORS",
  vertex_attributes: "MAX_VERTEX_ATTRIBS",
  fragment_samplers: "MAX_TEXTURE_IMAGE_UNITS",
};

/** The linked program of a pair, compiled once per context and manifest key. */
export function program(gl, pair) {
  if (!(isWebGL2(gl) || (typeof WebGLRenderingContext !== "undefined" && gl instanceof WebGLRenderingContext))) {
    throw new Error(`gl is ${shown(gl)}, not a WebGL context (canvas.getContext("webgl2") for es300 pairs, "webgl" for es100)`);
  }
  const manifest = pair?.manifest;
  if (typeof manifest !== "object" || manifest === null) {
    const why = typeof manifest === "string" ? "JSON text: give JSON.parse of it"
      : pair?.manifest_version !== undefined ? "missing: this is a manifest" : `${shown(manifest)}, not the pair's .json manifest`;
    throw new Error(`pair is ${shown(pair)}: its manifest is ${why} (a pair is {vertex, fragment, manifest})`);
  }
  if (manifest.manifest_version !== MANIFEST_VERSION) {
    throw new Error(`pair ${manifest.name}: manifest version ${JSON.stringify(manifest.manifest_version) ?? "missing"}, this runtime reads ${MANIFEST_VERSION}`);
  }
  let cache = programCaches.get(gl);
  if (!cache) programCaches.set(gl, cache = new Map());
  let entry = cache.get(manifest.key);
  if (entry) return entry;
  const missing = [["name", "string"], ["key", "string"], ["attributes", "array"], ["uniforms", "array"]]
    .filter(([field, type]) => type === "array" ? !Array.isArray(manifest[field]) : typeof manifest[field] !== type)
    .map(([field, type]) => `${field} (${type === "array" ? "an array" : "text"})`);
  if (missing.length) throw new Error(`pair ${manifest.name}: its manifest has no ${missing.join(", ")}`);
  for (const u of manifest.uniforms) {
    if (typeof u?.feed !== "object" || u.feed === null) throw new Error(`pair ${manifest.name}: uniform ${u?.name} has no feed`);
    if (u.feed.how === "texture" && !manifest.textures?.[u.feed.texture]) {
      throw new Error(`pair ${manifest.name}: uniform ${u.name} reads textures[${u.feed.texture}], which the manifest does not have`);
    }
  }
  for (const stage of ["vertex", "fragment"]) {
    if (typeof pair[stage] !== "string") throw new Error(`pair ${manifest.name}: ${stage} is ${shown(pair[stage])}, not the GLSL text of its .${stage.slice(0, 4)} file`);
  }
  for (const [limit, used] of Object.entries(manifest.limits || {})) {
    const have = LIMITS[limit] && gl.getParameter(gl[LIMITS[limit]]);
    if (have && used.used > have) {
      throw new Error(`pair ${manifest.name} uses ${used.used} ${limit.replaceAll("_", " ")}; this browser has ${have}`);
    }
  }
  // the GLSL extensions a WebGL1 pair enables (a normal map's derivatives): WebGL enables
  // one for the shaders only once getExtension has been asked for it
  for (const extension of manifest.extensions || []) {
    if (!gl.getExtension(extension.replace(/^GL_/, ""))) {
      throw new Error(`pair ${manifest.name} needs the WebGL extension ${extension.replace(/^GL_/, "")}, which this browser does not have`);
    }
  }
  const prog = gl.createProgram();
  gl.attachShader(prog, compile(gl, gl.VERTEX_SHADER, pair.vertex, `${manifest.name}.vert`));
  gl.attachShader(prog, compile(gl, gl.FRAGMENT_SHADER, pair.fragment, `${manifest.name}.frag`));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
    throw new Error(`${manifest.name}: link: ${gl.getProgramInfoLog(prog)}`);
  }
  const attributes = manifest.attributes
    .map((a) => ({ ...a, size: COMPONENTS[a.type], location: gl.getAttribLocation(prog, a.name) }))
    .filter((a) => a.location >= 0);
  const uniforms = manifest.uniforms
    .map((u) => ({ ...u, location: gl.getUniformLocation(prog, u.name) }))
    .filter((u) => u.location !== null);
  entry = { program: prog, manifest, attributes, uniforms };
  cache.set(manifest.key, entry);
  return entry;
}

/** How many programs have been compiled in this context. */
export function programCount(gl) {
  return programCaches.get(gl)?.size ?? 0;
}

export function upload(gl, u, data, sabotage) {
  const loc = u.location;
  switch (u.type) {
    case "float": return gl.uniform1fv(loc, data);
    case "vec2": return gl.uniform2fv(loc, data);
    case "vec3": return gl.uniform3fv(loc, data);
    case "vec4": return gl.uniform4fv(loc, data);
    case "int": case "bool": case "sampler2D": return gl.uniform1iv(loc, Int32Array.from(data));
    case "mat3": case "mat4":
      // debugSabotage "row_major": the matrices as if transpose = true (tests only)
      if (sabotage.has("row_major")) data = transpose(data);
      return u.type === "mat3" ? gl.uniformMatrix3fv(loc, false, new Float32Array(data))
        : gl.uniformMatrix4fv(loc, false, new Float32Array(data));
    default: throw new Error(`uniform ${u.name}: type ${u.type} is not one this runtime binds`);
  }
}

export function flat(values, u, count) {
  const numbers = [];
  const add = (v) => { if (isArrayLike(v)) for (const x of v) add(x); else numbers.push(v); };
  add(values); // typed arrays too (gl-matrix's vec3 is a Float32Array), which Array.flat keeps whole
  const out = new Float32Array(numbers);
  const want = COMPONENTS[u.type] * count;
  if (out.length !== want) throw new Error(`uniform ${u.name}: ${out.length} numbers for ${u.type}${count > 1 ? `[${count}]` : ""}`);
  if (!out.every(Number.isFinite)) throw new Error(`uniform ${u.name}: ${shown(numbers)} is not finite in float32`);
  return out;
}

/** One value of a uniform of type `type`: a number for a float (or one number in an
 *  array), else an array or typed array of its components, each finite in float32. */
export function uniformValue(v, type, what) {
  const n = COMPONENTS[type];
  const xs = n === 1 && typeof v === "number" ? [v] : v;
  if (!isArrayLike(xs) || xs.length !== n ||
      !Array.prototype.every.call(xs, (x) => typeof x === "number" && Math.abs(x) <= FLOAT32_MAX)) {
    throw new Error(`${what} is ${shown(v)}, not ${n === 1 ? "a finite number" : `${n} finite numbers`} (${type})`);
  }
  return v;
}
