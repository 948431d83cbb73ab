// requires: curvature_common
// The 3x3 box (quality.curvature_stencil: box): the cross's one-sided rule on the centre row and
// column (weight 2), plus central differences on the two rows (columns) beside it (weight 1 each,
// where both ends are usable), Sobel-like: smoother than the cross, twice the fetches.
const int STYLC_CURVATURE_WIDTH = {{width}};

vec2 stylc_curvature_derivatives(ivec2 px, ivec2 size, vec3 n, float depth) {
  const int w = STYLC_CURVATURE_WIDTH;
  bool ue, uw, un, us, une, unw, use, usw;
  vec3 e = stylc_curvature_neighbour(px, size, ivec2(w, 0), n, depth, ue);
  vec3 west = stylc_curvature_neighbour(px, size, ivec2(-w, 0), n, depth, uw);
  vec3 north = stylc_curvature_neighbour(px, size, ivec2(0, -w), n, depth, un);
  vec3 south = stylc_curvature_neighbour(px, size, ivec2(0, w), n, depth, us);
  vec3 ne = stylc_curvature_neighbour(px, size, ivec2(w, -w), n, depth, une);
  vec3 nw = stylc_curvature_neighbour(px, size, ivec2(-w, -w), n, depth, unw);
  vec3 se = stylc_curvature_neighbour(px, size, ivec2(w, w), n, depth, use);
  vec3 sw = stylc_curvature_neighbour(px, size, ivec2(-w, w), n, depth, usw);
  float dx = 2.0 * stylc_curvature_difference(e.x, ue, west.x, uw, n.x);
  float wx = 2.0;
  if (une && unw) { dx += 0.5 * (ne.x - nw.x); wx += 1.0; }
  if (use && usw) { dx += 0.5 * (se.x - sw.x); wx += 1.0; }
  float dy = 2.0 * stylc_curvature_difference(north.y, un, south.y, us, n.y);
  float wy = 2.0;
  if (une && use) { dy += 0.5 * (ne.y - se.y); wy += 1.0; }
  if (unw && usw) { dy += 0.5 * (nw.y - sw.y); wy += 1.0; }
  return vec2(dx / wx, dy / wy);
}
