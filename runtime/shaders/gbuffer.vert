#version 450
// G-buffer vertex shader. runtime/CMakeLists.txt compiles one variant per requested channel
// subset by defining NORMAL_LOC, DEPTH_LOC, POSITION_LOC, TANGENT_LOC and/or CURVATURE_LOC, so a
// variant reads only the vertex attributes and writes only the varyings its channels need.
// Meshes are stored in model space and drawn without a model matrix (model = world).

layout(push_constant) uniform Transforms {
  mat4 view_projection;
  mat4 view;  // rigid (rotation + translation), so mat3(view) is also the normal matrix
} transforms;

layout(location = 0) in vec3 in_position;

#ifdef NORMAL_LOC
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 v_normal;
#endif
#ifdef TANGENT_LOC
layout(location = 2) in vec4 in_tangent;
layout(location = 1) out vec3 v_tangent;
#endif
#ifdef POSITION_LOC
layout(location = 2) out vec3 v_position;
#endif
#ifdef DEPTH_LOC
layout(location = 3) out float v_depth;
#endif
#ifdef CURVATURE_LOC
layout(location = 3) in float in_mean_curvature;  // 1 / model units (mesh_curvature.h)
layout(location = 4) out float v_mean_curvature;
#endif

void main() {
  gl_Position = transforms.view_projection * vec4(in_position, 1.0);
#ifdef NORMAL_LOC
  v_normal = mat3(transforms.view) * in_normal;
#endif
#ifdef TANGENT_LOC
  v_tangent = mat3(transforms.view) * in_tangent.xyz;
#endif
#ifdef POSITION_LOC
  v_position = in_position;
#endif
#ifdef CURVATURE_LOC
  v_mean_curvature = in_mean_curvature;
#endif
#ifdef DEPTH_LOC
  // Linear in view space, hence exact under perspective-correct interpolation.
  v_depth = -(transforms.view * vec4(in_position, 1.0)).z;
#endif
}
