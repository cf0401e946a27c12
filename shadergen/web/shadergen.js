// shadergen.js: the browser runtime of shadergen's GLSL pairs (WebGL2 for es300 pairs,
// WebGL1 for es100 pairs). An ES module with no dependencies and no build step.
//
// It follows the course's shape (IMR 4.1-4.2):
//   * Material: a pair's program and one object's values; select(mesh, matP, matVM)
//     writes every uniform and links the mesh's buffers, deselect() undoes it;
//   * Mesh: vertex streams as typed arrays; a stream's GPU buffer is made on the first
//     select of a program that reads it, once (a Lambert-only draw makes positions and
//     normals and nothing else);
//   * Scene: objects with matM, a camera, lights given in scene space; each frame it
//     moves the lights into camera space once (points matV * (p, 1), directions
//     normalize(mat3(matV) * d)) and computes the derived values.
//
// Every uniform is bound from the pair's manifest (docs/manifest.md, version 2): its
// `feed` says where the value comes from and how; no uniform is recognised by its name.
// Matrices are column-major Float64Array on the CPU (as gl-matrix lays them out) and
// go to uniformMatrix*fv with transpose = false, as float32.

export const MANIFEST_VERSION = 2;

// ------------------------------------------------------------------- argument checks

/** A value a caller gave, short, for an error message: "red", [1, NaN], Float32Array(2) [1, 0]. */
function shown(v) {
  if (typeof v === "string") return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}...` : v);
  if (typeof v === "number" || typeof v === "bigint" || typeof v === "boolean" || v == null) return String(v);
  if (typeof v === "function") return `a function ${v.name || "(anonymous)"}`;
  const items = (a) => `[${Array.from(a.slice(0, 16), (x) => typeof x === "object" && x ? "..." : shown(x)).join(", ")}${a.length > 16 ? ", ..." : ""}]`;
  if (Array.isArray(v)) return items(v);
  if (ArrayBuffer.isView(v) && !(v instanceof DataView)) return `${v.constructor.name}(${v.length}) ${items(v)}`;
  const name = v.constructor && v.constructor !== Object ? v.constructor.name : "";
  if (name) return `${/^(?:[AEIOU]|HTML)/.test(name) ? "an" : "a"} ${name}`;
  const keys = Object.keys(v);
  return `an object {${keys.slice(0, 6).join(", ")}${keys.length > 6 ? ", ..." : ""}}`;
}

function isArrayLike(v) {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** The largest float32: a uniform past it reaches the GPU as Infinity. */
const FLOAT32_MAX = 3.4028234663852886e38;

/** `v` if it is an array or typed array of `n` finite numbers, else an Error naming `what`. */
function finiteNumbers(v, n, what) {
  if (!isArrayLike(v) || v.length !== n || !Array.prototype.every.call(v, (x) => typeof x === "number" && Number.isFinite(x))) {
    throw new Error(`${what} is ${shown(v)}, not ${n} finite numbers`);
  }
  return v;
}

// ------------------------------------------------------------------------- matrices

/** 4x4 identity, column-major. */
export function identity4() {
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

/** a * b (4x4, column-major): multiply(matV, matM) is matVM. */
export function multiply4(a, b) {
  const out = new Float64Array(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = s;
    }
  }
  return out;
}

/** The transpose of a square column-major matrix (n = 3 or 4). */
export function transpose(m) {
  const n = m.length === 9 ? 3 : 4;
  const out = new Float64Array(n * n);
  for (let c = 0; c < n; c++) for (let r = 0; r < n; r++) out[r * n + c] = m[c * n + r];
  return out;
}

/** matP: the OpenGL perspective projection (gluPerspective), fov in degrees. */
export function perspective(fovYDegrees, aspect, near, far) {
  const number = (x) => typeof x === "number" && Number.isFinite(x);
  if (!(number(fovYDegrees) && fovYDegrees > 0 && fovYDegrees < 180)) {
    throw new Error(`perspective: fovY is ${shown(fovYDegrees)}, not a number of degrees in (0, 180)`);
  }
  if (!(number(aspect) && aspect > 0)) throw new Error(`perspective: aspect is ${shown(aspect)}, not a number > 0 (width / height)`);
  if (!(number(near) && number(far) && near > 0 && near < far)) {
    throw new Error(`perspective: near = ${shown(near)}, far = ${shown(far)}: they must be numbers with 0 < near < far`);
  }
  const f = 1 / Math.tan(fovYDegrees * (Math.PI / 180) / 2);
  const m = new Float64Array(16);
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1;
  m[14] = 2 * far * near / (near - far);
  return m;
}

function sub3(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function dot3(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross3(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function scale3(a, s) { return [a[0] * s, a[1] * s, a[2] * s]; }
export function normalize3(a) {
  const n = Math.sqrt(dot3(a, a));
  return [a[0] / n, a[1] / n, a[2] / n];
}

/** matV: scene space to camera space, the camera at the origin looking down -z. */
export function lookAt(eye, target, up) {
  finiteNumbers(eye, 3, "lookAt: eye");
  finiteNumbers(target, 3, "lookAt: target");
  finiteNumbers(up, 3, "lookAt: up");
  let f = sub3(target, eye);
  const length = Math.sqrt(dot3(f, f));
  if (!(length > 0)) throw new Error(`the camera is at its look_at point (eye = target = ${shown(eye)}): it looks nowhere`);
  f = scale3(f, 1 / length);
  let s = cross3(f, up);
  const side = Math.sqrt(dot3(s, s));
  if (!(side > 1e-12 * Math.sqrt(dot3(up, up)))) {
    throw new Error(`the camera's up ${shown(up)} is parallel to its view direction (target - eye = ${shown(sub3(target, eye))})`);
  }
  s = scale3(s, 1 / side);
  const u = cross3(s, f);
  const m = identity4();
  for (let i = 0; i < 3; i++) {
    m[i * 4] = s[i];
    m[i * 4 + 1] = u[i];
    m[i * 4 + 2] = -f[i];
  }
  m[12] = -dot3(s, eye);
  m[13] = -dot3(u, eye);
  m[14] = dot3(f, eye);
  return m;
}

