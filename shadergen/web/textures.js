// textures.js: a manifest's texture made from an image: sRGB decoded by the sampler in
// WebGL2; in WebGL1 by EXT_sRGB, linear floats or linear bytes, with the mip chain
// filtered on the CPU in linear space.

import { shown, isWebGL2, sabotageSet } from "./checks.js";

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
    // a material's sampler may wrap s and t apart (glTF's wrapS, wrapT); a mirrored repeat
    // is drawn as a repeat, as shadergen render draws it (moderngl has no mirrored wrap)
    const wrapOf = (axis) => {
      const w = spec[`wrap_${axis}`] ?? spec.wrap;
      if (!Object.hasOwn(WRAPS, w)) throw new Error(`Texture: spec.wrap_${axis} is ${shown(w)}, not one of ${Object.keys(WRAPS).join(", ")}`);
      return w === "mirrored_repeat" ? "repeat" : w;
    };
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
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl[WRAPS[wrapOf("s")]]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl[WRAPS[wrapOf("t")]]);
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
