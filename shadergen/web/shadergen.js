// shadergen.js: the browser runtime of shadergen's GLSL pairs (WebGL2 for es300 pairs,
// WebGL1 for es100 pairs). ES modules with no dependencies and no build step.
//
// It follows the course's shape (IMR 4.1-4.2):
//   * Material: a pair's program and one object's values; select(mesh, matP, matVM)
//     writes every uniform and links the mesh's buffers, deselect() undoes it;
//   * Mesh: vertex streams as typed arrays; a stream's GPU buffer is made on the first
//     select of a program that reads it, once (a Lambert-only draw makes positions and
//     normals and nothing else);
//   * Scene: objects with matM, a camera, lights given in scene space; each frame it
//     moves the lights into camera space once (points matV * (p, 1), directions
//     normalize(mat3(matV) * d)) and computes the derived values.
//
// Every uniform is bound from the pair's manifest (docs/manifest.md, version 2): its
// `feed` says where the value comes from and how; no uniform is recognised by its name.
// Matrices are column-major Float64Array on the CPU (as gl-matrix lays them out) and
// go to uniformMatrix*fv with transpose = false, as float32.
//
// In the package, shadergen/web/shadergen.js is the index of the runtime's modules
// beside it: it re-exports their public names. The shadergen.js of a page that
// `shadergen web` writes is those modules bundled into one, each after the modules it
// imports, the imports dropped (shadergen/web/bundle.py); the page inlines it too.

export { MANIFEST_VERSION, program, programCount } from "./programs.js";
export {
  identity4, multiply4, transpose, perspective, normalize3, lookAt, mat3Of, normalMatrix,
  transformPoint, transformDirection, transformVector
} from "./matrices.js";
export { compileExpression, evaluateExpression, derivedValue } from "./expressions.js";
export { Mesh, Material } from "./mesh_material.js";
export { materialShape, materialValue } from "./values.js";
export { LightFrame } from "./lights.js";
export {
  LINEAR8_TOLERANCE, srgbToLinear, linearToSrgb, loadImage, textureMode, Texture
} from "./textures.js";
export { Scene } from "./scenes.js";
export { threeLights, threeGeometry, threeMaterial } from "./three.js";
export { MAX_EXPOSURE, setExposure, outputOf } from "./output.js";
export { stageValue } from "./stage.js";
