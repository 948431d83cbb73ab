// requires: safe_normalize
// Screen-space mean curvature of the view-space normal field (RR-9225 sec. 5.1, [Ver+11]):
// kappa = (d n.x / dx + d n.y / dy) / 2, x and y in units of the image height, so the value does
// not depend on the resolution. A neighbour that is background or lies across a depth jump of
// more than STYLC_DEPTH_JUMP (relative) is not differenced: one-sided differences, or none.
const float STYLC_DEPTH_JUMP = 0.05;

float stylc_normal_derivative(ivec2 px, ivec2 size, ivec2 dir, vec2 axis, vec3 n, float depth) {
  ivec2 pa = clamp(px + dir, ivec2(0), size - 1);
  ivec2 pb = clamp(px - dir, ivec2(0), size - 1);
  vec4 na = texelFetch(g_normal, pa, 0);
  vec4 nb = texelFetch(g_normal, pb, 0);
  float za = texelFetch(g_depth, pa, 0).r;
  float zb = texelFetch(g_depth, pb, 0).r;
  float jump = STYLC_DEPTH_JUMP * depth;
  bool ua = na.a > 0.5 && abs(za - depth) <= jump && pa != px;
  bool ub = nb.a > 0.5 && abs(zb - depth) <= jump && pb != px;
  float c = dot(n.xy, axis);
  float a = dot(stylc_safe_normalize(na.xyz, n).xy, axis);
  float b = dot(stylc_safe_normalize(nb.xyz, n).xy, axis);
  if (ua && ub) return 0.5 * (a - b);
  if (ua) return a - c;
  if (ub) return c - b;
  return 0.0;
}

// p = 0.5 (1 + tanh(s kappa)) = 1 / (1 + exp(-2 s kappa)): no tanh overflow, and the exponent is
// clamped so exp stays finite for any scale.
float stylc_curvature(ivec2 px, ivec2 size, vec3 n, float depth, float scale) {
  // Image rows grow downward and view-space y grows upward: +y is the row above.
  float dx = stylc_normal_derivative(px, size, ivec2(1, 0), vec2(1.0, 0.0), n, depth);
  float dy = stylc_normal_derivative(px, size, ivec2(0, -1), vec2(0.0, 1.0), n, depth);
  float kappa = 0.5 * (dx + dy) * float(size.y);
  return 1.0 / (1.0 + exp(clamp(-2.0 * scale * kappa, -80.0, 80.0)));
}
