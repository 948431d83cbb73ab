// requires: half_rows
// quality.lic_resolution: half. The LIC passes filter at the even pixels only: texel h of a LIC
// image holds the smeared noise at pixel 2h in .r and the surface key there (depth where
// covered, NaN elsewhere) in .g. A pixel takes the bilinear mean of the one, two or four texels
// around it, each counted only where its key is on the pixel's own surface (within the same 5 %
// depth jump that ends a streamline): no streak bleeds across a silhouette or a fold. Where none
// is, the plain bilinear mean. The C++ twin is stylc::lic_upsample (compiler/src/lic/
// lic_kernel.cpp), the same float32 operations in the same order. (A Catmull-Rom cubic across
// the streaks lowered the mean error by 10 to 30 %; its 16 taps cost more than the quarter of
// the LIC saves, docs/noise.md.)
//
//   float stylc_lic_upsample(sampler2D lic, ivec2 px, float zp, int height)
//       px: the full-resolution pixel (covered); zp: its depth; height: the image's. Computed
//       with rows going down on every target (lib/half_rows.glsl), so the same texels in the
//       same order.
float stylc_lic_upsample(sampler2D lic, ivec2 px, float zp, int height) {
  ivec2 last = textureSize(lic, 0) - 1;       // an odd last pixel of an even size has one side
  ivec2 p = STYLC_ROWS_DOWN > 0 ? px : ivec2(px.x, height - 1 - px.y);
  ivec2 h0 = p / 2;                           // p >= 0
  ivec2 odd = p - 2 * h0;                     // 1 where p lies between two even pixels
  float jump = 0.05 * zp;
  float w = (odd.x == 1 ? 0.5 : 1.0) * (odd.y == 1 ? 0.5 : 1.0);
  float sum_w = 0.0;
  float sum = 0.0;
  float plain = 0.0;
  for (int j = 0; j <= odd.y; ++j) {
    for (int i = 0; i <= odd.x; ++i) {
      ivec2 q = min(h0 + ivec2(i, j), last);
      vec4 t = texelFetch(lic, STYLC_ROWS_DOWN > 0 ? q : ivec2(q.x, last.y - q.y), 0);
      plain += w * t.r;
      if (abs(t.g - zp) <= jump) {  // a NaN key fails
        sum_w += w;
        sum += w * t.r;
      }
    }
  }
  return sum_w > 0.0 ? sum / sum_w : plain;
}
