// requires: curvature_common
// The 5-tap cross (quality.curvature_stencil: cross): the four neighbours STYLC_CURVATURE_WIDTH
// pixels away along the axes. Image rows grow downward and view-space y grows upward: +y is the
// row above.
const int STYLC_CURVATURE_WIDTH = {{width}};

vec2 stylc_curvature_derivatives(ivec2 px, ivec2 size, vec3 n, float depth) {
  const int w = STYLC_CURVATURE_WIDTH;
  bool ue, uw, un, us;
  vec3 e = stylc_curvature_neighbour(px, size, ivec2(w, 0), n, depth, ue);
  vec3 west = stylc_curvature_neighbour(px, size, ivec2(-w, 0), n, depth, uw);
  vec3 north = stylc_curvature_neighbour(px, size, ivec2(0, -w), n, depth, un);
  vec3 south = stylc_curvature_neighbour(px, size, ivec2(0, w), n, depth, us);
  return vec2(stylc_curvature_difference(e.x, ue, west.x, uw, n.x),
              stylc_curvature_difference(north.y, un, south.y, us, n.y));
}
