// requires: curvature_map screen_rows
// quality.curvature_estimator: derivatives. The approximation of the stencil by the normal's
// screen-space derivatives within the 2x2 pixel quad: d n.x / dx and d n.y / dy, +y up the image,
// per pixel. It needs no neighbour image (a forward material has none without a prepass), but it
// makes no depth-jump test: at silhouettes it differences against the background, and over a
// triangle with linearly interpolated normals it is nearly constant, so the tessellation shows
// (docs/accuracy-vs-time.md measures it against the stencil). Derivatives need uniform control
// flow: it is computed at the top of main(), before any early return.
vec2 stylc_curvature_quad(vec3 n) {
  return vec2(dFdx(n.x), -float(STYLC_ROWS_DOWN) * dFdy(n.y));
}

// Mean curvature per unit of image height, as stylc_curvature() gives it, then mapped.
float stylc_curvature_quad_map(vec2 d, float height, float scale) {
  return stylc_curvature_map(scale * 0.5 * (d.x + d.y) * height);
}
