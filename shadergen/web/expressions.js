// expressions.js: the evaluator of the manifest's expression grammar, by which derived
// values (a spot's cone, a BRDF's precomputed term) are computed from their inputs
// (docs/manifest.md). A parser that builds closures: no eval, no Function. It is the
// parser of shadergen/expressions.py, token for token and message for message
// (tests/web/test_node_units.py compares them), with the same limits: a formula is at
// most MAX_LENGTH characters and MAX_DEPTH levels of parentheses, signs and calls.

const FUNCTIONS = {
  cos: [1, Math.cos], sin: [1, Math.sin], sqrt: [1, Math.sqrt],
  radians: [1, (x) => x * (Math.PI / 180)],
  max: [2, Math.max], min: [2, Math.min],
};
const MAX_LENGTH = 1000;
const MAX_DEPTH = 32;
const SHOWN = 60; // the longest part of an expression a message echoes
const quote = (text) => JSON.stringify(text.length <= SHOWN ? text : text.slice(0, SHOWN) + "...");
const TOKEN = /[ \t\n\r]+|(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_][A-Za-z_0-9]*)|([-+*/(),])/y;

/**
 * Compile one expression of the manifest's grammar (numbers, input names, + - * /,
 * parentheses, cos sin radians max min sqrt) into a function of {name: number}.
 * A recursive-descent parser builds closures: nothing is handed to eval or Function.
 */
export function compileExpression(text, inputs) {
  if (typeof text !== "string") throw new Error(`expression ${JSON.stringify(text)} is not text`);
  if (text.length > MAX_LENGTH) {
    throw new Error(`expression ${quote(text)} is ${text.length} characters long: a formula has at most ${MAX_LENGTH}`);
  }
  const tokens = [];
  for (let i = 0; i < text.length;) {
    TOKEN.lastIndex = i;
    const m = TOKEN.exec(text);
    if (!m) throw new Error(`expression ${quote(text)}: unexpected ${JSON.stringify(text[i])} at ${i}`);
    i = TOKEN.lastIndex;
    if (m[1] !== undefined) tokens.push({ kind: "number", value: Number(m[1]), text: m[1] });
    else if (m[2] !== undefined) tokens.push({ kind: "name", value: m[2], text: m[2] });
    else if (m[3] !== undefined) tokens.push({ kind: m[3], text: m[3] });
  }
  let at = 0, depth = 0;
  const fail = (why) => { throw new Error(`expression ${quote(text)}: ${why}`); };
  const peek = () => tokens[at] || { kind: "end" };
  const take = (kind) => {
    if (peek().kind !== kind) fail(`expected ${kind === "end" ? "the end" : `'${kind}'`}, found ${peek().kind === "end" ? "the end" : `'${peek().text}'`}`);
    return tokens[at++];
  };
  const nest = () => { if (++depth > MAX_DEPTH) fail(`nests deeper than ${MAX_DEPTH} levels`); };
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
    if (peek().kind === "-") { at++; nest(); const x = unary(); depth--; return (v) => -x(v); }
    if (peek().kind === "+") { at++; nest(); const x = unary(); depth--; return x; }
    return primary();
  };
  const primary = () => {
    const t = peek();
    if (t.kind === "number") { at++; const x = t.value; return () => x; }
    if (t.kind === "(") { at++; nest(); const x = sum(); take(")"); depth--; return x; }
    if (t.kind !== "name") fail(t.kind === "end" ? "ends too soon" : `unexpected '${t.kind}'`);
    at++;
    if (peek().kind === "(") {
      if (!Object.hasOwn(FUNCTIONS, t.value)) fail(`'${t.value}' is not one of ${Object.keys(FUNCTIONS).join(", ")}`);
      const [arity, fn] = FUNCTIONS[t.value];
      take("(");
      nest();
      const args = [sum()];
      while (peek().kind === ",") { at++; args.push(sum()); }
      take(")");
      depth--;
      if (arity === 1 ? args.length !== 1 : args.length < 2) fail(`${t.value} takes ${arity === 1 ? "1 argument" : "2 or more arguments"}`);
      return (v) => fn(...args.map((a) => a(v)));
    }
    if (!inputs.includes(t.value)) fail(`'${t.value}' is not an input (${inputs.join(", ")})`);
    const name = t.value;
    return (v) => {
      const x = v[name];
      if (typeof x !== "number") throw new Error(`expression ${quote(text)}: input '${name}' has no number`);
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