/** The upper-left 3x3 of a 4x4, column-major. */
export function mat3Of(m) {
  return Float64Array.of(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
}

/** matN: the inverse transpose of the upper-left 3x3 of matVM (course 4.2). */
export function normalMatrix(m) {
  const a = (r, c) => m[c * 4 + r];
  const cof = (r, c) => {
    const rs = [0, 1, 2].filter((i) => i !== r), cs = [0, 1, 2].filter((i) => i !== c);
    const minor = a(rs[0], cs[0]) * a(rs[1], cs[1]) - a(rs[0], cs[1]) * a(rs[1], cs[0]);
    return (r + c) % 2 ? -minor : minor;
  };
  const det = a(0, 0) * cof(0, 0) + a(0, 1) * cof(0, 1) + a(0, 2) * cof(0, 2);
  const out = new Float64Array(9);
  // inverse(A) = adjugate / det, adjugate = cofactor^T; so inverse(A)^T = cofactor / det
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 3 + r] = cof(r, c) / det;
  return out;
}

/** (m * (p, 1)).xyz: a point moved by a 4x4 (no division by w: matV is affine). */
export function transformPoint(m, p) {
  return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
}

/** normalize(mat3(m) * d): a direction moved by a 4x4, unit length again. */
export function transformDirection(m, d) {
  return normalize3([0, 1, 2].map((r) => m[r] * d[0] + m[4 + r] * d[1] + m[8 + r] * d[2]));
}

/** mat3(m) * d: a vector (a length along a direction) moved by a 4x4. */
export function transformVector(m, d) {
  return [0, 1, 2].map((r) => m[r] * d[0] + m[4 + r] * d[1] + m[8 + r] * d[2]);
}

// ---------------------------------------------------------- derived-value expressions

const FUNCTIONS = {
  cos: [1, Math.cos], sin: [1, Math.sin], sqrt: [1, Math.sqrt],
  radians: [1, (x) => x * (Math.PI / 180)],
  max: [2, Math.max], min: [2, Math.min],
};
const TOKEN = /\s+|(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_][A-Za-z_0-9]*)|([-+*/(),])/y;

/**
 * Compile one expression of the manifest's grammar (numbers, input names, + - * /,
 * parentheses, cos sin radians max min sqrt) into a function of {name: number}.
 * A recursive-descent parser builds closures: nothing is handed to eval or Function.
 */
