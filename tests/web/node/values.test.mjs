// A material's values in the two shapes values.js takes (flat, as a scene file and
// --param name them; nested, as scene.json has them), and the error a wrong shape gets:
// the shape the pair takes, in its manifest's names.
import { test } from "node:test";
import assert from "node:assert/strict";

import { materialShape, materialValue } from "../../../shadergen/web/values.js";

const uniform = (name, type, feed, meaning) => ({ name, type, feed: { source: "material", ...feed }, meaning });
const MANIFEST = {
  name: "oren_nayar+blinn_phong__directional1__es300",
  uniforms: [
    uniform("uKd", "vec3", { field: "kd", how: "colour" }, "diffuse colour Kd (linear RGB)"),
    uniform("uOrenNayarSigma2", "float", { term: "diffuse", model: "oren_nayar", field: "sigma2", how: "value" }, "roughness sigma^2 (0: Lambert)"),
    uniform("uBlinnPhongNs", "float", { term: "specular", model: "blinn_phong", field: "ns", how: "value" }, "shininess exponent"),
    uniform("uHalf", "float", { term: "specular", model: "blinn_phong", field: "half", how: "derived", inputs: ["ns"], components: ["ns / 2"] }, "half ns"),
  ],
};
const value = (values, name) => materialValue(MANIFEST, values, MANIFEST.uniforms.find((u) => u.name === name));

test("flat values, with the names of a scene file", () => {
  const flat = { kd: [0.8, 0.2, 0.1], sigma2: 0.3, ns: 64 };
  assert.deepEqual(value(flat, "uKd"), [0.8, 0.2, 0.1]);
  assert.equal(value(flat, "uOrenNayarSigma2"), 0.3);
  assert.equal(value(flat, "uBlinnPhongNs"), 64);
  assert.deepEqual([...value(flat, "uHalf")], [32]);
  assert.equal(value({ ...flat, diffuse: "oren_nayar" }, "uOrenNayarSigma2"), 0.3);
});

test("nested values, as scene.json has them, still work", () => {
  const nested = { kd: [1, 1, 1], diffuse: { model: "oren_nayar", params: { sigma2: 0.6 } },
                   specular: { model: "blinn_phong", options: {}, params: { ns: 8 } } };
  assert.equal(value(nested, "uOrenNayarSigma2"), 0.6);
  assert.equal(value(nested, "uBlinnPhongNs"), 8);
  assert.deepEqual([...value(nested, "uHalf")], [4]);
});

test("a wrong shape is refused with the shape the pair takes", () => {
  const shape = materialShape(MANIFEST);
  assert.equal(shape, "{kd: [r, g, b] (diffuse colour Kd (linear RGB)), sigma2: number (oren_nayar: roughness sigma^2 (0: Lambert)), "
    + "ns: number (blinn_phong: shininess exponent)}");
  assert.throws(() => value({ kd: [1, 1, 1], roughness: 0.3 }, "uOrenNayarSigma2"), (e) =>
    e.message.startsWith("uOrenNayarSigma2: the material has no sigma2; pair oren_nayar+blinn_phong__directional1__es300 takes {kd: [r, g, b]")
    && e.message.includes("sigma2: number (oren_nayar: roughness sigma^2") && e.message.endsWith("the material has {kd, roughness}"));
  assert.throws(() => value({ diffuse: { model: "oren_nayar", params: {} } }, "uOrenNayarSigma2"),
    /Error: uOrenNayarSigma2: the material's diffuse.params has no sigma2; pair .* takes \{kd: /);
  assert.throws(() => value({ shininess: 3 }, "uHalf"), /Error: uHalf: the material has no ns; .* the material has \{shininess\}$/);
  assert.throws(() => value({ sigma2: 0.3, diffuse: "lambert" }, "uOrenNayarSigma2"), /the material's diffuse is lambert, the pair's is oren_nayar/);
  assert.throws(() => value({ diffuse: { model: "lambert", params: {} } }, "uOrenNayarSigma2"), /the material's diffuse is lambert, the pair's is oren_nayar/);
  assert.throws(() => value({ diffuse: 3 }, "uOrenNayarSigma2"), /the material's diffuse is 3, not "oren_nayar" or \{model: "oren_nayar", params\}/);
  assert.throws(() => value({ sigma2: "0.3" }, "uOrenNayarSigma2"), /uOrenNayarSigma2: oren_nayar.sigma2 is "0.3", not a finite number/);
});

test("a term's own table, as a scene file's specular_params = { ns = 64 }", () => {
  const values = { kd: [1, 1, 1], sigma2: 0.3, specular_params: { ns: 50 } };
  assert.equal(value(values, "uBlinnPhongNs"), 50);
  assert.deepEqual([...value(values, "uHalf")], [25]);
  assert.equal(value(values, "uOrenNayarSigma2"), 0.3);  // no diffuse_params: flat
  assert.equal(value({ ns: 8, diffuse_params: { sigma2: 0.2 } }, "uBlinnPhongNs"), 8);
  assert.throws(() => value({ ns: 8, specular_params: { ns: 9 } }, "uBlinnPhongNs"), /gives ns twice, as ns and in specular_params/);
  assert.throws(() => value({ specular_params: 3 }, "uBlinnPhongNs"), /specular_params is 3, not a table of the blinn_phong term's values/);
});
