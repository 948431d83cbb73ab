// The seeds of the distance passes (docs/style-format.md, "Distance to contours"; the CPU twin
// is compiler/src/distance/jump_flood.cpp). Reads g_normal (coverage) and g_depth.
const float STYLC_CONTOUR_DEPTH_JUMP = 0.05;

bool stylc_contour_covered(ivec2 p) { return texelFetch(g_normal, p, 0).a > 0.5; }

// The curvature stencil's relative depth jump, from the nearer side (so both sides agree); a
// depth that is not finite makes none.
bool stylc_contour_jump(float dp, float dq) {
  if (isnan(dp) || isinf(dp) || isnan(dq) || isinf(dq)) return false;
  return abs(dq - dp) > STYLC_CONTOUR_DEPTH_JUMP * min(dp, dq);
}

// A covered pixel beside an uncovered one or across a depth jump; the image border is not a contour.
bool stylc_contour_pixel(ivec2 p, ivec2 size) {
  if (!stylc_contour_covered(p)) return false;
  float d = texelFetch(g_depth, p, 0).r;
  const ivec2 offsets[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  for (int i = 0; i < 4; ++i) {
    ivec2 q = p + offsets[i];
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    if (!stylc_contour_covered(q) || stylc_contour_jump(d, texelFetch(g_depth, q, 0).r)) return true;
  }
  return false;
}