export function compileExpression(text, inputs) {
  if (typeof text !== "string") throw new Error(`expression ${JSON.stringify(text)} is not text`);
  const tokens = [];
  for (let i = 0; i < text.length;) {
    TOKEN.lastIndex = i;
    const m = TOKEN.exec(text);
    if (!m) throw new Error(`expression ${JSON.stringify(text)}: unexpected ${JSON.stringify(text[i])} at ${i}`);
    i = TOKEN.lastIndex;
    if (m[1] !== undefined) tokens.push({ kind: "number", value: Number(m[1]) });
    else if (m[2] !== undefined) tokens.push({ kind: "name", value: m[2] });
    else if (m[3] !== undefined) tokens.push({ kind: m[3] });
  }
  let at = 0;
  const fail = (why) => { throw new Error(`expression ${JSON.stringify(text)}: ${why}`); };
  const peek = () => tokens[at] || { kind: "end" };
  const take = (kind) => {
    if (peek().kind !== kind) fail(`expected ${kind === "end" ? "the end" : `'${kind}'`}, found ${peek().kind === "end" ? "the end" : `'${peek().value ?? peek().kind}'`}`);
    return tokens[at++];
  };
  const sum = () => {
    let left = product();
    while (peek().kind === "+" || peek().kind === "-") {
      const op = tokens[at++].kind, l = left, r = product();
      left = op === "+" ? (v) => l(v) + r(v) : (v) => l(v) - r(v);
    }
    return left;
  };
  const product = () => {
    let left = unary();
    while (peek().kind === "*" || peek().kind === "/") {
      const op = tokens[at++].kind, l = left, r = unary();
      left = op === "*" ? (v) => l(v) * r(v) : (v) => l(v) / r(v);
    }
    return left;
  };
  const unary = () => {
    if (peek().kind === "-") { at++; const x = unary(); return (v) => -x(v); }
    if (peek().kind === "+") { at++; return unary(); }
    return primary();
  };
  const primary = () => {
    const t = peek();
    if (t.kind === "number") { at++; const x = t.value; return () => x; }
    if (t.kind === "(") { at++; const x = sum(); take(")"); return x; }
    if (t.kind !== "name") fail(t.kind === "end" ? "ends too soon" : `unexpected '${t.kind}'`);
    at++;
    if (peek().kind === "(") {
      if (!Object.hasOwn(FUNCTIONS, t.value)) fail(`'${t.value}' is not one of ${Object.keys(FUNCTIONS).join(", ")}`);
      const [arity, fn] = FUNCTIONS[t.value];
      take("(");
      const args = [sum()];
      while (peek().kind === ",") { at++; args.push(sum()); }
      take(")");
      if (arity === 1 ? args.length !== 1 : args.length < 2) fail(`${t.value} takes ${arity === 1 ? "1 argument" : "2 or more arguments"}`);
      return (v) => fn(...args.map((a) => a(v)));
    }
    if (!inputs.includes(t.value)) fail(`'${t.value}' is not an input (${inputs.join(", ")})`);
    const name = t.value;
    return (v) => {
      const x = v[name];
      if (typeof x !== "number") throw new Error(`expression ${JSON.stringify(text)}: input '${name}' has no number`);
      return x;
    };
  };
  const root = sum();
  take("end");
  return root;
}

/** Evaluate one expression of the grammar once. */
export function evaluateExpression(text, values) {
  return compileExpression(text, Object.keys(values))(values);
}

const compiledDerived = new Map();

/** The components of a derived value (feed.how == "derived") from its inputs' values. */
export function derivedValue(feed, values) {
  return feed.components.map((text) => {
    const key = `${feed.inputs.join(",")}\u0000${text}`;
    let fn = compiledDerived.get(key);
    if (!fn) compiledDerived.set(key, fn = compileExpression(text, feed.inputs));
    const x = fn(values);
    if (!Number.isFinite(x)) throw new Error(`derived ${feed.field}: ${text} is not finite`);
    return x;
  });
}

// ----------------------------------------------------------------------------- meshes

const COMPONENTS = { float: 1, vec2: 2, vec3: 3, vec4: 4, mat3: 9, mat4: 16 };

/** Vertex streams (positions, normals, texcoords, colors, tangents: Float32Array) and
 *  triangle indices; a stream's buffer is made on the first select that needs it. */
export class Mesh {
  constructor(arrays) {
    if (typeof arrays !== "object" || arrays === null) {
      throw new Error(`Mesh: ${shown(arrays)} is not {name, positions, indices, normals, ...}`);
    }
    const { name = "mesh", indices, ...given } = arrays;
    const streams = {};
    for (const [stream, data] of Object.entries(given)) {
      if (data === undefined) continue;
      // plain arrays (bufferData made an empty buffer of them) and Float64Arrays (read as
      // float32: wrong vertices) become Float32Arrays; a NaN is a triangle lost
      if (!isArrayLike(data) || !Array.prototype.every.call(data, Number.isFinite)) {
        throw new Error(`mesh ${name}: ${stream} is ${shown(data)}, not an array of finite numbers`);
      }
      streams[stream] = data instanceof Float32Array ? data : Float32Array.from(data);
    }
    const positions = streams.positions;
    if (!positions || positions.length % 3) {
      throw new Error(`mesh ${name}: positions is ${shown(given.positions)}, not x, y, z for each vertex`);
    }
    const vertexCount = positions.length / 3;
    if (!isArrayLike(indices) || indices.length % 3) {
      throw new Error(`mesh ${name}: indices is ${shown(indices)}, not 3 vertex indices for each triangle`);
    }
    const bad = Array.prototype.findIndex.call(indices, (i) => !(Number.isInteger(i) && i >= 0 && i < vertexCount));
    if (bad >= 0) throw new Error(`mesh ${name}: indices[${bad}] is ${shown(indices[bad])}, not one of its ${vertexCount} vertices (0 to ${vertexCount - 1})`);
    this.name = name;
    this.streams = streams;
    this.vertexCount = vertexCount;
    this.indices = indices instanceof Uint32Array ? indices : Uint32Array.from(indices);
    this._gl = null;
    this._buffers = new Map();
    this._index = null;
  }

