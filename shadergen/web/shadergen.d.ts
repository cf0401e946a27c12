// shadergen.d.ts: the TypeScript declarations of shadergen.js, the browser runtime of
// shadergen's GLSL pairs (docs/web.md, "The API"). Every name shadergen.js exports is
// declared here; tests/web/test_package.py checks that, and type-checks an example with
// tsc. Matrices are column-major 4x4 (16 numbers) or 3x3 (9), as gl-matrix lays them out.

/** Numbers in an array or a typed array (a gl-matrix vec3 or mat4 is a Float32Array). */
export type Numbers = ArrayLike<number>;
/** A column-major 4x4 matrix: 16 numbers. */
export type Mat4 = ArrayLike<number>;
/** A WebGL context: WebGL2 for es300 pairs, WebGL1 (or 2) for es100 pairs. */
export type GL = WebGLRenderingContext | WebGL2RenderingContext;

// ---- the manifest (docs/manifest.md, version 2) ---------------------------------------

/** Where a uniform's value comes from (a manifest uniform's `feed`). */
export interface Feed {
  source: "camera" | "camera+object" | "material" | "light" | "output";
  how: string;
  field?: string;
  term?: "diffuse" | "specular" | "quantizer";
  model?: string;
  kind?: string;
  texture?: number;
  inputs?: string[];
  units?: Record<string, string>;
  components?: string[];
  formula?: string;
}
export interface ManifestUniform {
  name: string;
  type: string;
  stage?: string;
  meaning?: string;
  feed: Feed;
  default?: number | number[];
  value?: number | number[];
  array_length?: number;
}
export interface ManifestAttribute {
  name: string;
  type: string;
  meaning?: string;
  space?: string;
  /** the mesh stream it reads: positions, normals, texcoords, texcoords1, colors, tangents,
   *  bitangents */
  mesh: string;
}
/** A manifest's `textures[i]`: how its image is sampled. */
export interface TextureSpec {
  colour_space: "srgb" | "linear";
  origin?: string;
  min_filter: string;
  mag_filter: "nearest" | "linear";
  wrap: string;
  /** a material's sampler may wrap s and t apart (glTF's); else `wrap` for both */
  wrap_s?: string;
  wrap_t?: string;
  unit: number;
  [field: string]: unknown;
}
/** A pair's .json manifest, parsed (JSON.parse). */
export interface Manifest {
  manifest_version: 2;
  name: string;
  key: string;
  target: "es300" | "es100" | string;
  lights: Record<string, number>;
  attributes: ManifestAttribute[];
  uniforms: ManifestUniform[];
  textures?: TextureSpec[];
  /** GLSL extensions the shaders enable (WebGL1: getExtension before compiling) */
  extensions?: string[];
  [field: string]: unknown;
}
/** A pair: the text of its .vert and .frag files and its parsed manifest. */
export interface Pair {
  vertex: string;
  fragment: string;
  manifest: Manifest;
}

// ---- programs.js ------------------------------------------------------------------------

/** The manifest version this runtime reads (2). */
export const MANIFEST_VERSION: 2;
/** A linked program and the manifest's attributes and uniforms it has (with locations). */
export interface ProgramEntry {
  program: WebGLProgram;
  manifest: Manifest;
  attributes: Array<ManifestAttribute & { size: number; location: number }>;
  uniforms: Array<ManifestUniform & { location: WebGLUniformLocation }>;
}
/** The pair's program, compiled and linked once per context and manifest key. Throws on a
 *  context that is not WebGL, a manifest missing, of another version or given as JSON
 *  text, a pair over the browser's limits, and a compile or link error (its log). */
export function program(gl: GL, pair: Pair): ProgramEntry;
/** How many programs have been compiled in this context. */
export function programCount(gl: GL): number;

// ---- matrices.js: column-major Float64Arrays --------------------------------------------

export function identity4(): Float64Array;
/** a * b: multiply4(matV, matM) is matVM. */
export function multiply4(a: Mat4, b: Mat4): Float64Array;
/** The transpose of a square matrix (9 or 16 numbers). */
export function transpose(m: Numbers): Float64Array;
/** matP (gluPerspective): fov in degrees, in (0, 180); aspect = width / height;
 *  0 < near < far, in scene units. Throws on any other. */
