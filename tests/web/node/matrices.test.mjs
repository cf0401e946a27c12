// The runtime's matrix helpers (shadergen/web/matrices.js) under Node's own test runner:
// column-major layout, the course's matP, matV and matN, and the errors a caller gets.
import { test } from "node:test";
import assert from "node:assert/strict";

import {
  identity4, multiply4, transpose, perspective, normalize3, lookAt, mat3Of, normalMatrix,
  transformPoint, transformDirection, transformVector,
} from "../../../shadergen/web/matrices.js";

const close = (got, want, tol = 1e-12) => {
  assert.equal(got.length, want.length);
  for (let i = 0; i < want.length; i++) assert.ok(Math.abs(got[i] - want[i]) <= tol, `[${i}] ${got[i]} != ${want[i]}`);
};
// a column-major 4x4 from its rows, as one writes a matrix on paper
const rows4 = (r) => Float64Array.from({ length: 16 }, (_, k) => r[k % 4][Math.floor(k / 4)]);

test("identity4 and multiply4 are column-major", () => {
  const a = rows4([[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [0, 0, 0, 1]]);
  const b = rows4([[2, 0, 0, 1], [0, 3, 0, 2], [0, 0, 4, 3], [0, 0, 0, 1]]);
  close(multiply4(identity4(), a), a);
  close(multiply4(a, identity4()), a);
  // (a * b)[row 0] = (1*2, 2*3, 3*4, 1*1 + 2*2 + 3*3 + 4)
  close(multiply4(a, b), rows4([[2, 6, 12, 18], [10, 18, 28, 46], [18, 30, 44, 74], [0, 0, 0, 1]]));
  assert.equal(a[1], 5); // column 0, row 1
});

test("transpose of a 3x3 and a 4x4", () => {
  const m = Float64Array.from({ length: 9 }, (_, i) => i);
  close(transpose(m), [0, 3, 6, 1, 4, 7, 2, 5, 8]);
  const a = Float64Array.from({ length: 16 }, (_, i) => i);
  close(transpose(transpose(a)), a);
  assert.equal(transpose(a)[1], 4);
});

test("perspective is gluPerspective's matrix", () => {
  const m = perspective(90, 2, 1, 3);
  close(m, [0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0], 1e-15);
  for (const [args, part] of [[[0, 1, 1, 2], "fovY is 0"], [[180, 1, 1, 2], "fovY is 180"],
    [[60, -1, 1, 2], "aspect is -1"], [[60, 1, 2, 2], "near = 2, far = 2"],
    [[60, 1, 0, 2], "near = 0"], [["60", 1, 1, 2], 'fovY is "60"'], [[NaN, 1, 1, 2], "fovY is NaN"]]) {
    assert.throws(() => perspective(...args), (e) => e.message.includes(part), part);
  }
});

test("lookAt moves the eye to the origin, looking down -z", () => {
  const eye = [3, 4, 5], target = [1, 0, -1];
  const m = lookAt(eye, target, [0, 1, 0]);
  close(transformPoint(m, eye), [0, 0, 0]);
  const d = Math.hypot(2, 4, 6);
  close(transformPoint(m, target), [0, 0, -d]);
  close(transformDirection(m, [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]]), [0, 0, -1]);
  const r = mat3Of(m); // a rotation: its columns orthonormal
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    const dot = r[i * 3] * r[j * 3] + r[i * 3 + 1] * r[j * 3 + 1] + r[i * 3 + 2] * r[j * 3 + 2];
    assert.ok(Math.abs(dot - (i === j ? 1 : 0)) < 1e-12);
  }
  assert.throws(() => lookAt([1, 1, 1], [1, 1, 1], [0, 1, 0]), /looks nowhere/);
  assert.throws(() => lookAt([0, 0, 1], [0, 0, 0], [0, 0, 2]), /parallel to its view direction/);
  assert.throws(() => lookAt([0, NaN, 1], [0, 0, 0], [0, 1, 0]), /lookAt: eye is \[0, NaN, 1\], not 3 finite numbers/);
});

test("normalMatrix is the inverse transpose of the upper-left 3x3", () => {
  const m = rows4([[2, 1, 0, 5], [0, 3, 1, -1], [1, 0, 4, 2], [0, 0, 0, 1]]);
  const a = mat3Of(m), n = normalMatrix(m);
  // a^T * n = I (n = inverse(a)^T), column-major 3x3
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += a[r * 3 + k] * n[c * 3 + k];
    assert.ok(Math.abs(s - (r === c ? 1 : 0)) < 1e-12, `${r},${c}: ${s}`);
  }
  assert.ok(!normalMatrix(rows4([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])).every(Number.isFinite));
});

test("points, directions and vectors move as the course says", () => {
  const m = rows4([[0, -2, 0, 1], [2, 0, 0, 2], [0, 0, 2, 3], [0, 0, 0, 1]]);
  close(transformPoint(m, [1, 0, 0]), [1, 4, 3]);
  close(transformVector(m, [1, 0, 0]), [0, 2, 0]);
  close(transformDirection(m, [1, 0, 0]), [0, 1, 0]);
  close(normalize3([3, 0, 4]), [0.6, 0, 0.8]);
});