  /** A mesh from one binary block: each stream at its offset, little-endian. */
  static fromBinary(name, layout, bytes) {
    if (!(bytes instanceof ArrayBuffer)) throw new Error(`mesh ${name}: bytes is ${shown(bytes)}, not an ArrayBuffer`);
    const view = (Type, offset, count, what) => {
      if (!(Number.isInteger(offset) && offset >= 0 && offset % 4 === 0 && offset + 4 * count <= bytes.byteLength)) {
        throw new Error(`mesh ${name}: ${what} at byte ${offset}, ${4 * count} bytes, is not within its ${bytes.byteLength} bytes (a 4-aligned offset)`);
      }
      return new Type(bytes, offset, count);
    };
    const streams = {};
    for (const [stream, s] of Object.entries(layout.streams)) {
      streams[stream] = view(Float32Array, s.offset, layout.vertices * s.components, stream);
    }
    const indices = view(Uint32Array, layout.indices.offset, layout.triangles * 3, "indices");
    return new Mesh({ name, indices, ...streams });
  }

  _check(gl) {
    if (this._gl === null) this._gl = gl;
    else if (this._gl !== gl) throw new Error(`mesh ${this.name} already has buffers in another context`);
  }

  /** The buffer of one stream, made on first request, then reused. */
  buffer(gl, stream, size) {
    this._check(gl);
    let buf = this._buffers.get(stream);
    if (!buf) {
      const data = this.streams[stream];
      if (!data) throw new Error(`mesh ${this.name} has no ${stream}, which the material needs`);
      if (size && data.length !== size * this.vertexCount) {
        throw new Error(`mesh ${this.name}: ${stream} has ${data.length} numbers for ${this.vertexCount} vertices; the material reads ${size} a vertex (${size * this.vertexCount})`);
      }
      buf = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buf);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      this._buffers.set(stream, buf);
    }
    return buf;
  }

  /** The index buffer: 16-bit where the vertices allow, else 32-bit. */
  indexBuffer(gl) {
    this._check(gl);
    if (!this._index) {
      let data = this.indices;
      let type = gl.UNSIGNED_INT;
      if (this.vertexCount <= 65536) { data = Uint16Array.from(data); type = gl.UNSIGNED_SHORT; }
      else if (!(typeof WebGL2RenderingContext !== "undefined" && gl instanceof WebGL2RenderingContext) &&
               !gl.getExtension("OES_element_index_uint")) {
        throw new Error(`mesh ${this.name}: ${this.vertexCount} vertices need 32-bit indices (OES_element_index_uint)`);
      }
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, data, gl.STATIC_DRAW);
      this._index = { buffer, type, count: this.indices.length };
    }
    return this._index;
  }

  /** The streams that have a GPU buffer so far. */
  get buffersCreated() { return [...this._buffers.keys()].sort(); }

  /** The course's onDraw: select the material for this mesh, draw, deselect. */
  draw(material, matP, matVM) {
    if (!(material instanceof Material)) throw new Error(`mesh ${this.name}: draw: material is ${shown(material)}, not a Material`);
    const gl = material.gl;
    const index = material.select(this, matP, matVM);
    try { gl.drawElements(gl.TRIANGLES, index.count, index.type, 0); }
    finally { material.deselect(); }
  }

  release() {
    if (!this._gl) return;
    for (const b of this._buffers.values()) this._gl.deleteBuffer(b);
    if (this._index) this._gl.deleteBuffer(this._index.buffer);
    this._buffers.clear();
    this._index = null;
    this._gl = null;
  }
}

// --------------------------------------------------------------------------- programs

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