export function perspective(fovYDegrees: number, aspect: number, near: number, far: number): Float64Array;
export function normalize3(a: Numbers): number[];
/** matV: scene space to camera space, the camera at `eye` looking at `target`. Throws
 *  when eye is at target or up is along the view. */
export function lookAt(eye: Numbers, target: Numbers, up: Numbers): Float64Array;
/** The upper-left 3x3 of a 4x4. */
export function mat3Of(m: Mat4): Float64Array;
/** matN: the inverse transpose of the upper-left 3x3 of matVM (not finite if singular). */
export function normalMatrix(m: Mat4): Float64Array;
/** (m * (p, 1)).xyz */
export function transformPoint(m: Mat4, p: Numbers): number[];
/** normalize(mat3(m) * d) */
export function transformDirection(m: Mat4, d: Numbers): number[];
/** mat3(m) * d */
export function transformVector(m: Mat4, d: Numbers): number[];

// ---- expressions.js: the manifest's formula grammar, without eval -----------------------

/** A formula (numbers, input names, + - * /, parentheses, cos sin radians max min sqrt)
 *  as a function of its inputs. Throws on any other text, naming where. */
export function compileExpression(text: string, inputs: string[]): (values: Record<string, number>) => number;
export function evaluateExpression(text: string, values: Record<string, number>): number;
/** The components of a derived feed (how: "derived") from its inputs' values. */
export function derivedValue(feed: Feed, values: Record<string, number>): number[];

// ---- mesh_material.js --------------------------------------------------------------------

/** A mesh's vertex streams (3 numbers a vertex, texcoords 2, tangents 4) and triangles. */
export interface MeshArrays {
  name?: string;
  positions: Numbers;
  indices: ArrayLike<number>;
  normals?: Numbers;
  texcoords?: Numbers;
  /** a second texcoord set, for the maps that read it */
  texcoords1?: Numbers;
  colors?: Numbers;
  tangents?: Numbers;
  bitangents?: Numbers;
}
/** A mesh's binary layout in scene.json: each stream's byte offset and components. */
export interface MeshLayout {
  vertices: number;
  triangles: number;
  streams: Record<string, { offset: number; components: number }>;
  indices: { offset: number; type?: string };
  name?: string;
  file?: string;
}
/** Vertex streams and triangles; a stream's GPU buffer is made on the first select of a
 *  program that reads it. Throws on indices past the vertices, streams of the wrong
 *  length and numbers that are not finite. */
export class Mesh {
  constructor(arrays: MeshArrays);
  static fromBinary(name: string, layout: MeshLayout, bytes: ArrayBuffer): Mesh;
  readonly name: string;
  readonly vertexCount: number;
  readonly streams: Record<string, Float32Array>;
  readonly indices: Uint32Array;
  /** The streams that have a GPU buffer so far. */
  readonly buffersCreated: string[];
  buffer(gl: GL, stream: string, size?: number): WebGLBuffer;
  indexBuffer(gl: GL): { buffer: WebGLBuffer; type: number; count: number };
  /** material.select(this, matP, matVM), drawElements, material.deselect(). */
  draw(material: Material, matP: Mat4, matVM: Mat4): void;
  release(): void;
}

/** A colour: linear RGB, 3 numbers >= 0. */
export type Colour = Numbers;
/** A material's values, flat as a scene file's [objects.material] and --param name them
 *  ({ka, kd, ks, sigma2, ns, ...}); a term as a model name (diffuse: "oren_nayar") or
 *  nested as scene.json writes it ({model, params}); a texture field holds a Texture. */
export interface MaterialValues {
  ka?: Colour;
  kd?: Colour;
  ks?: Colour;
  diffuse?: string | { model: string; params: Record<string, number>; options?: Record<string, string> } | null;
  specular?: string | { model: string; params: Record<string, number>; options?: Record<string, string> } | null;
  quantizer?: string | { model: string; params: Record<string, number> } | null;
  /** one term's values, for a name both chosen models declare (a scene file's
   *  specular_params = { ns = 64 }) */
  diffuse_params?: Record<string, number>;
  specular_params?: Record<string, number>;
  toon_params?: Record<string, number>;
  /** Kd's texture and the maps' (a Texture each), the normal map's scale, the
   *  occlusion map's strength, a masked or blended material's alpha and cutoff (the
   *  manifest's feeds name them) */
  texture?: Texture;
  normal_map?: Texture;
  metallic_roughness_map?: Texture;
  emissive_map?: Texture;
  occlusion_map?: Texture;
  normal_scale?: number;
  occlusion_strength?: number;
  alpha?: number;
  alpha_cutoff?: number;
  [parameter: string]: unknown;
}
export interface Options {
  /** tests only: bindings made wrong on purpose */
  debugSabotage?: string | string[];
  /** WebGL1: force a texture path (textureMode) */
  textureMode?: "srgb8" | "float" | "linear8";
}
/** One pair's program and one object's values. Setting `values` checks them (throws on a
 *  value missing, with the shape the pair takes, or not finite in float32). */
