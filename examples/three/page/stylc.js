// A compiled style (stylc --target essl300, docs/manifest.md) in three.js: what an application
// copies. loadStyle() fetches the manifest, its shaders and its atlas; createUniforms() makes the
// manifest's uniform block as a UniformsGroup; createLights() the style's lights as three.js
// DirectionalLights; setObject() and updateUniforms() fill the block from the mesh, the camera
// and the lights; meshMaterial() is a pass drawn with the mesh as a
// ShaderMaterial (three's own matrices and attributes), fullscreenMaterial() a full-screen pass.
//
//   const style = await loadStyle("toon.json");            // stylc toon.yaml --target essl300 --mode forward
//   const group = createUniforms(style.manifest), lights = createLights(style.manifest);
//   setObject(group, style.manifest, mesh.geometry);
//   mesh.material = meshMaterial(style, style.manifest.passes.at(-1), { atlas: style.atlas }, group);
//   renderer.setAnimationLoop(() => { updateUniforms(group, style.manifest, camera, lights, w, h); renderer.render(scene, camera); });
import * as THREE from "three";

// The vertex stage of every mesh pass: the docs/forward.md varyings from three's attributes and
// matrices (a ShaderMaterial declares position, normal, modelViewMatrix, normalMatrix and
// projectionMatrix; tangent and the mean curvature are declared here).
export const meshVertexShader = `
in vec4 tangent;
in float _mean_curvature;
out vec3 stylc_normal;
out vec4 stylc_tangent;
out vec3 stylc_model_position;
out vec3 stylc_view_position;
out float stylc_mean_curvature;
void main() {
  vec4 view_position = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * view_position;
  stylc_normal = normalMatrix * normal;
  stylc_tangent = vec4(mat3(modelViewMatrix) * tangent.xyz, tangent.w);
  stylc_model_position = position;
  stylc_view_position = view_position.xyz;
  stylc_mean_curvature = _mean_curvature;
}`;

const fullscreenVertexShader = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;

