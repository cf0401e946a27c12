// checks.js: what every public function of the runtime checks a caller's value against,
// and the few facts about a context and the options that several modules read.
// Nothing here is public (shadergen.js does not re-export it).

/** A value a caller gave, short, for an error message: "red", [1, NaN], Float32Array(2) [1, 0]. */
export function shown(v) {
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

export function isArrayLike(v) {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** The largest float32: a uniform past it reaches the GPU as Infinity. */
export const FLOAT32_MAX = 3.4028234663852886e38;

/** `v` if it is an array or typed array of `n` finite numbers, else an Error naming `what`. */
export function finiteNumbers(v, n, what) {
  if (!isArrayLike(v) || v.length !== n || !Array.prototype.every.call(v, (x) => typeof x === "number" && Number.isFinite(x))) {
    throw new Error(`${what} is ${shown(v)}, not ${n} finite numbers`);
  }
  return v;
}

export function need(value, what) {
  if (value === undefined || value === null) throw new Error(`${what} is missing`);
  return value;
}

export function isWebGL2(gl) {
  return typeof WebGL2RenderingContext !== "undefined" && gl instanceof WebGL2RenderingContext;
}

/** The debugSabotage switches of a Material, LightFrame or Texture's options (tests only). */
export function sabotageSet(options) {
  const s = options?.debugSabotage;
  return new Set(s ? (Array.isArray(s) ? s : [s]) : []);
}
