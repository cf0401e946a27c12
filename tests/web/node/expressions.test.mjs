// The runtime's evaluator of the manifest's expression grammar
// (shadergen/web/expressions.js) under Node's own test runner. tests/web/test_node_units.py
// also compares it with the Python evaluator, case by case.
import { test } from "node:test";
import assert from "node:assert/strict";

import { compileExpression, evaluateExpression, derivedValue } from "../../../shadergen/web/expressions.js";

test("precedence, associativity and unary signs", () => {
  assert.equal(evaluateExpression("a - b - c", { a: 1, b: 2, c: 3 }), -4);
  assert.equal(evaluateExpression("a / b / c", { a: 8, b: 2, c: 2 }), 2);
  assert.equal(evaluateExpression("1 + 2 * 3", {}), 7);
  assert.equal(evaluateExpression("(1 + 2) * 3", {}), 9);
  assert.equal(evaluateExpression("-a * -b + +c", { a: 1.5, b: 2, c: 0.25 }), 3.25);
  assert.equal(evaluateExpression("2.5e-3 * (a + .5) - 1E2", { a: 3.5 }), 0.01 - 100);
  assert.ok(Object.is(evaluateExpression("((a))", { a: -0 }), -0));
});

test("the functions and their arities", () => {
  assert.equal(evaluateExpression("max(a, b, 9)", { a: 1, b: 12 }), 12);
  assert.equal(evaluateExpression("min(a, b)", { a: 1, b: 12 }), 1);
  assert.equal(evaluateExpression("sqrt(16)", {}), 4);
  assert.equal(evaluateExpression("cos(radians(a))", { a: 0 }), 1);
  assert.equal(evaluateExpression("radians(180)", {}), Math.PI);
  assert.throws(() => compileExpression("max(1)", []), /max takes 2 or more arguments/);
  assert.throws(() => compileExpression("cos(1, 2)", []), /cos takes 1 argument/);
  assert.throws(() => compileExpression("tan(1)", []), /'tan' is not one of cos, sin, sqrt, radians, max, min/);
});

const REFUSED = ["eval(1)", "alert(1)", "a.b", "a ** 2", "a[0]", "a = 1", "constructor",
  "__proto__", "toString(1)", "1 +", "(1", "1)", "1 2", "max(1)", "cos(1, 2)",
  "'1'", "a ? 1 : 2", "1;2", "", "Math.PI"];

test("what is not the grammar is refused, naming the expression", () => {
  for (const text of REFUSED) {
    assert.throws(() => compileExpression(text, ["a"]), (e) => e.message.startsWith(`expression ${JSON.stringify(text)}`), text);
  }
  assert.throws(() => compileExpression(1, []), /expression 1 is not text/);
  assert.throws(() => evaluateExpression("a + b", { a: 1, b: "2" }), /input 'b' has no number/);
});

test("derivedValue: each component, compiled once, finite", () => {
  const feed = { field: "cone", inputs: ["lo", "hi"], components: ["hi - lo", "1 / (hi - lo)"] };
  assert.deepEqual(derivedValue(feed, { lo: 1, hi: 3 }), [2, 0.5]);
  assert.deepEqual(derivedValue(feed, { lo: 0, hi: 4 }), [4, 0.25]);
  assert.throws(() => derivedValue(feed, { lo: 2, hi: 2 }), /derived cone: 1 \/ \(hi - lo\) is not finite/);
});

test("a formula is at most 1000 characters and 32 levels deep, refused in one line", () => {
  const long = Array(6000).fill("a").join("+");
  assert.throws(() => compileExpression(long, ["a"]), /^Error: expression "a\+a\+.*\.\.\." is 11999 characters long: a formula has at most 1000$/);
  for (const deep of ["(".repeat(33) + "a" + ")".repeat(33), "-".repeat(33) + "a", "sqrt(".repeat(33) + "a" + ")".repeat(33)]) {
    assert.throws(() => compileExpression(deep, ["a"]), /nests deeper than 32 levels$/, deep);
  }
  assert.equal(evaluateExpression("(".repeat(32) + "a" + ")".repeat(32), { a: 2 }), 2);
  assert.equal(evaluateExpression("-".repeat(32) + "a", { a: 2 }), 2);
  assert.equal(evaluateExpression(Array(400).fill("a").join("+"), { a: 1 }), 400);
});
