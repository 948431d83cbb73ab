// requires: curvature_map
// quality.curvature_estimator: mesh. The mesh's own mean curvature h (per vertex, interpolated;
// 1 / model units) in the stencil's units, per unit of image height: the image is 2 view.y depth
// model units tall at this depth in perspective (2 view.y in orthographic), so kappa = h times
// that. Unlike the stencil it ignores foreshortening, so it keeps its value up to the
// silhouette, and it does not show the tessellation.
float stylc_curvature_mesh(float h, float depth, vec4 view, float scale) {
  float height = 2.0 * view.y * (view.z > 0.5 ? 1.0 : depth);
  return stylc_curvature_map(scale * h * height);
}
