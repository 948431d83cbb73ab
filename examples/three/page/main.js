// The three.js client's page (render.mjs drives it): stylrun's view as a three.js camera, then the
// style drawn as an application would draw it with stylc.js. Deferred: the client's own G-buffer
// in multi-attachment WebGLRenderTargets holding the manifest's channels (front faces, then the
// back faces' depth), then the passes over a full-screen triangle. Forward: the manifest's mesh
// passes as ShaderMaterials with three's camera and the full-screen LIC passes between them. The
// uniforms come from the camera, the style's lights as DirectionalLights and the mesh (stylc.js),
// not from stylrun's values.
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { createLights, createUniforms, fullscreenMaterial, fullscreenTriangle, loadStyle, meshMaterial, meshVertexShader, setObject,
         setSpheres, shadowCamera, updateUniforms } from "./stylc.js";

THREE.ColorManagement.enabled = false;  // the style's values are data: no colour conversion

// The G-buffer an engine renders for the manifest's "gbuffer" (docs/manifest.md), from the same
// varyings as the forward passes.
function gbufferFragment(channels) {
  let s = "in vec3 stylc_normal;\nin vec4 stylc_tangent;\nin vec3 stylc_model_position;\n" +
          "in vec3 stylc_view_position;\nin float stylc_mean_curvature;\n";
  let body = "";
  channels.forEach((c, i) => {
    s += `layout(location = ${i}) out vec4 out_${c};\n`;
    if (c === "normal") body += "  out_normal = vec4(unit_or(stylc_normal, vec3(0.0, 0.0, 1.0)), 1.0);\n";
    else if (c === "tangent") body += "  out_tangent = vec4(unit_or(stylc_tangent.xyz, vec3(1.0, 0.0, 0.0)), 1.0);\n";
    else if (c === "position") body += "  out_position = vec4(stylc_model_position, 1.0);\n";
    else if (c === "mean_curvature") body += "  out_mean_curvature = vec4(stylc_mean_curvature);\n";
    else body += `  out_${c} = vec4(-stylc_view_position.z);\n`;  // depth, back_depth: view-space distance
  });
  return s + "vec3 unit_or(vec3 v, vec3 f) { float l = length(v); return l > 1e-20 ? v / l : f; }\n" +
         "void main() {\n" + body + "}\n";
}

function rowMajor(rows) {
  return new THREE.Matrix4().set(...rows.flat());
}

// stylrun's camera (view.json: its view matrix and Vulkan projection) as a PerspectiveCamera.
function cameraFrom(view, width, height) {
  const p = view.projection_matrix;
  if (p[3][3] !== 0) throw new Error("only perspective views are drawn here");
  const near = p[2][3] / p[2][2], far = p[2][3] / (p[2][2] + 1);
  const camera = new THREE.PerspectiveCamera(view.fov_y_degrees, width / height, near, far);
  rowMajor(view.view_matrix).invert().decompose(camera.position, camera.quaternion, camera.scale);
  camera.updateMatrixWorld(true);
  return camera;
}

// The G-buffer channels' formats (docs/manifest.md). They matter: a float32 normal instead of the
// float16 one rotates LIC's gradient field enough to move its streamlines.
const gbufferFormats = { normal: "rgba16f", tangent: "rgba16f", depth: "r32f", position: "rgba32f",
                         mean_curvature: "r32f", back_depth: "r32f" };

// One colour attachment per format ("rgba16f" half floats, the others float: an 8-bit output is
// read back as floats and rounded to 8 bits once, at the end), and a float depth buffer as
// stylrun's.
function target(width, height, formats) {
  const t = new THREE.WebGLRenderTarget(width, height, {
    count: formats.length, type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter, depthBuffer: true, generateMipmaps: false,
  });
  formats.forEach((f, i) => { t.textures[i].type = f === "rgba16f" ? THREE.HalfFloatType : THREE.FloatType; });
  t.depthTexture = new THREE.DepthTexture(width, height, THREE.FloatType);
  return t;
}

function sphereOf(view) {
  return [new THREE.Vector3(...view.object.center), view.object.radius];
}

async function run() {
  const q = new URLSearchParams(location.search);
  const width = Number(q.get("width")), height = Number(q.get("height"));
  const view = await (await fetch(q.get("view"))).json();
  const gltf = await new GLTFLoader().loadAsync(q.get("mesh"));
  let geometry = null;
  gltf.scene.traverse((o) => { if (o.isMesh) geometry = o.geometry; });

  const canvas = document.getElementById("canvas");
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.setClearColor(0x000000, 0);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  if (!q.get("scene")) return drawStyle(renderer, await loadStyle(q.get("manifest")), view, geometry, width, height);
  return drawScene(renderer, q, view, geometry, width, height);
}