export class Material {
  constructor(gl: GL, pair: Pair, values: MaterialValues, options?: Options);
  readonly gl: GL;
  readonly pair: Pair;
  readonly manifest: Manifest;
  readonly program: WebGLProgram;
  values: MaterialValues;
  /** This frame's lights, in camera space. */
  setLights(frame: LightFrame): void;
  /** Use the program, write every uniform, bind the mesh's streams; returns its index
   *  buffer. Throws when already selected or on matrices that are not 16 finite numbers. */
  select(mesh: Mesh, matP: Mat4, matVM: Mat4): { buffer: WebGLBuffer; type: number; count: number };
  deselect(): void;
}

// ---- values.js -----------------------------------------------------------------------------

/** The material values a pair takes, as text: "{ka: [r, g, b] (...), ns: number (...)}". */
export function materialShape(manifest: Manifest): string;
/** One material uniform's value from the material's values (either shape), checked. */
export function materialValue(manifest: Manifest, values: MaterialValues, uniform: ManifestUniform): number | Numbers;

// ---- lights.js -----------------------------------------------------------------------------

/** A light in scene space: its kind (ambient, directional, positional, spot, ...) and its
 *  parameters by name (colours linear RGB, positions and directions in scene units,
 *  angles in degrees), as `shadergen list` shows them. */
export interface Light {
  kind: string;
  params: Record<string, number | Numbers>;
}
/** One frame's lights moved into camera space by matV (points matV * (p, 1), directions
 *  normalize(mat3(matV) * d)), once per kind and field. Throws on lights that are not
 *  [{kind, params}] or a matV that is not 16 finite numbers. */
export class LightFrame {
  constructor(lights: Light[], matV: Mat4, options?: Options);
  readonly lights: Light[];
  readonly matV: Mat4;
  /** Throws when the frame has a light of a kind the pair does not. */
  check(manifest: Manifest): void;
  /** A light uniform's value, in camera space, as float32. */
  value(uniform: ManifestUniform): Float32Array;
}

// ---- textures.js ---------------------------------------------------------------------------

/** The CPU fallback's largest error, half a level of 255. */
export const LINEAR8_TOLERANCE: number;
export function srgbToLinear(c: number): number;
export function linearToSrgb(x: number): number;
/** An image URL (a data: URL works from file://) decoded to an image. */
export function loadImage(url: string): Promise<HTMLImageElement>;
export function textureMode(gl: GL, spec: TextureSpec, options?: Options): "srgb8" | "float" | "linear8" | "rgba8";
/** A texture made as the manifest's textures[i] says. Throws on a spec that is not one,
 *  or an image that has not loaded. */
export class Texture {
  constructor(gl: GL, image: TexImageSource, spec: TextureSpec, options?: Options);
  readonly mode: string;
  /** null once released */
  readonly texture: WebGLTexture | null;
  release(): void;
}

// ---- scenes.js -------------------------------------------------------------------------------

export interface Camera {
  position: Numbers;
  look_at: Numbers;
  up: Numbers;
  /** vertical field of view, degrees */
  fov: number;
  near: number;
  far: number;
}
/** What `shadergen web` writes as data.js: scene.json, the pairs, the meshes (base64) and
 *  the textures (data: URLs). */
