// quality.noise_subpixel: drop. The model-space size of this pixel: along each screen axis, the
// distance to the nearer covered neighbour's position (the nearer, so a silhouette or a fold on
// one side does not count), then the larger of the two axes; 0 (keep every octave) where no
// neighbour is covered. runtime/reference/reference_evaluator.cpp computes the same.
float stylc_noise_axis_footprint(ivec2 px, ivec2 size, ivec2 d, vec3 p) {
  float best = -1.0;
  for (int s = -1; s <= 1; s += 2) {
    ivec2 q = px + s * d;
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    vec4 pq = texelFetch(g_position, q, 0);
    if (!(pq.a > 0.5)) continue;
    float dist = length(pq.xyz - p);
    best = best < 0.0 ? dist : min(best, dist);
  }
  return max(best, 0.0);
}

float stylc_noise_footprint(ivec2 px, ivec2 size, vec3 p) {
  return max(stylc_noise_axis_footprint(px, size, ivec2(1, 0), p), stylc_noise_axis_footprint(px, size, ivec2(0, 1), p));
}
