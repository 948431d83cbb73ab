// requires: safe_normalize screen_rows
// The unit vector from the surface toward the eye, from the pixel's depth (docs/manifest.md):
// view = (tan(fov_y/2) * aspect, tan(fov_y/2), orthographic, 0).
vec3 stylc_view_vector(ivec2 px, ivec2 size, float depth, vec4 view) {
  vec2 ndc = vec2((float(px.x) + 0.5) / float(size.x) * 2.0 - 1.0,
                  float(STYLC_ROWS_DOWN) * (1.0 - (float(px.y) + 0.5) / float(size.y) * 2.0));
  vec3 p = vec3(ndc * view.xy * depth, -depth);
  return view.z > 0.5 ? vec3(0.0, 0.0, 1.0) : stylc_safe_normalize(-p, vec3(0.0, 0.0, 1.0));
}
