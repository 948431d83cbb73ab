#version 450
// The vertex stage of stylc's forward mesh passes (docs/forward.md): what an engine's own vertex
// shader must write for the prepasses and the material. Names and locations are the manifest's
// "varyings" (compiler/src/passes/varyings.cpp); a fragment shader reads the ones it lists.
// Meshes are stored in model space and drawn without a model matrix (model = world), as the
// G-buffer pass draws them (gbuffer.vert).

layout(push_constant) uniform Transforms {
  mat4 view_projection;
  mat4 view;  // rigid (rotation + translation), so mat3(view) is also the normal matrix
} transforms;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;

layout(location = 0) out vec3 stylc_normal;
layout(location = 1) out vec4 stylc_tangent;
layout(location = 2) out vec3 stylc_model_position;
layout(location = 3) out vec3 stylc_view_position;

void main() {
  gl_Position = transforms.view_projection * vec4(in_position, 1.0);
  stylc_normal = mat3(transforms.view) * in_normal;
  stylc_tangent = vec4(mat3(transforms.view) * in_tangent.xyz, in_tangent.w);
  stylc_model_position = in_position;
  stylc_view_position = (transforms.view * vec4(in_position, 1.0)).xyz;
}
