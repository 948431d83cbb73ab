// requires: screen_rows half_rows
// Reading a flood of the distance passes (docs/style-format.md, "Distance to contours"; the CPU
// twin is stylc::flood_seed in compiler/src/distance/jump_flood.cpp).

// A half-resolution flood's seed for full-resolution pixel px, as a full-resolution texel holds
// one ((x, y, 1, 0), or 0): the nearest to px of the two seeds each of the 3x3 texels around
// px / 2 holds ((x + 1, y + 1) pairs, 0 for none; rows as they go down the image, a texel's first
// before its second, the first strictly nearest).
void stylc_flood_offer(vec2 slot, ivec2 px, inout vec4 best, inout int best_d2) {
  if (!(slot.x >= 1.0)) return;
  ivec2 s = ivec2(slot) - 1;
  ivec2 e = s - px;
  int d2 = e.x * e.x + e.y * e.y;
  if (d2 < best_d2) {
    best_d2 = d2;
    best = vec4(vec2(s), 1.0, 0.0);
  }
}

vec4 stylc_flood_seed_half(sampler2D flood, ivec2 px, int height) {
  ivec2 t = stylc_half_texel(px, height);
  ivec2 size = textureSize(flood, 0);
  vec4 best = vec4(0.0);
  int best_d2 = 0x7fffffff;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = t + ivec2(dx, dy * STYLC_ROWS_DOWN);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      vec4 c = texelFetch(flood, q, 0);
      stylc_flood_offer(c.xy, px, best, best_d2);
      stylc_flood_offer(c.zw, px, best, best_d2);
    }
  }
  return best;
}

vec4 stylc_flood_seed(sampler2D flood, ivec2 px, int height, int stride) {
  return stride == 1 ? texelFetch(flood, px, 0) : stylc_flood_seed_half(flood, px, height);
}