function upload(gl, u, data, sabotage) {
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

function flat(values, u, count) {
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
function uniformValue(v, type, what) {
  const n = COMPONENTS[type];
  const xs = n === 1 && typeof v === "number" ? [v] : v;
  if (!isArrayLike(xs) || xs.length !== n ||
      !Array.prototype.every.call(xs, (x) => typeof x === "number" && Math.abs(x) <= FLOAT32_MAX)) {
    throw new Error(`${what} is ${shown(v)}, not ${n === 1 ? "a finite number" : `${n} finite numbers`} (${type})`);
  }
  return v;
}

function sabotageSet(options) {
  const s = options?.debugSabotage;
  return new Set(s ? (Array.isArray(s) ? s : [s]) : []);
}

// -------------------------------------------------------------------------- materials

/** The course's Material: one pair's program and one object's values (docs/manifest.md:
 *  `material` feeds read `values.ka|kd|ks`, `values[term].params[field]` for a BRDF or
 *  quantizer parameter, `values[field]` (a Texture) for a texture). */
export class Material {
  constructor(gl, pair, values, options = {}) {
    this.gl = gl;
    this.pair = pair;
    this.options = options;
    this._sabotage = sabotageSet(options);
    this._lights = null;
    this._selected = null;
    this.values = values;
  }

  get manifest() { return this.pair.manifest; }
  get program() { return program(this.gl, this.pair).program; }

  get values() { return this._values; }
  /** New values (colours, parameters): only uniforms change, never the program. */
  set values(values) {
    if (typeof values !== "object" || values === null || isArrayLike(values)) {
      throw new Error(`pair ${this.manifest?.name}: material values are ${shown(values)}, not an object (ka, kd, ks, diffuse, specular, ...)`);
    }
    const fixed = new Map(); // values refused leave the material as it was
    const entry = program(this.gl, this.pair);
    for (const u of entry.uniforms) {
      if (u.feed.how === "texture") textureValue(values, u);
      else if (u.feed.source === "material") {
        fixed.set(u.name, flat([this._materialValue(values, u.feed, u.name, u.type)], u, 1));
      }
    }
    this._values = values;
    this._fixed = fixed;
  }

  _materialValue(v, feed, name, type) {
    if (feed.how === "colour" && !feed.term) {
      return uniformValue(need(v[feed.field], `${name}: material.${feed.field}`), type, `${name}: material.${feed.field}`);
    }
    const term = need(v[feed.term], `${name}: the material's ${feed.term} term`);
    if (term.model !== feed.model) throw new Error(`${name}: the material's ${feed.term} is ${term.model}, the pair's is ${feed.model}`);
    const params = need(term.params, `${name}: the material's ${feed.term}.params`);
    if (feed.how === "derived") return derivedValue(feed, params);
    if (feed.how === "value" || feed.how === "colour") {
      return uniformValue(need(params[feed.field], `${name}: ${feed.model}.${feed.field}`), type, `${name}: ${feed.model}.${feed.field}`);
    }
    throw new Error(`${name}: a material feed with how = ${feed.how} is not one this runtime knows`);
  }

  /** This frame's lights (a LightFrame from the scene, already in camera space). */
  setLights(frame) {
    if (!(frame instanceof LightFrame)) {
      throw new Error(`setLights: frame is ${shown(frame)}, not a LightFrame (new LightFrame(lights, matV))`);
    }
    this._lights = frame;
  }

  /** Make this material current for `mesh`: program, every uniform, textures, streams. */
  select(mesh, matP, matVM) {
    if (this._selected) throw new Error(`material already selected for mesh ${this._selected.mesh.name}: call deselect() first`);
    const gl = this.gl, entry = program(gl, this.pair), sabotage = this._sabotage;
    if (!(mesh instanceof Mesh)) throw new Error(`select: mesh is ${shown(mesh)}, not a Mesh`);
    finiteNumbers(matP, 16, "matP (a column-major 4x4)");
    finiteNumbers(matVM, 16, "matVM (a column-major 4x4)");
    if (this._lights) this._lights.check(this.manifest);
    gl.useProgram(entry.program);
    for (const u of entry.uniforms) {
      const f = u.feed;
      if (f.how === "matrix" && f.source === "camera" && f.field === "projection") upload(gl, u, matP, sabotage);
      else if (f.how === "matrix" && f.source === "camera+object") upload(gl, u, matVM, sabotage);
      else if (f.how === "normal_matrix") {
        // debugSabotage "matn_is_vm": matN = mat3(matVM), not its inverse transpose (tests only)
        const matN = sabotage.has("matn_is_vm") ? mat3Of(matVM) : normalMatrix(matVM);
        if (!matN.every(Number.isFinite)) {
          throw new Error(`${u.name}: matVM ${shown(matVM)} has a singular 3x3 (an object scaled by 0?): matN is not finite`);
        }
        upload(gl, u, matN, sabotage);
      } else if (f.how === "texture") {
        const spec = this.manifest.textures[f.texture];
        const texture = textureValue(this._values, u);
        if (!texture.texture) throw new Error(`${u.name}: material.${f.field} is a Texture already released`);
        gl.activeTexture(gl.TEXTURE0 + spec.unit);
        gl.bindTexture(gl.TEXTURE_2D, texture.texture);
        gl.uniform1i(u.location, spec.unit);
      } else if (f.source === "material") upload(gl, u, this._fixed.get(u.name), sabotage);
      else if (f.source === "light") {
        if (!this._lights) throw new Error(`${u.name}: no lights set (Material.setLights)`);
        upload(gl, u, this._lights.value(u), sabotage);
      } else throw new Error(`uniform ${u.name}: feed ${JSON.stringify(f)} is not one this runtime knows`);
    }
    const enabled = [];
    for (const a of entry.attributes) {
      gl.bindBuffer(gl.ARRAY_BUFFER, mesh.buffer(gl, a.mesh, a.size));
      gl.vertexAttribPointer(a.location, a.size, gl.FLOAT, false, 0, 0);
      gl.enableVertexAttribArray(a.location);
      enabled.push(a.location);
    }
    const index = mesh.indexBuffer(gl);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, index.buffer);
    this._selected = { mesh, enabled };
    return index;
  }

  /** Undo select(): the streams' arrays are disabled again. */
  deselect() {
    if (!this._selected) return;
    for (const loc of this._selected.enabled) this.gl.disableVertexAttribArray(loc);
    this._selected = null;
  }
}

function textureValue(values, u) {
  const f = u.feed, texture = need(values[f.field], `${u.name}: material.${f.field}`);
  if (!(texture instanceof Texture)) {
    throw new Error(`${u.name}: material.${f.field} is ${shown(texture)}, not a Texture (new Texture(gl, image, manifest.textures[${f.texture}]))`);
  }
  return texture;
}

function need(value, what) {
  if (value === undefined || value === null) throw new Error(`${what} is missing`);
  return value;
}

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
      const what = `${u.name}: ${f.kind}.${f.field}${count > 1 ? ` (${f.kind} light ${i})` : ""}`;
      const v = uniformValue(need(l.params[f.field], what), u.type, what);
      if (f.how === "point") return transformPoint(this.matV, v);
      if (f.how === "direction") {
        if (!(Math.hypot(...v) > 0)) throw new Error(`${what} is ${shown(v)}: a direction of length 0 points nowhere`);
        return transformDirection(this.matV, v);
      }
      if (f.how === "vector") return transformVector(this.matV, v);
      if (f.how === "colour" || f.how === "value") return v;
      throw new Error(`${u.name}: a light feed with how = ${f.how} is not one this runtime knows`);
    }), u, count);
    this._cache.set(key, out);
    return out;
  }
}