export interface SceneData {
  scene: {
    name: string;
    camera: Camera;
    background: Numbers;
    lights: Light[];
    meshes: Record<string, MeshLayout>;
    objects: Array<{ name: string; mesh: string; pair: string; matM: Mat4; material: MaterialValues }>;
    [field: string]: unknown;
  };
  pairs: Record<string, Pair>;
  meshes: Record<string, string>;
  textures: string[];
}
export interface SceneObject {
  name: string;
  mesh: Mesh;
  matM: Float64Array;
  material: Material;
}
/** A scene from `shadergen web`'s data: each frame, the lights into camera space once,
 *  then each object drawn. */
export class Scene {
  static create(gl: GL, data: SceneData, options?: Options): Promise<Scene>;
  readonly name: string;
  camera: Camera;
  /** the colour a frame clears to: the stage's value of the linear background */
  background: Numbers;
  /** the scene's exposure, its output stage (null: linear output) and its linear background */
  exposure: number;
  readonly output: OutputStage | null;
  readonly linearBackground: Numbers | null;
  lights: Light[];
  objects: SceneObject[];
  viewMatrix(): Float64Array;
  projectionMatrix(aspect: number): Float64Array;
  /** One frame into the bound framebuffer (aspect = width / height). */
  draw(aspect: number): void;
  release(): void;
}

// ---- output.js: the output stage (docs/output.md) --------------------------------------------

/** The largest exposure taken. */
export const MAX_EXPOSURE: number;
/** An output stage as scene.json writes it (docs/output.md). */
export interface OutputStage { tone_map: string; encoding: string; exposure: number; dither?: string }
/** Set the exposure (a linear scale, in (0, MAX_EXPOSURE]; 1: as shaded) of every object
 *  of `scene`, from its next draw, and the background it clears to. Throws on any other
 *  value. */
export function setExposure(scene: Scene, value: number): void;
/** The page's output stage, or null (linear output). */
export function outputOf(data: SceneData): OutputStage | null;
/** The stage's float64 value (Output.apply) of a linear colour [r, g, b], before any
 *  dither: what a frame clears its background to. */
export function stageValue(output: OutputStage, rgb: Numbers): number[];

// ---- three.js: the three.js bridge (the caller passes its own THREE) ------------------------

/** The parts of three.js the bridge reads, so that these declarations need no @types/three. */
export interface ThreeModule {
  RawShaderMaterial: new (parameters: object) => object;
  Texture: abstract new (...args: never[]) => object;
  GLSL1: string;
  GLSL3: string;
}
export interface ThreeOptions extends Options {
  /** each three.js light's colour x intensity is scaled by this (default 1) */
  intensityScale?: number;
  /** a pair with an output stage: its exposure (a linear scale, default 1) */
  exposure?: number;
}
/** The visible lights of a three.js scene as the pair's lights, in world space: Ambient,
 *  Directional, Point (decay 2; distance > 0: positional_windowed), Spot (angle_max =
 *  angle, angle_min = angle * (1 - penumbra), degrees). Throws on any other light. */
export function threeLights(scene: { traverseVisible(callback: (object: any) => void): void }, options?: ThreeOptions): Light[];
/** The geometry with the pair's attribute names (aPosition, ...) as aliases of three's. */
export function threeGeometry<G extends { getAttribute(name: string): any; setAttribute(name: string, attribute: any): any }>(pair: Pair, geometry: G): G;
/** A scene's light counts by kind, as a manifest's `lights`: {ambient: 1, positional: 2}. */
export type LightCounts = Record<string, number>;
/** What threeMaterial draws: one pair, or the pair for the scene's light counts (a
 *  function, or an array or object of pairs, picked by their manifest's `lights`). */
export type ThreePairs = Pair | readonly Pair[] | Readonly<Record<string, Pair>> | ((counts: LightCounts) => Pair);
/** A THREE.RawShaderMaterial that draws `pairs` with `values`, binding its uniforms from
 *  the manifest on each draw (matrices from three's camera and object, lights from the
 *  scene drawn). Given several pairs or a function, a draw whose scene's light counts
 *  differ from the current pair's takes the pair for them and a new program (three's
 *  needsUpdate). userData.shadergen.pair is the current pair (null before the first draw
 *  of a function's); setValues(values) changes the values. */
export function threeMaterial<T extends ThreeModule>(THREE: T, pairs: ThreePairs, values: MaterialValues, options?: ThreeOptions):
  InstanceType<T["RawShaderMaterial"]> & { userData: { shadergen: { readonly pair: Pair | null; setValues(values: MaterialValues): void } } };
