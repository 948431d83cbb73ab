// requires: noise_common
// float stylc_noise_cellular(vec3 p, float frequency, float regularity, float amplitude, uint seed)
// Worley F1 at model-space p, d = min(F1 / (sqrt(3) / 2), 1) in cell units before the amplitude
// (docs/noise.md). regularity is clamped to [0, 1]: 1 puts every feature point at its cell centre
// (of the lattice shifted by the seed's offset).
// seed is the style's int32 as its two's-complement uint. CPU reference: stylc::evaluate_noise.

float stylc_noise_cellular(vec3 p, float frequency, float regularity, float amplitude, uint seed) {
  uvec3 cell;
  vec3 t;
  stylc_noise_split(stylc_noise_clamp_position(p), stylc_noise_clamp_frequency(frequency), cell, t);
  uint key = stylc_noise_octave_key(seed, 0);
  // A per-seed shift of the lattice (12 fraction bits, so the sum rounds at most once): without
  // it every seed shares the grid and regular cells line up from one seed to the next.
  uvec4 hs = stylc_pcg4d(uvec4(key, 0x632BE5ABu, 0x85EBCA6Bu, 0xC2B2AE35u));
  precise vec3 shifted = t + vec3(hs.xyz >> 20u) * 2.44140625e-04;
  bvec3 carry = greaterThanEqual(shifted, vec3(1.0));
  cell += uvec3(carry);
  t = shifted - vec3(carry);
  float jitter = 1.0 - (regularity >= 0.0 ? min(regularity, 1.0) : (regularity < 0.0 ? 0.0 : 0.5));
  // One feature point per cell and a 3x3x3 search: every point beyond the block is more than one
  // cell away, so the block's F1 is exact wherever it is below sqrt(3) / 2, the top of the mapping.
  float best = 27.0;
  for (int k = -1; k <= 1; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        ivec3 o = ivec3(i, j, k);
        uvec4 h = stylc_pcg4d(uvec4(cell + uvec3(o), key));
        // The top 24 bits convert to float exactly.
        vec3 fp = 0.5 + jitter * (vec3(h.xyz >> 8u) * 5.9604644775390625e-08 - 0.5);
        vec3 dl = (vec3(o) + fp) - t;
        best = min(best, dot(dl, dl));
      }
    }
  }
  // sqrt(3) / 2 is the largest F1 of a regular grid, so regularity 1 fills [0, 1] exactly.
  return stylc_noise_amplitude(min(sqrt(best) * 1.1547005383792515, 1.0), amplitude);
}
