// requires: noise_common
// float stylc_noise_gradient(vec3 p, float frequency, int octaves, float lacunarity, float gain,
//                            float amplitude, uint seed, float footprint)
// fBm of improved Perlin noise at model-space p, d in [0, 1] with mean 0.5 (docs/noise.md).
// octaves is clamped to 1..16, gain to [0, 1]; seed is the style's int32 as its two's-complement
// uint. footprint > 0 (quality.noise_subpixel: drop) fades out the octaves finer than a pixel.
// CPU reference: stylc::evaluate_noise (compiler/src/noise/solid_noise.cpp).

// Improved Perlin's 12 cube-edge gradients (16 entries, 4 repeated), from the hash's top four
// bits: components are 0 or +-1, so the dot product is exact and needs no normalization.
float stylc_noise_grad(uint h, vec3 t) {
  uint b = h >> 28u;
  float u = b < 8u ? t.x : t.y;
  float v = b < 4u ? t.y : ((b == 12u || b == 14u) ? t.x : t.z);
  return ((b & 1u) == 0u ? u : -u) + ((b & 2u) == 0u ? v : -v);
}

float stylc_noise_corner(uvec3 c, uvec3 o, uint key, vec3 t) {
  return stylc_noise_grad(stylc_pcg4d(uvec4(c + o, key)).x, t);
}

// One octave in about [-1, 1]; the interpolation is written out (not mix()) so that it is the
// same formula as the CPU's.
float stylc_noise_perlin(uvec3 c, vec3 t, uint key) {
  vec3 s = t - 1.0;
  float n000 = stylc_noise_corner(c, uvec3(0u, 0u, 0u), key, vec3(t.x, t.y, t.z));
  float n100 = stylc_noise_corner(c, uvec3(1u, 0u, 0u), key, vec3(s.x, t.y, t.z));
  float n010 = stylc_noise_corner(c, uvec3(0u, 1u, 0u), key, vec3(t.x, s.y, t.z));
  float n110 = stylc_noise_corner(c, uvec3(1u, 1u, 0u), key, vec3(s.x, s.y, t.z));
  float n001 = stylc_noise_corner(c, uvec3(0u, 0u, 1u), key, vec3(t.x, t.y, s.z));
  float n101 = stylc_noise_corner(c, uvec3(1u, 0u, 1u), key, vec3(s.x, t.y, s.z));
  float n011 = stylc_noise_corner(c, uvec3(0u, 1u, 1u), key, vec3(t.x, s.y, s.z));
  float n111 = stylc_noise_corner(c, uvec3(1u, 1u, 1u), key, vec3(s.x, s.y, s.z));
  // Quintic fade: C2 across cell faces (Perlin 2002).
  vec3 w = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
  float nx00 = n000 + w.x * (n100 - n000);
  float nx10 = n010 + w.x * (n110 - n010);
  float nx01 = n001 + w.x * (n101 - n001);
  float nx11 = n011 + w.x * (n111 - n011);
  float nxy0 = nx00 + w.y * (nx10 - nx00);
  float nxy1 = nx01 + w.y * (nx11 - nx01);
  return nxy0 + w.z * (nxy1 - nxy0);
}

// 1 up to a quarter cycle per pixel, 0 from half a cycle (Nyquist) on; 1 for footprint 0.
float stylc_noise_subpixel_weight(float f, float footprint) {
  return footprint > 0.0 ? clamp(2.0 - 4.0 * (f * footprint), 0.0, 1.0) : 1.0;
}

float stylc_noise_gradient(vec3 p, float frequency, int octaves, float lacunarity, float gain, float amplitude, uint seed,
                           float footprint) {
  vec3 q = stylc_noise_clamp_position(p);
  int count = clamp(octaves, 1, 16);
  float g = gain >= 0.0 ? min(gain, 1.0) : 0.0;
  // Octave k's frequency is frequency * lacunarity^k by repeated float multiplication, exactly
  // as on the CPU: the split's cell depends on every bit of it.
  float f = stylc_noise_clamp_frequency(frequency);
  float sum = 0.0;
  float norm = 0.0;
  float a = 1.0;
  for (int k = 0; k < count; ++k) {
    // Every octave stays in the normalization, so dropping fine ones low-passes the field.
    float w = stylc_noise_subpixel_weight(f, footprint);
    if (w > 0.0) {
      uvec3 cell;
      vec3 t;
      stylc_noise_split(q, f, cell, t);
      sum += (a * w) * stylc_noise_perlin(cell, t, stylc_noise_octave_key(seed, k));
    }
    norm += a;
    a *= g;
    f = stylc_noise_clamp_frequency(f * lacunarity);
  }
  // norm >= 1 (the first octave's weight), so the division is safe.
  return stylc_noise_amplitude(0.5 + 0.5 * (sum / norm), amplitude);
}