// A scene (docs/scenes.md) as an application draws a frame of several materials: each style's
// passes over the whole mesh in its own view (its objects' sphere as `object`, the scene's for
// its shadow maps), then each pixel from the style of the object nearest there: an object pass
// draws each object's triangle range (scene.json) with its number.
async function drawScene(renderer, q, frame, geometry, width, height) {
  const scene = await (await fetch(q.get("scene"))).json();
  const urls = q.get("manifests").split(",");
  const images = [];
  for (const [i, s] of scene.styles.entries()) {
    if (!s.drawn) { images.push(null); continue; }
    const view = await (await fetch(`/views/${i}.json`)).json();
    images.push(await drawStyle(renderer, await loadStyle(urls[i]), view, geometry, width, height, sphereOf(frame)));
  }
  const camera = cameraFrom(frame, width, height);
  const ids = target(width, height, ["r32f"]);
  const objects = new THREE.Scene();
  for (const o of scene.objects) {
    const part = new THREE.BufferGeometry();
    part.setIndex(geometry.index);
    part.setAttribute("position", geometry.attributes.position);
    part.setDrawRange(o.first_triangle * 3, o.triangles * 3);
    const material = new THREE.ShaderMaterial({
      glslVersion: THREE.GLSL3, uniforms: { number: { value: o.number } },
      vertexShader: "void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }",
      fragmentShader: "uniform float number;\nlayout(location = 0) out vec4 out_number;\nvoid main() { out_number = vec4(number); }",
    });
    const mesh = new THREE.Mesh(part, material);
    mesh.frustumCulled = false;
    objects.add(mesh);
  }
  renderer.setRenderTarget(ids);
  renderer.clear();
  renderer.render(objects, camera);
  const numbers = new Float32Array(width * height * 4);
  renderer.readRenderTargetPixels(ids, 0, 0, width, height, numbers);
  const styleOf = new Map(scene.objects.map((o) => [o.number, o.style]));
  const out = new Array(width * height * 4).fill(0);
  for (let i = 0; i < width * height; ++i) {
    let s = styleOf.get(Math.round(numbers[i * 4]));
    // The background: the first style drawing beyond its silhouette there (`extend`).
    if (s === undefined) s = images.findIndex((image) => image && image[i * 4 + 3] > 0);
    if (s >= 0 && images[s]) for (let c = 0; c < 4; ++c) out[i * 4 + c] = images[s][i * 4 + c];
  }
  return out;  // row 0 at the bottom, as WebGL stores it
}

// One style drawn over `geometry` from `view`: its pixels, row 0 at the bottom.
async function drawStyle(renderer, style, view, geometry, width, height, shadowSphere = null) {
  const manifest = style.manifest;
  const camera = cameraFrom(view, width, height);
  const group = createUniforms(manifest);
  if (shadowSphere) setSpheres(group, manifest, sphereOf(view), shadowSphere);
  else setObject(group, manifest, geometry);
  const lights = createLights(manifest);
  // stylrun's lights (its --light overrides): view.json holds their view-space directions.
  const toWorld = new THREE.Matrix3().setFromMatrix4(rowMajor(view.view_matrix)).transpose();
  for (const [name, l] of Object.entries(view.lights || {}))
    if (lights[name]) lights[name].position.copy(new THREE.Vector3(...l.view_direction).applyMatrix3(toWorld));
  updateUniforms(group, manifest, camera, lights, width, height);

  const textures = { atlas: style.atlas };
  const triangle = fullscreenTriangle();
  // One draw of the mesh or the full-screen triangle into `into`, depth cleared to `depthClear`.
  function draw(material, isMesh, into, depthClear = 1, from = camera) {
    const scene = new THREE.Scene();
    const object = new THREE.Mesh(isMesh ? geometry : triangle, material);
    object.frustumCulled = false;
    scene.add(object);
    renderer.setRenderTarget(into);
    renderer.state.buffers.depth.setClear(depthClear);
    renderer.clear();
    renderer.render(scene, from);
    renderer.state.buffers.depth.setClear(1);
  }
  function gbuffer(channels, back) {
    const t = target(width, height, channels.map((c) => gbufferFormats[c]));
    const material = new THREE.ShaderMaterial({
      glslVersion: THREE.GLSL3, vertexShader: meshVertexShader, fragmentShader: gbufferFragment(channels),
      side: back ? THREE.BackSide : THREE.FrontSide, depthFunc: back ? THREE.GreaterDepth : THREE.LessDepth,
    });
    draw(material, true, t, back ? 0 : 1);
    channels.forEach((c, i) => { textures["gbuffer:" + c] = t.textures[i]; });
  }

  if (manifest.mode !== "forward") {
    const front = manifest.gbuffer.filter((c) => c !== "back_depth");
    if (front.length) gbuffer(front, false);
    if (front.length !== manifest.gbuffer.length) gbuffer(["back_depth"], true);
  }
  let last = null;
  for (const p of manifest.passes) {
    const isMesh = p.kind === "mesh";
    const half = p.resolution === "half";
    // A shadow pass: the mesh from its light into a map of the manifest's size.
    const [w, h] = p.role === "shadow" ? p.size : half ? [(width + 1) >> 1, (height + 1) >> 1] : [width, height];
    const t = target(w, h, p.outputs.map((o) => o.format));
    const material = isMesh ? meshMaterial(style, p, textures, group) : fullscreenMaterial(style, p, textures, group);
    draw(material, isMesh, t, isMesh ? p.raster.depth_clear : 1, p.role === "shadow" ? shadowCamera(group, manifest, p, lights) : camera);
    p.outputs.forEach((o, i) => { textures[(p.role === "surface" ? "gbuffer:" : "pass:") + o.name] = t.textures[i]; });
    last = t;
  }
  const pixels = new Float32Array(width * height * 4);
  renderer.readRenderTargetPixels(last, 0, 0, width, height, pixels);
  return Array.from(pixels);  // row 0 at the bottom, as WebGL stores it
}

window.stylcRender = run().then((pixels) => ({ pixels }), (e) => ({ error: String(e && e.stack || e) }));
