// The page `shadergen web` writes: the scene of data.js drawn by shadergen.js, with orbit
// (drag) and zoom (wheel). Options come from the query string, e.g.
// index.html?size=160x120&antialias=0 (a fixed drawing size, no multisampling).
// window.shadergenPage is for scripts and tests: ready (a promise), draw(), readPixels().

const DATA = globalThis.SHADERGEN_DATA;

function queryOptions() {
  const q = new URLSearchParams(location.search);
  const out = {};
  if (q.has("size")) {
    const [w, h] = q.get("size").toLowerCase().split("x").map(Number);
    if (w >= 1 && h >= 1) out.size = [w, h];
  }
  if (q.has("antialias")) out.antialias = !["0", "false", "no"].includes(q.get("antialias"));
  if (q.has("textures")) out.textureMode = q.get("textures");
  if (q.has("sabotage")) out.debugSabotage = q.get("sabotage").split(",").filter(Boolean);
  return out;
}

/** Orbit about the camera's look_at point, around its up axis; the scene's own camera
 *  is used unchanged until the first drag or wheel. */
class Orbit {
  constructor(camera) {
    this.camera = camera;
    this.home = { ...camera };
    const up = normalize3(camera.up);
    const offset = camera.position.map((p, i) => p - camera.look_at[i]);
    const along = offset[0] * up[0] + offset[1] * up[1] + offset[2] * up[2];
    const flat = offset.map((o, i) => o - along * up[i]);
    this.radius = Math.hypot(...offset);
    this.basis = { up, h1: normalize3(flat) };
    const h1 = this.basis.h1;
    this.basis.h2 = [up[1] * h1[2] - up[2] * h1[1], up[2] * h1[0] - up[0] * h1[2], up[0] * h1[1] - up[1] * h1[0]];
    this.azimuth = 0;
    this.elevation = this.elevation0 = Math.atan2(along, Math.hypot(...flat));
    this.distance = this.radius;
  }

  move(dAzimuth, dElevation, zoom) {
    const limit = Math.PI / 2 - 0.01;
    this.azimuth += dAzimuth;
    this.elevation = Math.min(limit, Math.max(-limit, this.elevation + dElevation));
    this.distance = Math.min(this.radius * 20, Math.max(this.radius * 0.05, this.distance * zoom));
    const { up, h1, h2 } = this.basis;
    const ce = Math.cos(this.elevation), se = Math.sin(this.elevation);
    const ca = Math.cos(this.azimuth), sa = Math.sin(this.azimuth);
    this.camera.position = [0, 1, 2].map((i) => this.camera.look_at[i] +
      this.distance * (ce * (ca * h1[i] + sa * h2[i]) + se * up[i]));
  }

  reset() {
    Object.assign(this.camera, this.home);
    this.azimuth = 0;
    this.elevation = this.elevation0;
    this.distance = this.radius;
  }
}

class Page {
  constructor() {
    this.canvas = document.getElementById("view");
    this.info = document.getElementById("info");
    this.error = null;
  }

  async start(options = {}) {
    this.options = options;
    const webgl2 = DATA.scene.target === "es300";
    const attributes = { antialias: options.antialias ?? true, depth: true, alpha: false,
                         premultipliedAlpha: false, preserveDrawingBuffer: false };
    const gl = this.canvas.getContext(webgl2 ? "webgl2" : "webgl", attributes);
    if (!gl) throw new Error(`this browser has no ${webgl2 ? "WebGL2" : "WebGL"} (the pairs are ${DATA.scene.target})`);
    this.gl = gl;
    this.scene = await Scene.create(gl, DATA, options);
    this.orbit = new Orbit(this.scene.camera);
    this._listen();
    this.resize();
    this.draw();
    const modes = [...new Set(this.scene.textures.map((t) => t.mode))];
    this.info.textContent = `${DATA.scene.name}: ${DATA.scene.objects.length} objects, ` +
      `${programCount(gl)} programs, ${webgl2 ? "WebGL2" : "WebGL1"} (${DATA.scene.target}` +
      `${DATA.scene.light_loops ? `, lights as ${DATA.scene.light_forms.join(" and ")}` : ""})${modes.length ? `, textures ${modes.join(", ")}` : ""}` +
      " · drag to orbit, wheel to zoom, double-click to reset";
  }

  resize() {
    const c = this.canvas, size = this.options.size;
    if (size) {
      [c.width, c.height] = size;
      c.style.width = `${size[0]}px`;
      c.style.height = `${size[1]}px`;
    } else {
      const dpr = window.devicePixelRatio || 1;
      c.width = Math.max(1, Math.round(c.clientWidth * dpr));
      c.height = Math.max(1, Math.round(c.clientHeight * dpr));
    }
  }

  draw() {
    const gl = this.gl;
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    this.scene.draw(gl.drawingBufferWidth / gl.drawingBufferHeight);
  }

  /** Draw a frame and read it back: {width, height, rgba (base64, first row at the bottom)}. */
  readPixels() {
    this.draw();
    const gl = this.gl, w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let text = "";
    for (let i = 0; i < px.length; i += 0x8000) text += String.fromCharCode(...px.subarray(i, i + 0x8000));
    return { width: w, height: h, rgba: btoa(text) };
  }

  /** What the runtime made: programs, each mesh's buffers, the texture modes. */
  stats() {
    return { programs: programCount(this.gl),
             buffers: Object.fromEntries(this.scene.meshes.map((m) => [m.name, m.buffersCreated])),
             textures: this.scene.textures.map((t) => t.mode) };
  }

  _listen() {
    let last = null, pending = false;
    const redraw = () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => { pending = false; this.draw(); });
    };
    this.canvas.addEventListener("pointerdown", (e) => {
      last = [e.clientX, e.clientY];
      this.canvas.setPointerCapture(e.pointerId);
    });
    this.canvas.addEventListener("pointermove", (e) => {
      if (!last) return;
      this.orbit.move(-(e.clientX - last[0]) * 0.008, (e.clientY - last[1]) * 0.008, 1);
      last = [e.clientX, e.clientY];
      redraw();
    });
    const stop = () => { last = null; };
    this.canvas.addEventListener("pointerup", stop);
    this.canvas.addEventListener("pointercancel", stop);
    this.canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      this.orbit.move(0, 0, Math.exp(Math.max(-100, Math.min(100, e.deltaY)) * 0.002));
      redraw();
    }, { passive: false });
    this.canvas.addEventListener("dblclick", () => { this.orbit.reset(); redraw(); });
    window.addEventListener("resize", () => { this.resize(); redraw(); });
  }
}

const page = new Page();
window.shadergenPage = page;
// the runtime's exports, for the console and for tests (the module is inlined above)
window.shadergenRuntime = { Material, Mesh, Scene, LightFrame, Texture, program, programCount,
  compileExpression, evaluateExpression, derivedValue, identity4, multiply4, transpose,
  perspective, lookAt, mat3Of, normalMatrix, transformPoint, transformDirection, setExposure,
  stageValue };
page.ready = page.start(queryOptions()).catch((err) => {
  page.error = String(err && err.message || err);
  page.info.textContent = `shadergen: ${page.error}`;
  page.info.classList.add("error");
  throw err;
});
