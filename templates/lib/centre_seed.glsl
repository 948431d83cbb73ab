// requires: contour_seed flood_seed
// A centre-line pixel: a neighbour on the same surface that sees its nearest contour pixel from a
// direction more than 100 degrees away from this one's. A contour pixel's nearest is itself: a
// full-resolution flood holds it, a half-resolution one may have kept two others of its block,
// so there the rule asks the G-buffer.
const float STYLC_CENTRE_COS = -0.173648178;  // cos(100 degrees)
bool stylc_centre_pixel(ivec2 p, ivec2 size, sampler2D contour_flood, int stride) {
  if (!stylc_contour_covered(p) || (stride == 2 && stylc_contour_pixel(p, size))) return false;
  vec4 cp = stylc_flood_seed(contour_flood, p, size.y, stride);
  if (!(cp.z > 0.5)) return false;
  ivec2 a = ivec2(cp.xy) - p;
  float a2 = float(a.x * a.x + a.y * a.y);
  if (!(a2 > 0.0)) return false;
  float d = texelFetch(g_depth, p, 0).r;
  const ivec2 offsets[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  for (int i = 0; i < 4; ++i) {
    ivec2 q = p + offsets[i];
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    if (!stylc_contour_covered(q) || stylc_contour_jump(d, texelFetch(g_depth, q, 0).r)) continue;
    if (stride == 2 && stylc_contour_pixel(q, size)) continue;
    vec4 cq = stylc_flood_seed(contour_flood, q, size.y, stride);
    if (!(cq.z > 0.5)) continue;
    ivec2 b = ivec2(cq.xy) - q;
    float b2 = float(b.x * b.x + b.y * b.y);
    if (b2 > 0.0 && float(a.x * b.x + a.y * b.y) < STYLC_CENTRE_COS * sqrt(a2 * b2)) return true;
  }
  return false;
}
