// What the style pass computes from the distance passes' floods (docs/style-format.md,
// "Distance to contours"; the CPU twin is compiler/src/distance/jump_flood.cpp).
const float STYLC_FAR = 1e30;

// Pixel px's distance, in pixels at 1080 lines, to the seed a flood texel holds; STYLC_FAR where
// it holds none or the seed is beyond the reach (the flood may find one farther).
float stylc_seed_distance(vec4 seed, ivec2 px, ivec2 size, float reach) {
  if (!(seed.z > 0.5)) return STYLC_FAR;
  vec2 e = vec2(ivec2(seed.xy) - px);
  float d = sqrt(e.x * e.x + e.y * e.y) * 1080.0 / float(size.y);
  return d <= reach ? d : STYLC_FAR;
}

float stylc_contour(float d, float width) { return min(d / width, 1.0); }
