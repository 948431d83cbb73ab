// A compiled style (stylc --target essl300, docs/manifest.md) run by three.js on WebGL2 as an
// engine would run it: deferred, its own G-buffer in a multi-attachment WebGLRenderTarget holding
// the manifest's channels, then the passes as RawShaderMaterials over a full-screen triangle;
// forward, the manifest's prepasses and material drawn with the mesh. The uniform block is a
// UniformsGroup named as the manifest's, filled from the view (camera and lights); samplers are
// bound by name (WebGL2 has no binding numbers).
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

THREE.ColorManagement.enabled = false;  // the style's values are data: no colour conversion

// The vertex stage of every mesh pass: the docs/forward.md varyings from three's attribute names.
const meshVertex = `
in vec3 position;
in vec3 normal;
in vec4 tangent;
in float _mean_curvature;
uniform mat4 stylgl_view_projection;
uniform mat4 stylgl_view;
out vec3 stylc_normal;
out vec4 stylc_tangent;
out vec3 stylc_model_position;
out vec3 stylc_view_position;
out float stylc_mean_curvature;
void main() {
  gl_Position = stylgl_view_projection * vec4(position, 1.0);
  stylc_normal = mat3(stylgl_view) * normal;
  stylc_tangent = vec4(mat3(stylgl_view) * tangent.xyz, tangent.w);
  stylc_model_position = position;
  stylc_view_position = (stylgl_view * vec4(position, 1.0)).xyz;
  stylc_mean_curvature = _mean_curvature;
}`;

const fullscreenVertex = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;

// The G-buffer an engine renders for the manifest's "gbuffer" (docs/manifest.md).
function gbufferFragment(channels) {
  let s = "precision highp float;\nin vec3 stylc_normal;\nin vec4 stylc_tangent;\nin vec3 stylc_model_position;\n" +
          "in vec3 stylc_view_position;\nin float stylc_mean_curvature;\n";
  let body = "";
  channels.forEach((c, i) => {
    s += `layout(location = ${i}) out vec4 out_${c};\n`;
    if (c === "normal") body += "  out_normal = vec4(unit_or(stylc_normal, vec3(0.0, 0.0, 1.0)), 1.0);\n";
    else if (c === "tangent") body += "  out_tangent = vec4(unit_or(stylc_tangent.xyz, vec3(1.0, 0.0, 0.0)), 1.0);\n";
    else if (c === "position") body += "  out_position = vec4(stylc_model_position, 1.0);\n";
    else if (c === "mean_curvature") body += "  out_mean_curvature = vec4(stylc_mean_curvature);\n";
    else body += `  out_${c} = vec4(-stylc_view_position.z);\n`;
  });
  return s + "vec3 unit_or(vec3 v, vec3 f) { float l = length(v); return l > 1e-20 ? v / l : f; }\n" +
         "void main() {\n" + body + "}\n";
}