// stylc's shader without its #version line: three writes "#version 300 es" itself.
const stripVersion = (text) => text.replace(/^#version[^\n]*\n/, "");

export async function loadStyle(manifestUrl) {
  const base = manifestUrl.slice(0, manifestUrl.lastIndexOf("/") + 1);
  const manifest = await (await fetch(manifestUrl)).json();
  if (!manifest.passes.every((p) => p.language === "essl300")) throw new Error("not an essl300 manifest (stylc --target essl300)");
  const shaders = {};
  for (const p of manifest.passes) shaders[p.name] = stripVersion(await (await fetch(base + p.shader)).text());
  let atlas = null;
  if (manifest.atlas) {
    if (manifest.atlas.texel_format !== "rgba8_unorm") throw new Error("this client reads 8-bit atlases only");
    // The file's texels as they are: no premultiplication, no colour conversion, row 0 first.
    const bitmap = await new THREE.ImageBitmapLoader()
      .setOptions({ imageOrientation: "none", premultiplyAlpha: "none", colorSpaceConversion: "none" })
      .loadAsync(base + manifest.atlas.file);
    atlas = new THREE.Texture(bitmap);
    atlas.flipY = false;
    atlas.minFilter = atlas.magFilter = THREE.NearestFilter;  // read with texelFetch anyway
    atlas.generateMipmaps = false;
    atlas.needsUpdate = true;
  }
  return { manifest, shaders, atlas };
}

// The uniform block, one THREE.Uniform per member in the manifest's order (std140 then puts each
// at its offset), each at its default until set.
export function createUniforms(manifest) {
  if (!manifest.uniforms) return null;
  const group = new THREE.UniformsGroup();
  group.setName(manifest.uniforms.block);
  for (const m of manifest.uniforms.members)
    group.add(new THREE.Uniform(m.type === "float" ? m.default
      : m.type === "mat4" ? new THREE.Matrix4().fromArray(m.default) : new THREE.Vector4(...m.default)));
  return group;
}

function members(group, manifest, semantic) {
  if (!group) return [];
  return manifest.uniforms.members.map((m, i) => [m, group.uniforms[i]]).filter(([m]) => m.semantic === semantic);
}

// The mesh's bounding sphere in model space, as stylrun computes it (the centre of its box, the
// largest vertex distance from there): noise in object space is evaluated relative to it.
export function setObject(group, manifest, geometry) {
  geometry.computeBoundingBox();
  const center = geometry.boundingBox.getCenter(new THREE.Vector3());
  const p = geometry.attributes.position, v = new THREE.Vector3();
  let radius = 0;
  for (let i = 0; i < p.count; ++i) radius = Math.max(radius, v.fromBufferAttribute(p, i).distanceTo(center));
  setSpheres(group, manifest, [center, radius]);
}

// The spheres as [centre, radius]: `object`'s (noise in object space), and the one shadow maps
// cover (the object's own, or a scene's when one frame holds several objects: docs/scenes.md).
export function setSpheres(group, manifest, object, shadow = object) {
  const [c, r] = object;
  for (const [, u] of members(group, manifest, "object")) u.value.set(c.x, c.y, c.z, 1 / r);
  if (group) spheres.set(group, shadow);  // with or without the uniform (a style without uniforms has no group)
}
const spheres = new WeakMap();

// The style's lights as three.js DirectionalLights, by name: each at its world direction from its
// target (three's lights shine from their position toward their target), with its intensity. An
// application moves them as it moves any light; updateUniforms reads them.
export function createLights(manifest) {
  const lights = {};
  for (const l of manifest.lights) {
    const light = new THREE.DirectionalLight(0xffffff, l.intensity);
    light.name = l.name;
    light.position.set(...l.world_direction);
    lights[l.name] = light;
  }
  return lights;
}

// Each light's unit direction toward it in view space with its intensity, from `lights` (the
// DirectionalLights of createLights, or any with the style's light names), the view uniform of
// the camera and the viewport size (docs/manifest.md). Call it whenever the camera or a light
// moves.
export function updateUniforms(group, manifest, camera, lights, width, height) {
  const toView = new THREE.Matrix3().setFromMatrix4(camera.matrixWorldInverse);
  for (const [m, u] of members(group, manifest, "light")) {
    const d = lightDirection(lights, m.light).applyMatrix3(toView).normalize();
    u.value.set(d.x, d.y, d.z, lights[m.light].intensity);
  }
  for (const [, u] of members(group, manifest, "view")) {
    if (camera.isPerspectiveCamera) {
      const t = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
      u.value.set(t * camera.aspect, t, 0, 0);
    } else {
      u.value.set((camera.right - camera.left) / 2, (camera.top - camera.bottom) / 2, 1, 0);
    }
  }
  for (const [, u] of members(group, manifest, "viewport")) u.value.set(width, height, 0, 0);
  for (const [m, u] of members(group, manifest, "shadow_matrix")) u.value.copy(shadowMatrix(lightDirection(lights, m.light), object(group)));
}

// A light's unit world direction toward it (three's lights shine from position to target).
function lightDirection(lights, name) {
  const light = lights[name];
  if (!light) throw new Error(`no light named ${name}`);
  light.updateMatrixWorld();
  light.target.updateMatrixWorld();
  return new THREE.Vector3().setFromMatrixPosition(light.matrixWorld)
    .sub(new THREE.Vector3().setFromMatrixPosition(light.target.matrixWorld)).normalize();
}

// The object's bounding sphere as setObject() found it: [centre, radius].
function object(group) {
  if (!spheres.has(group)) throw new Error("a shadow map is fitted to the object: call setObject() first");
  return spheres.get(group);
}

// The manifest's shadow_matrix (docs/manifest.md) for WebGL, whose rows go up: row 1 negated, so
// the map keeps the faces' winding (the style pass reads the same matrix, so the same texels).
export function shadowMatrix(l, [c, r]) {
  const up = Math.abs(l.y) > Math.cos(THREE.MathUtils.degToRad(0.1)) ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(0, 1, 0);
  const x = new THREE.Vector3().crossVectors(up, l).normalize(), y = new THREE.Vector3().crossVectors(x, l);
  return new THREE.Matrix4().set(x.x / r, x.y / r, x.z / r, -x.dot(c) / r,
                                 -y.x / r, -y.y / r, -y.z / r, y.dot(c) / r,
                                 -l.x / (2 * r), -l.y / (2 * r), -l.z / (2 * r), l.dot(c) / (2 * r) + 0.5,
                                 0, 0, 0, 1);
}

// The camera a shadow pass draws the mesh with (docs/manifest.md, "shadow passes"): the light's
// shadow_matrix as its projection, no view transform. Call after updateUniforms().
export function shadowCamera(group, manifest, pass, lights) {
  const camera = new THREE.Camera();
  camera.projectionMatrix.copy(shadowMatrix(lightDirection(lights, pass.light), object(group)));
  camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
  return camera;
}

// The sampler uniforms of `pass`, by name (WebGL2 binds by name), from `textures` (resource ->
// texture: "atlas", "gbuffer:normal", "pass:lic0", ...).
function samplers(manifest, pass, textures) {
  const uniforms = {};
  for (const b of manifest.bindings) {
    if (b.pass !== pass.name || b.type !== "combined_image_sampler") continue;
    if (!(b.resource in textures)) throw new Error(`pass ${pass.name}: nothing provides ${b.resource}`);
    uniforms[b.name] = { value: textures[b.resource] };
  }
  return uniforms;
}

// A "kind": "mesh" pass (a forward material or prepass) with its raster state: the faces it
// keeps and its depth test (a back-face pass keeps the farthest, over a depth cleared to 0).
export function meshMaterial(style, pass, textures, group) {
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3, vertexShader: meshVertexShader, fragmentShader: style.shaders[pass.name],
    uniforms: samplers(style.manifest, pass, textures),
    side: pass.raster.cull === "front" ? THREE.BackSide : THREE.FrontSide,
    depthFunc: pass.raster.depth_test === "greater" ? THREE.GreaterDepth : THREE.LessDepth,
  });
  if (group) material.uniformsGroups = [group];
  return material;
}

// A full-screen pass (deferred style pass, LIC passes) over one triangle: fullscreenTriangle().
export function fullscreenMaterial(style, pass, textures, group) {
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3, vertexShader: fullscreenVertexShader, fragmentShader: style.shaders[pass.name],
    uniforms: samplers(style.manifest, pass, textures), depthTest: false, depthWrite: false,
  });
  if (group) material.uniformsGroups = [group];
  return material;
}

export function fullscreenTriangle() {
  const triangle = new THREE.BufferGeometry();
  triangle.setAttribute("position", new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
  return triangle;
}
