// A typed page of a user of the "shadergen" package (shadergen/web/package.json), checked
// by tsc --noEmit against shadergen.d.ts (tests/web/test_package.py). Each line marked
// as an expected error below must be one: a declaration that accepted anything (any)
// would leave its mark unused, which tsc reports.
import {
  Material, Mesh, LightFrame, Scene, Texture, perspective, lookAt, multiply4, identity4,
  normalMatrix, materialShape, threeMaterial, threeLights, MANIFEST_VERSION,
  type Pair, type Light, type MaterialValues, type ThreeModule, type SceneData,
} from "shadergen";

declare const gl: WebGL2RenderingContext;
declare const pair: Pair;
declare const data: SceneData;
declare const THREE: ThreeModule & { Scene: new () => { traverseVisible(f: (o: unknown) => void): void } };

const version: 2 = MANIFEST_VERSION;
const sphere = new Mesh({ name: "tri", positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], normals: new Float32Array(9), indices: [0, 1, 2] });
const values: MaterialValues = { kd: [0.8, 0.3, 0.2], ks: [0.5, 0.5, 0.5], sigma2: 0.3, ns: 32 };
const material = new Material(gl, pair, values);
material.values = { ...material.values, kd: new Float32Array([1, 1, 1]) };
const lights: Light[] = [{ kind: "directional", params: { direction: [0, 1, 1], color: [1, 1, 1] } }];
const matV = lookAt([0, 0, 3], [0, 0, 0], [0, 1, 0]);
const matP: Float64Array = perspective(45, 4 / 3, 0.1, 100);
material.setLights(new LightFrame(lights, matV));
sphere.draw(material, matP, multiply4(matV, identity4()));
const matN: Float64Array = normalMatrix(matV);
const shape: string = materialShape(pair.manifest);
const created: string[] = sphere.buffersCreated;
Scene.create(gl, data).then((scene: Scene) => { scene.draw(4 / 3); scene.release(); });
declare const image: HTMLImageElement;
const texture = new Texture(gl, image, pair.manifest.textures![0]);
texture.release();
const three = threeMaterial(THREE, pair, values, { intensityScale: 1 });
three.userData.shadergen.setValues({ kd: [1, 0, 0] });
const inThree: Light[] = threeLights(new THREE.Scene());

// @ts-expect-error: a fov is a number of degrees, not text
perspective("45", 1, 0.1, 10);
// @ts-expect-error: a Mesh needs its positions and indices
new Mesh({ positions: [0, 0, 0] });
// @ts-expect-error: draw takes a Material
sphere.draw(values, matP, matV);
// @ts-expect-error: a light is {kind, params}
new LightFrame([{ kind: "ambient" }], matV);
// @ts-expect-error: the manifest is parsed JSON, not text
new Material(gl, { vertex: "", fragment: "", manifest: "{}" }, values);

export { version, matN, shape, created, inThree };
