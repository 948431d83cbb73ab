// requires: curvature_map curvature_stencil
// Screen-space mean curvature of the view-space normal field (RR-9225 sec. 5.1, [Ver+11]):
// kappa = (d n.x / dx + d n.y / dy) / 2, x and y in units of the image height, so the value does
// not depend on the resolution. The stencil (quality.curvature_stencil, curvature_width) gives the
// two derivatives; quality.curvature_mapping maps s kappa to [0, 1].
float stylc_curvature(ivec2 px, ivec2 size, vec3 n, float depth, float scale) {
  vec2 d = stylc_curvature_derivatives(px, size, n, depth);
  float kappa = 0.5 * (d.x + d.y) / float(STYLC_CURVATURE_WIDTH) * float(size.y);
  return stylc_curvature_map(scale * kappa);
}
