// requires: noise_common noise_gradient
// float stylc_noise_zoom(vec3 p, float view_height, float frequency, int octaves, float gain,
//                        float amplitude, uint seed)
// space: screen (docs/noise.md, "Zoom-coherent noise"): gradient noise at object-space p whose
// half-octave levels follow s = log2(frequency / view_height), so that it keeps `frequency`
// cycles per view height on screen under zoom. view_height: stylc_noise_view_height().
// CPU reference: stylc::evaluate_zoom_noise (compiler/src/noise/zoom_noise.cpp).

// The view's height in object units at this depth (u.view: docs/manifest.md; u.object.w = 1 / radius).
float stylc_noise_view_height(float depth, vec4 view, float inv_radius) {
  return 2.0 * view.y * (view.z > 0.5 ? 1.0 : depth) * inv_radius;
}

float stylc_noise_zoom(vec3 p, float view_height, float frequency, int octaves, float gain, float amplitude, uint seed) {
  vec3 q = stylc_noise_clamp_position(p);
  int count = clamp(octaves, 1, 16);
  float log_gain = log2(gain >= 0.0625 ? min(gain, 1.0) : 0.0625);
  float h = view_height > 0.0 && view_height <= 3.4e38 ? view_height : 1.0;
  float f = frequency > 0.0 && frequency <= 3.4e38 ? frequency : 1.0;
  float s = clamp(log2(f / h), -48.0, 48.0);
  float u = 2.0 * s - float(count + 1);
  float first = floor(u);
  float t = u - first;
  float sum = 0.0;
  float energy = 0.0;
  for (int i = 1; i <= 2 * count + 2; ++i) {
    float r = float(i) - t;
    float e = clamp(0.5 * min(r, float(2 * count + 2) - r), 0.0, 1.0);
    e = e * e * (3.0 - 2.0 * e);
    if (e > 0.0) {
      // Level j: frequency 2^(j/2) exactly (the exponent's bits, times the float nearest sqrt(2)).
      int j = int(first) + i;
      float fj = uintBitsToFloat(uint((j >> 1) + 127) << 23u) * ((j & 1) != 0 ? 1.41421356 : 1.0);
      float a = sqrt(e) * exp2((0.5 * r) * log_gain);
      uvec3 cell;
      vec3 frac;
      stylc_noise_split(q, fj, cell, frac);
      sum += a * stylc_noise_perlin(cell, frac, stylc_noise_octave_key(seed, j));
      energy += a * a;
    }
  }
  // energy > 0: the level at r = 2 - t has e >= 1/2 and a >= 1/16.
  return stylc_noise_amplitude(0.5 + 0.5 * (sum / sqrt(energy)), amplitude);
}
