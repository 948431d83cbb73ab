// requires: contour_seed half_rows
// The contour test (stylc_contour_pixel) of the four pixels of a half-resolution texel's block,
// from one read of the twelve pixels they and their neighbours cover: the seed pass at half
// resolution reads each of them once instead of up to five times. base: the block's top-left
// pixel; seed[k]: pixel base + (k % 2, k / 2) as rows go down.
void stylc_contour_block(ivec2 base, ivec2 size, out bool seed[4]) {
  // The 4x4 window around the block, rows as they go down from the one above it; corners unread.
  bool inside[16];
  float coverage[16], depth[16];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      int i = r * 4 + c;
      ivec2 q = base + ivec2(c - 1, (r - 1) * STYLC_ROWS_DOWN);
      bool corner = (r == 0 || r == 3) && (c == 0 || c == 3);
      inside[i] = !corner && all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size));
      coverage[i] = inside[i] ? texelFetch(g_normal, q, 0).a : 0.0;
      depth[i] = inside[i] ? texelFetch(g_depth, q, 0).r : 0.0;
    }
  }
  const ivec2 offsets[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  for (int k = 0; k < 4; ++k) {
    int p = (k / 2 + 1) * 4 + k % 2 + 1;
    seed[k] = false;
    if (!inside[p] || !(coverage[p] > 0.5)) continue;
    for (int n = 0; n < 4; ++n) {
      int q = p + offsets[n].y * 4 + offsets[n].x;
      if (inside[q] && (!(coverage[q] > 0.5) || stylc_contour_jump(depth[p], depth[q]))) seed[k] = true;
    }
  }
}