// stylc's shader without its #version line: three writes "#version 300 es" itself.
const stripVersion = (text) => text.replace(/^#version[^\n]*\n/, "");

function rowMajor(rows) {
  const m = new THREE.Matrix4();
  m.set(...rows.flat());
  return m;
}

// Float colour attachments, and a float depth buffer as stylrun's (a 24-bit one decides close
// overlaps differently).
function target(width, height, count) {
  const t = new THREE.WebGLRenderTarget(width, height, {
    count, type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter, depthBuffer: true, generateMipmaps: false,
  });
  t.depthTexture = new THREE.DepthTexture(width, height, THREE.FloatType);
  return t;
}

async function run() {
  const q = new URLSearchParams(location.search);
  const width = Number(q.get("width")), height = Number(q.get("height"));
  const manifestUrl = q.get("manifest");
  const base = manifestUrl.slice(0, manifestUrl.lastIndexOf("/") + 1);
  const manifest = await (await fetch(manifestUrl)).json();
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

  // stylrun's projection is Vulkan's (y flipped, depth in [0, 1]); WebGL's: y up, depth [-w, w].
  const toGl = new THREE.Matrix4().set(1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 2, -1, 0, 0, 0, 1);
  const viewMatrix = rowMajor(view.view_matrix);
  const viewProjection = toGl.multiply(rowMajor(view.projection_matrix)).multiply(viewMatrix);

  // The uniform block, in the manifest's member order (std140 offsets then match).
  let group = null;
  if (manifest.uniforms) {
    group = new THREE.UniformsGroup();
    group.setName(manifest.uniforms.block);
    for (const m of manifest.uniforms.members) {
      let v;
      if (m.semantic === "light") { const l = view.lights[m.light]; v = new THREE.Vector4(...l.view_direction, l.intensity); }
      else if (m.semantic === "view") v = new THREE.Vector4(...view.view_uniform);
      else if (m.semantic === "object") v = new THREE.Vector4(...view.object.center, 1 / view.object.radius);
      else if (m.semantic === "viewport") v = new THREE.Vector4(width, height, 0, 0);
      else v = m.default;
      group.add(new THREE.Uniform(v));
    }
  }
  const textures = {};  // resource -> texture
  if (manifest.atlas) {
    if (manifest.atlas.texel_format !== "rgba8_unorm") throw new Error("this client reads 8-bit atlases only");
    const bitmap = await new THREE.ImageBitmapLoader()
      .setOptions({ imageOrientation: "none", premultiplyAlpha: "none", colorSpaceConversion: "none" })
      .loadAsync(base + manifest.atlas.file);
    const atlas = new THREE.Texture(bitmap);
    atlas.flipY = false;  // row 0 of the file is the texture's row 0
    atlas.minFilter = atlas.magFilter = THREE.NearestFilter;
    atlas.generateMipmaps = false;
    atlas.needsUpdate = true;
    textures.atlas = atlas;
  }

  const meshUniforms = () => ({ stylgl_view_projection: { value: viewProjection }, stylgl_view: { value: viewMatrix } });
  const triangle = new THREE.BufferGeometry();
  triangle.setAttribute("position", new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
  const camera = new THREE.OrthographicCamera();  // unused by the shaders

  // One pass: a scene of one mesh (the object or the triangle) drawn into `into`.
  function draw(material, isMesh, into) {
    const scene = new THREE.Scene();
    const object = new THREE.Mesh(isMesh ? geometry : triangle, material);
    object.frustumCulled = false;
    scene.add(object);
    renderer.setRenderTarget(into);
    renderer.clear();
    renderer.render(scene, camera);
  }

  const passes = [];
  if (manifest.mode !== "forward") {
    const channels = manifest.gbuffer.filter((c) => c !== "back_depth");
    if (channels.length !== manifest.gbuffer.length) throw new Error("this client has no back-face G-buffer pass yet");
    passes.push({ kind: "gbuffer", channels });
  }
  for (const p of manifest.passes) {
    if (p.kind === "mesh" && p.raster.cull !== "back") throw new Error("this client has no back-face prepass yet");
    passes.push({ kind: p.kind, pass: p });
  }
  let last = null;
  for (const item of passes) {
    if (item.kind === "gbuffer") {
      const t = target(width, height, item.channels.length);
      const material = new THREE.RawShaderMaterial({
        glslVersion: THREE.GLSL3, vertexShader: meshVertex, fragmentShader: gbufferFragment(item.channels),
        uniforms: meshUniforms(), side: THREE.FrontSide,
      });
      draw(material, true, t);
      item.channels.forEach((c, i) => { textures["gbuffer:" + c] = t.textures[i]; });
      continue;
    }
    const p = item.pass;
    const half = p.resolution === "half";
    const t = target(half ? (width + 1) >> 1 : width, half ? (height + 1) >> 1 : height, p.outputs.length);
    const source = stripVersion(await (await fetch(base + p.shader)).text());
    const uniforms = item.kind === "mesh" ? meshUniforms() : {};
    for (const b of manifest.bindings) {
      if (b.pass !== p.name || b.type !== "combined_image_sampler") continue;
      if (!(b.resource in textures)) throw new Error(`pass ${p.name}: nothing wrote ${b.resource}`);
      uniforms[b.name] = { value: textures[b.resource] };
    }
    const material = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3, vertexShader: item.kind === "mesh" ? meshVertex : fullscreenVertex, fragmentShader: source,
      uniforms, depthTest: item.kind === "mesh", depthWrite: item.kind === "mesh", side: THREE.FrontSide,
    });
    if (group) material.uniformsGroups = [group];
    draw(material, item.kind === "mesh", t);
    p.outputs.forEach((o, i) => { textures[(p.role === "surface" ? "gbuffer:" : "pass:") + o.name] = t.textures[i]; });
    last = t;
  }
  const pixels = new Float32Array(width * height * 4);
  renderer.readRenderTargetPixels(last, 0, 0, width, height, pixels);
  return Array.from(pixels);  // row 0 at the bottom, as WebGL stores it
}

window.stylcRender = run().then((pixels) => ({ pixels }), (e) => ({ error: String(e && e.stack || e) }));
