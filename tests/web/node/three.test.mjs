// The three.js bridge's conversion of three.js lights into the pair's (shadergen/web/three.js):
// with npm's three.js (tests/web/npm, pinned), in Node: no WebGL is needed for the scene graph.
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync } from "node:fs";

import { threeLights, threeGeometry } from "../../../shadergen/web/three.js";

const THREE_URL = new URL("../npm/node_modules/three/build/three.module.js", import.meta.url);
const THREE = existsSync(THREE_URL) ? await import(THREE_URL) : null;
const skip = !THREE && "three is not installed in tests/web/npm (npm ci there)";
const close = (a, b) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) < 1e-12, `${a} != ${b}`));

test("three.js lights become the pair's, in world space", { skip }, () => {
  const scene = new THREE.Scene();
  const group = new THREE.Group();
  group.position.set(0, 1, 0); // a light's world position counts its parents (traversed first)
  scene.add(group);
  scene.add(new THREE.AmbientLight(new THREE.Color().setRGB(0.1, 0.2, 0.3, THREE.LinearSRGBColorSpace), 0.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(0, 4, 3); // its target at the origin
  scene.add(sun);
  const bulb = new THREE.PointLight(0xffffff, 3, 5, 2);
  bulb.position.set(1, 0, 0);
  group.add(bulb);
  scene.add(new THREE.PointLight(0xffffff, 1, 0, 2));
  const spot = new THREE.SpotLight(0xffffff, 4, 0, Math.PI / 6, 0.25, 2);
  spot.position.set(0, 3, 0);
  spot.target.position.set(0, 0, 1);
  scene.add(spot, spot.target);
  const hidden = new THREE.PointLight(0xffffff, 1);
  hidden.visible = false;
  scene.add(hidden);
  scene.updateMatrixWorld();
  const lights = threeLights(scene);
  assert.deepEqual(lights.map((l) => l.kind), ["positional_windowed", "ambient", "directional", "positional", "spot"]);
  close(lights[1].params.color, [0.05, 0.1, 0.15]);
  close(lights[2].params.direction, [0, 4, 3]);
  close(lights[2].params.color, [2, 2, 2]);
  close(lights[0].params.position, [1, 1, 0]);
  assert.equal(lights[0].params.range, 5);
  assert.equal(lights[3].params.range, undefined);
  close(lights[4].params.direction, [0, -3, 1]);
  close([lights[4].params.angle_max, lights[4].params.angle_min], [30, 22.5]);
  close(threeLights(scene, { intensityScale: 0.5 })[4].params.color, [2, 2, 2]);
});

test("what a pair cannot draw is refused, naming the light", { skip }, () => {
  const scene = new THREE.Scene();
  const light = new THREE.PointLight(0xffffff, 1, 0, 1);
  light.name = "lamp";
  scene.add(light);
  assert.throws(() => threeLights(scene), /^Error: PointLight "lamp": decay is 1; a pair's point and spot lights fall as 1 \/ d\^2 \(decay 2\)$/);
  light.decay = 2;
  scene.add(new THREE.HemisphereLight());
  assert.throws(() => threeLights(scene), /HemisphereLight "": a HemisphereLight is not a light shadergen's pairs have/);
  assert.throws(() => threeLights({}), /threeLights: scene is an object \{\}, not a THREE.Scene/);
});

test("a geometry gets the pair's attribute names as aliases of three's", { skip }, () => {
  const pair = { vertex: "#version 300 es\n", fragment: "#version 300 es\n", manifest: { manifest_version: 2, name: "p", attributes: [
    { name: "aPosition", type: "vec3", mesh: "positions", meaning: "vertex position" },
    { name: "aNormal", type: "vec3", mesh: "normals", meaning: "vertex normal" }] } };
  const geometry = new THREE.SphereGeometry(1, 8, 4);
  threeGeometry(pair, geometry);
  assert.equal(geometry.getAttribute("aPosition"), geometry.getAttribute("position"));
  assert.equal(geometry.getAttribute("aNormal"), geometry.getAttribute("normal"));
  const bare = new THREE.BufferGeometry();
  bare.setAttribute("position", new THREE.BufferAttribute(new Float32Array(9), 3));
  assert.throws(() => threeGeometry(pair, bare), /geometry "" has no normal attribute, which aNormal \(vertex normal\) reads/);
});

// threeMaterial's pair-set forms, without WebGL: a draw is three.js calling the material's
// onBeforeRender; the pair it then holds is the one for the scene's light counts.
const fakePair = (lights) => ({
  vertex: "#version 300 es\nvoid main() {}\n", fragment: "#version 300 es\nvoid main() {}\n",
  manifest: { manifest_version: 2, name: `lambert__${Object.entries(lights).map(([k, n]) => k + n).join("+")}`,
              target: "es300", lights, uniforms: [], attributes: [] },
});
function drawWith(material, scene, frame) {
  const camera = new THREE.PerspectiveCamera();
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
  material.onBeforeRender({ info: { render: { frame } } }, scene, camera, mesh.geometry, mesh);
  return material.userData.shadergen.pair;
}

test("a pair set follows the scene's light counts, in each of its forms", { skip }, async () => {
  const { threeMaterial } = await import("../../../shadergen/web/three.js");
  const one = fakePair({ directional: 1 }), two = fakePair({ directional: 2 });
  const both = fakePair({ ambient: 1, directional: 1 });
  const forms = { array: [one, two, both], object: { a: one, b: two, c: both },
                  function: (counts) => ({ 1: one, 2: two })[counts.directional] && !counts.ambient
                    ? ({ 1: one, 2: two })[counts.directional] : both };
  for (const [form, pairs] of Object.entries(forms)) {
    const scene = new THREE.Scene();
    scene.add(new THREE.DirectionalLight());
    const material = threeMaterial(THREE, pairs, {});
    assert.equal(drawWith(material, scene, 1), one, form);
    const version = material.version;
    scene.add(new THREE.DirectionalLight());
    assert.equal(drawWith(material, scene, 2), two, form);
    assert.ok(material.version > version, `${form}: a new pair is a new program`);
    scene.remove(scene.children[1]);
    scene.add(new THREE.AmbientLight());
    assert.equal(drawWith(material, scene, 3), both, form);
    const still = material.version;
    assert.equal(drawWith(material, scene, 4), both, form);
    assert.equal(material.version, still, `${form}: the same lights compile nothing`);
  }
  // a single pair never switches: the scene's extra light is an error naming both
  const scene = new THREE.Scene();
  scene.add(new THREE.DirectionalLight(), new THREE.AmbientLight());
  assert.throws(() => drawWith(threeMaterial(THREE, one, {}), scene, 1), /pair lambert__directional1 has no ambient light/);
});

test("a pair set that cannot serve the lights is refused, naming them", { skip }, async () => {
  const { threeMaterial } = await import("../../../shadergen/web/three.js");
  const one = fakePair({ directional: 1 }), two = fakePair({ directional: 2 });
  assert.throws(() => threeMaterial(THREE, [one, fakePair({ directional: 1 })], {}),
    /pairs lambert__directional1 and lambert__directional1 both have the lights directional1/);
  assert.throws(() => threeMaterial(THREE, [], {}), /pairs is .*not a pair, a function \(counts\) => pair, or an array or object of pairs/);
  const scene = new THREE.Scene();
  scene.add(new THREE.PointLight());
  assert.throws(() => drawWith(threeMaterial(THREE, [one, two], {}), scene, 1),
    /no pair for the scene's lights positional1 \(the pairs have directional1, directional2\)/);
  assert.throws(() => drawWith(threeMaterial(THREE, () => two, {}), scene, 1),
    /the pair for the scene's lights positional1 is lambert__directional2, whose lights are directional2/);
});