// --------------------------------------------------------------------------- textures

const FILTERS = {
  nearest: "NEAREST", linear: "LINEAR", nearest_mipmap_nearest: "NEAREST_MIPMAP_NEAREST",
  linear_mipmap_nearest: "LINEAR_MIPMAP_NEAREST", nearest_mipmap_linear: "NEAREST_MIPMAP_LINEAR",
  linear_mipmap_linear: "LINEAR_MIPMAP_LINEAR",
};
const WRAPS = { repeat: "REPEAT", clamp_to_edge: "CLAMP_TO_EDGE", mirrored_repeat: "MIRRORED_REPEAT" };

/** Largest error of the CPU fallback (WebGL1 without EXT_sRGB or float textures): linear
 *  values rounded to 8 bits are off by at most half a level. */
export const LINEAR8_TOLERANCE = 0.5 / 255;

export function srgbToLinear(c) {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}
export function linearToSrgb(x) {
  x = Math.min(Math.max(x, 0), 1);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055;
}

/** Decode an image URL (a data: URL works from file:// pages) to an HTMLImageElement. */
export function loadImage(url) {
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => reject(new Error(`cannot load or decode image ${String(url).slice(0, 60)}`));
    img.src = url;
  });
}

function isWebGL2(gl) {
  return typeof WebGL2RenderingContext !== "undefined" && gl instanceof WebGL2RenderingContext;
}

/** The texture mode a context uses for an sRGB image: "srgb8" (SRGB8_ALPHA8 in WebGL2,
 *  EXT_sRGB in WebGL1), "float" (linear floats, OES_texture_float) or "linear8" (linear
 *  bytes decoded on the CPU, LINEAR8_TOLERANCE). options.textureMode forces one. */
