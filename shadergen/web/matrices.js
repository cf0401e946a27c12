// matrices.js: the matrices a frame needs, column-major Float64Array (as gl-matrix lays
// them out): matP, matV, matVM, matN, and points, directions and vectors moved by them.

import { shown, finiteNumbers } from "./checks.js";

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
