// The one-module runtime that `shadergen web` inlines (shadergen/web/bundle.py) against
// the modules it is made of: the same exports, and the same functions in effect.
// tests/web/test_node_units.py writes the bundle and passes its path in SHADERGEN_BUNDLE.
import { test } from "node:test";
import assert from "node:assert/strict";

import * as modules from "../../../shadergen/web/shadergen.js";

const path = process.env.SHADERGEN_BUNDLE;

test("the bundle exports what the index does", { skip: !path && "SHADERGEN_BUNDLE not set" }, async () => {
  const bundled = await import(path);
  assert.deepEqual(Object.keys(bundled).sort(), Object.keys(modules).sort());
  assert.equal(bundled.MANIFEST_VERSION, modules.MANIFEST_VERSION);
  const m = bundled.lookAt([1, 2, 3], [0, 0, 0], [0, 1, 0]);
  assert.deepEqual([...m], [...modules.lookAt([1, 2, 3], [0, 0, 0], [0, 1, 0])]);
  assert.equal(bundled.evaluateExpression("max(a, 2) * 3", { a: 1 }), 6);
  assert.throws(() => new bundled.Mesh({ positions: [0, 0, 0], indices: [0, 0, 1] }), /indices\[2\] is 1/);
});