export function textureMode(gl, spec, options = {}) {
  if (spec.colour_space !== "srgb") return "rgba8";
  if (isWebGL2(gl)) return "srgb8";
  const forced = options.textureMode;
  const srgb = gl.getExtension("EXT_sRGB");
  const float = gl.getExtension("OES_texture_float") &&
    (spec.min_filter.startsWith("nearest") && spec.mag_filter === "nearest" || gl.getExtension("OES_texture_float_linear"));
  if (forced === "srgb8" && !srgb) throw new Error("textureMode srgb8: this browser has no EXT_sRGB");
  if (forced === "float" && !float) throw new Error("textureMode float: this browser has no OES_texture_float(_linear)");
  if (forced) return forced;
  return srgb ? "srgb8" : float ? "float" : "linear8";
}

/** A texture bound as the manifest's `textures[i]` says (colour space, origin, filters,
 *  mipmaps, wrap). WebGL2 decodes sRGB in the sampler; WebGL1 gets the mip chain from
 *  the CPU, filtered in linear space (EXT_sRGB cannot generate sRGB mipmaps, and NPOT
 *  images are resampled to a power of two, which WebGL1 needs for mipmaps and repeat). */
export class Texture {
  constructor(gl, image, spec, options = {}) {
    if (typeof spec !== "object" || spec === null) throw new Error(`Texture: spec is ${shown(spec)}, not one of the manifest's textures`);
    for (const [field, known] of [["min_filter", Object.keys(FILTERS)], ["mag_filter", ["nearest", "linear"]], ["wrap", Object.keys(WRAPS)]]) {
      if (!known.includes(spec[field])) throw new Error(`Texture: spec.${field} is ${shown(spec[field])}, not one of ${known.join(", ")}`);
    }
    if (typeof HTMLImageElement !== "undefined" && image instanceof HTMLImageElement && !(image.complete && image.naturalWidth > 0)) {
      throw new Error(`Texture: image ${image.src.length > 60 ? `...${image.src.slice(-57)}` : image.src} has not loaded (or failed to): wait for loadImage(url)`);
    }
    if (typeof image !== "object" || image === null || !(image.width > 0 && image.height > 0)) {
      throw new Error(`Texture: image is ${shown(image)}, not an image with pixels (loadImage(url), a canvas, an ImageBitmap)`);
    }
    this.gl = gl;
    this.mode = textureMode(gl, spec, options);
    this.texture = gl.createTexture();
    // debugSabotage "no_flip_y": rows uploaded as they are (tests only)
    const flipY = spec.origin === "bottom-left" && !sabotageSet(options).has("no_flip_y");
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    if (isWebGL2(gl)) {
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flipY);
      const internal = this.mode === "srgb8" ? gl.SRGB8_ALPHA8 : gl.RGBA;
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, gl.RGBA, gl.UNSIGNED_BYTE, image);
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
      if (spec.mipmaps) gl.generateMipmap(gl.TEXTURE_2D);
    } else {
      this._uploadLevels(gl, pixels(image, flipY, this.mode !== "rgba8"), spec);
    }
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl[FILTERS[spec.min_filter]]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl[FILTERS[spec.mag_filter]]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl[WRAPS[spec.wrap]]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl[WRAPS[spec.wrap]]);
  }

  _uploadLevels(gl, level, spec) {
    const ext = gl.getExtension("EXT_sRGB");
    const toPot = (n) => 2 ** Math.ceil(Math.log2(n));
    if (level.width !== toPot(level.width) || level.height !== toPot(level.height)) {
      level = resample(level, toPot(level.width), toPot(level.height));
    }
    for (let i = 0; ; i++) {
      const { width, height, data } = level;
      if (this.mode === "float") {
        gl.texImage2D(gl.TEXTURE_2D, i, gl.RGBA, width, height, 0, gl.RGBA, gl.FLOAT, data);
      } else {
        const srgb = this.mode === "srgb8";
        const bytes = new Uint8Array(data.length);
        for (let k = 0; k < data.length; k++) {
          const x = k % 4 === 3 || !srgb ? Math.min(Math.max(data[k], 0), 1) : linearToSrgb(data[k]);
          bytes[k] = Math.round(x * 255);
        }
        const format = srgb ? ext.SRGB_ALPHA_EXT : gl.RGBA;
        gl.texImage2D(gl.TEXTURE_2D, i, format, width, height, 0, format, gl.UNSIGNED_BYTE, bytes);
      }
      if (!spec.mipmaps || (width === 1 && height === 1)) break;
      level = halve(level);
    }
  }

  release() {
    if (this.texture) this.gl.deleteTexture(this.texture);
    this.texture = null;
  }
}

/** RGBA floats (decoded from sRGB to linear with `decode`; alpha as is), rows flipped
 *  when texcoord (0, 0) is the image's bottom-left corner. */
