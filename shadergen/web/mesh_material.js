// mesh_material.js: the course's Mesh and Material. Each draws with the other
// (mesh.draw(material) selects the material; material.select(mesh) links the mesh's
// buffers) and checks it is one, so they share a module rather than import each other.
//
// A Material writes every uniform from its manifest feed: matrices, matN, material
// values (checked once, when given), this frame's lights, textures.

import { shown, isArrayLike, finiteNumbers, need, sabotageSet } from "./checks.js";
import { mat3Of, normalMatrix } from "./matrices.js";
import { program, upload, flat } from "./programs.js";
import { materialValue } from "./values.js";
import { LightFrame } from "./lights.js";
import { Texture } from "./textures.js";
import { outputValue } from "./output.js";

/** Vertex streams (positions, normals, texcoords, texcoords1, colors, tangents, bitangents:
 *  Float32Array) and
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

/** The course's Material: one pair's program and one object's values (docs/manifest.md:
 *  `material` feeds read `values.ka|kd|ks`, a BRDF or quantizer parameter flat as
 *  `values[field]` or nested as `values[term].params[field]` (values.js), and
 *  `values[field]` (a Texture) for a texture). */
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
        fixed.set(u.name, flat([materialValue(this.manifest, values, u)], u, 1));
      }
    }
    this._values = values;
    this._fixed = fixed;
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
      else if (f.source === "output") upload(gl, u, outputValue(this, f), sabotage); // output.js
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
