// requires: safe_normalize screen_rows
// What every curvature stencil shares: which neighbours count, and the one-sided rule.
const float STYLC_DEPTH_JUMP = 0.05;

// A neighbour `offset` away is differenced only when it is in the image, covered, and on the same
// surface (no relative depth jump above STYLC_DEPTH_JUMP): one-sided differences, or none.
vec3 stylc_curvature_neighbour(ivec2 px, ivec2 size, ivec2 offset, vec3 n, float depth, out bool ok) {
  ivec2 q = px + ivec2(offset.x, offset.y * STYLC_ROWS_DOWN);  // offsets are written for rows going down
  ok = false;
  if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) return n;
  vec4 nq = texelFetch(g_normal, q, 0);
  float zq = texelFetch(g_depth, q, 0).r;
  ok = nq.a > 0.5 && abs(zq - depth) <= STYLC_DEPTH_JUMP * depth;
  return stylc_safe_normalize(nq.xyz, n);
}

// The difference across the centre c, per `width` pixels: central where both sides are usable.
float stylc_curvature_difference(float a, bool ua, float b, bool ub, float c) {
  if (ua && ub) return 0.5 * (a - b);
  if (ua) return a - c;
  if (ub) return c - b;
  return 0.0;
}