function pixels(image, flipY, decode) {
  const canvas = document.createElement("canvas");
  canvas.width = image.width;
  canvas.height = image.height;
  const ctx = canvas.getContext("2d", { colorSpace: "srgb" });
  ctx.drawImage(image, 0, 0);
  const src = ctx.getImageData(0, 0, image.width, image.height).data;
  const lut = Float32Array.from({ length: 256 }, (_, i) => decode ? srgbToLinear(i / 255) : i / 255);
  const { width, height } = image;
  const data = new Float32Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    const row = flipY ? height - 1 - y : y;
    for (let x = 0; x < width * 4; x++) {
      const b = src[row * width * 4 + x];
      data[y * width * 4 + x] = x % 4 === 3 ? b / 255 : lut[b];
    }
  }
  return { width, height, data };
}

function halve({ width, height, data }) {
  const w = Math.max(1, width >> 1), h = Math.max(1, height >> 1);
  const sx = width > 1 ? 2 : 1, sy = height > 1 ? 2 : 1;
  const out = new Float32Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) for (let c = 0; c < 4; c++) {
    let s = 0;
    for (let dy = 0; dy < sy; dy++) for (let dx = 0; dx < sx; dx++) {
      s += data[((y * sy + dy) * width + x * sx + dx) * 4 + c];
    }
    out[(y * w + x) * 4 + c] = s / (sx * sy);
  }
  return { width: w, height: h, data: out };
}

function resample({ width, height, data }, w, h) {
  const out = new Float32Array(w * h * 4);
  const at = (x, y, c) => data[((((y % height) + height) % height) * width + (((x % width) + width) % width)) * 4 + c];
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const fx = (x + 0.5) * width / w - 0.5, fy = (y + 0.5) * height / h - 0.5;
    const x0 = Math.floor(fx), y0 = Math.floor(fy), tx = fx - x0, ty = fy - y0;
    for (let c = 0; c < 4; c++) {
      out[(y * w + x) * 4 + c] = (at(x0, y0, c) * (1 - tx) + at(x0 + 1, y0, c) * tx) * (1 - ty) +
        (at(x0, y0 + 1, c) * (1 - tx) + at(x0 + 1, y0 + 1, c) * tx) * ty;
    }
  }
  return { width: w, height: h, data: out };
}

// ----------------------------------------------------------------------------- scenes

function base64Bytes(text) {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out.buffer;
}

/** A scene (course 4.2's Scene.onDrawFrame) from the data `shadergen web` writes:
 *  {scene: {camera, lights, objects, meshes, textures, background}, pairs, meshes, textures}. */
export class Scene {
  constructor(gl, scene, objects, options = {}) {
    this.gl = gl;
    this.name = scene.name;
    this.camera = { ...scene.camera };
    this.background = scene.background;
    this.lights = scene.lights;
    this.objects = objects;
    this.options = options;
  }

  static async create(gl, data, options = {}) {
    const scene = data.scene;
    const images = await Promise.all(data.textures.map(loadImage));
    const meshes = {};
    for (const [id, layout] of Object.entries(scene.meshes)) {
      meshes[id] = Mesh.fromBinary(layout.name, layout, base64Bytes(data.meshes[id]));
    }
    const textures = new Map();
    const objects = scene.objects.map((obj) => {
      const pair = data.pairs[obj.pair];
      const values = { ...obj.material };
      for (const [i, spec] of (pair.manifest.textures || []).entries()) {
        const field = pair.manifest.uniforms.find((u) => u.feed.how === "texture" && u.feed.texture === i).feed.field;
        const image = values[field];
        const key = `${image}\u0000${JSON.stringify(spec)}`;
        if (!textures.has(key)) textures.set(key, new Texture(gl, images[image], spec, options));
        values[field] = textures.get(key);
      }
      return { name: obj.name, mesh: meshes[obj.mesh], matM: Float64Array.from(obj.matM),
               material: new Material(gl, pair, values, options) };
    });
    const out = new Scene(gl, scene, objects, options);
    out.textures = [...textures.values()];
    out.meshes = Object.values(meshes);
    return out;
  }

  viewMatrix() { return lookAt(this.camera.position, this.camera.look_at, this.camera.up); }
  projectionMatrix(aspect) {
    const c = this.camera;
    return perspective(c.fov, aspect, c.near, c.far);
  }

  /** One frame into the bound framebuffer: clear, lights into camera space once, objects. */
  draw(aspect) {
    const gl = this.gl, bg = this.background;
    gl.disable(gl.DITHER);
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    const matV = this.viewMatrix(), matP = this.projectionMatrix(aspect);
    const frame = new LightFrame(this.lights, matV, this.options);
    for (const obj of this.objects) {
      obj.material.setLights(frame);
      obj.mesh.draw(obj.material, matP, multiply4(matV, obj.matM));
    }
  }

  release() {
    for (const m of this.meshes) m.release();
    for (const t of this.textures) t.release();
  }
}
