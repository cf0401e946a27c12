// scenes.js: a Scene from the data `shadergen web` writes: its meshes, textures and
// materials made once, then each frame drawn from the camera with the lights moved
// into camera space once.

import { multiply4, lookAt, perspective } from "./matrices.js";
import { Mesh, Material } from "./mesh_material.js";
import { LightFrame } from "./lights.js";
import { loadImage, Texture } from "./textures.js";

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
    // the output stage's exposure (a uniform; setExposure of output.js changes it), the
    // stage, and the background's linear colour it is cleared through
    this.exposure = scene.output?.exposure ?? 1;
    this.output = scene.output ?? null;
    this.linearBackground = scene.background_linear ?? null;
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
        // the object's sampler for this texture (glTF's), over the manifest's default
        const sampled = { ...spec, ...(obj.material.sampling?.[field] || {}) };
        const key = `${image}\u0000${JSON.stringify(sampled)}`;
        if (!textures.has(key)) textures.set(key, new Texture(gl, images[image], sampled, options));
        values[field] = textures.get(key);
      }
      return { name: obj.name, mesh: meshes[obj.mesh], matM: Float64Array.from(obj.matM),
               cullBack: Boolean(obj.cull_back), blend: Boolean(obj.blend), centre: obj.centre ?? null,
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
    for (const obj of drawOrder(this.objects, matV)) {
      cull(gl, obj);
      blending(gl, obj);
      obj.material.setLights(frame);
      obj.material.exposure = this.exposure;
      obj.mesh.draw(obj.material, matP, multiply4(matV, obj.matM));
    }
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.BLEND);
    gl.depthMask(true);
  }

  release() {
    for (const m of this.meshes) m.release();
    for (const t of this.textures) t.release();
  }
}

/** The opaque and masked objects as given, then the blended ones back to front by the
 *  camera-space depth of their bounds' centre (shadergen/runtime/frame.py's order). */
function drawOrder(objects, matV) {
  const depth = (obj) => {
    const m = multiply4(matV, obj.matM), c = obj.centre;
    return m[2] * c[0] + m[6] * c[1] + m[10] * c[2] + m[14];
  };
  const blended = objects.filter((o) => o.blend);
  if (!blended.length) return objects;
  const keyed = blended.map((o, i) => [depth(o), i, o]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  return [...objects.filter((o) => !o.blend), ...keyed.map((k) => k[2])];
}

/** A blended object over what is drawn (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, depth tested, not
 *  written); else no blending. */
function blending(gl, obj) {
  if (obj.blend) {
    gl.enable(gl.BLEND);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
  } else {
    gl.disable(gl.BLEND);
    gl.depthMask(true);
  }
}

/** Back faces culled for an object that asks (a glTF material that is not doubleSided);
 *  a mirroring matM (negative determinant) makes its front faces clockwise. */
function cull(gl, obj) {
  if (!obj.cullBack) { gl.disable(gl.CULL_FACE); return; }
  const m = obj.matM;  // column-major
  const det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2])
    + m[8] * (m[1] * m[6] - m[5] * m[2]);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  gl.frontFace(det < 0 ? gl.CW : gl.CCW);
}
