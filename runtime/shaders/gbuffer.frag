#version 450
// G-buffer fragment shader: writes the requested channels (see gbuffer.vert for the variant
// macros). Output locations are dense, in channel order, because they index the render
// pass's colour attachments. Alpha carries coverage: 1 wherever the surface is drawn, while
// the clear value leaves 0 in the background.

#ifdef NORMAL_LOC
layout(location = 0) in vec3 v_normal;
layout(location = NORMAL_LOC) out vec4 out_normal;
#endif
#ifdef TANGENT_LOC
layout(location = 1) in vec3 v_tangent;
layout(location = TANGENT_LOC) out vec4 out_tangent;
#endif
#ifdef POSITION_LOC
layout(location = 2) in vec3 v_position;
layout(location = POSITION_LOC) out vec4 out_position;
#endif
#ifdef DEPTH_LOC
layout(location = 3) in float v_depth;
layout(location = DEPTH_LOC) out float out_depth;
#endif
#ifdef CURVATURE_LOC
layout(location = 4) in float v_mean_curvature;
layout(location = CURVATURE_LOC) out float out_mean_curvature;
#endif

// Interpolating unit vectors shortens them, so they are renormalised. Opposite vertex
// vectors can cancel to zero on a folded triangle; `fallback` then stands in rather than NaN.
vec3 unit_or(vec3 v, vec3 fallback) {
  float len = length(v);
  return len > 1e-20 ? v / len : fallback;
}

void main() {
#ifdef NORMAL_LOC
  out_normal = vec4(unit_or(v_normal, vec3(0.0, 0.0, 1.0)), 1.0);  // fallback: facing the camera
#endif
#ifdef TANGENT_LOC
  out_tangent = vec4(unit_or(v_tangent, vec3(1.0, 0.0, 0.0)), 1.0);  // fallback: screen right
#endif
#ifdef POSITION_LOC
  out_position = vec4(v_position, 1.0);
#endif
#ifdef DEPTH_LOC
  out_depth = v_depth;
#endif
#ifdef CURVATURE_LOC
  out_mean_curvature = v_mean_curvature;
#endif
}
