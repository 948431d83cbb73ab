#version 450
// The vertex stage of stylc's forward mesh passes (docs/forward.md): what an engine's own vertex
// shader must write for the prepasses and the material. Names and locations are the manifest's
// "varyings" (compiler/src/passes/varyings.cpp). runtime/CMakeLists.txt compiles one variant per
// subset (NORMAL, TANGENT, MODEL_POSITION, VIEW_POSITION, CURVATURE defined), so a pass's vertex
// stage reads and writes only what its fragment shader lists. Meshes are stored in model space
// and drawn without a model matrix (model = world), as the G-buffer pass draws them.

layout(push_constant) uniform Transforms {
  mat4 view_projection;
  mat4 view;  // rigid (rotation + translation), so mat3(view) is also the normal matrix
} transforms;

layout(location = 0) in vec3 in_position;
#ifdef NORMAL
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 stylc_normal;
#endif
#ifdef TANGENT
layout(location = 2) in vec4 in_tangent;
layout(location = 1) out vec4 stylc_tangent;
#endif
#ifdef MODEL_POSITION
layout(location = 2) out vec3 stylc_model_position;
#endif
#ifdef VIEW_POSITION
layout(location = 3) out vec3 stylc_view_position;
#endif
#ifdef CURVATURE
layout(location = 3) in float in_mean_curvature;  // 1 / model units (runtime's mesh_curvature.h)
layout(location = 4) out float stylc_mean_curvature;
#endif

void main() {
  gl_Position = transforms.view_projection * vec4(in_position, 1.0);
#ifdef NORMAL
  stylc_normal = mat3(transforms.view) * in_normal;
#endif
#ifdef TANGENT
  stylc_tangent = vec4(mat3(transforms.view) * in_tangent.xyz, in_tangent.w);
#endif
#ifdef MODEL_POSITION
  stylc_model_position = in_position;
#endif
#ifdef VIEW_POSITION
  stylc_view_position = (transforms.view * vec4(in_position, 1.0)).xyz;
#endif
#ifdef CURVATURE
  stylc_mean_curvature = in_mean_curvature;
#endif
}
