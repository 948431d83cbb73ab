// Shared by the solid noises (docs/noise.md); compiler/src/noise/solid_noise.cpp is the CPU
// reference and repeats every operation here in the same order, so keep the two in step.
//   uvec4 stylc_pcg4d(uvec4 v)
//   uint  stylc_noise_octave_key(uint seed, int octave)
//   vec3  stylc_noise_clamp_position(vec3 p)
//   float stylc_noise_clamp_frequency(float f)
//   uvec3 stylc_noise_wrap(vec3 v)
//   void  stylc_noise_split(vec3 p, float f, out uvec3 cell, out vec3 frac)
//   float stylc_noise_amplitude(float n, float amplitude)
// Everything here must run at full float32 precision (never mediump): the split needs all 24 bits.

// Integer hashing only: uint arithmetic wraps mod 2^32 identically on every GPU and in C++,
// where sin/fract hashes lose their bits at large coordinates and differ between vendors.
// PCG4D, Jarzynski and Olano, JCGT 2020; the fourth lane carries the seed and octave.
uvec4 stylc_pcg4d(uvec4 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

// The golden-ratio step keeps consecutive octaves' keys far apart; PCG4D does the mixing.
uint stylc_noise_octave_key(uint seed, int octave) {
  return seed + uint(octave) * 0x9E3779B9u;
}

// |p| <= 2^60 and |f| <= 2^64 keep p * f below 2^124, so no octave overflows to inf. The
// comparisons fail for NaN, which becomes 0 (where the driver keeps NaN semantics).
vec3 stylc_noise_clamp_position(vec3 p) {
  const vec3 L = vec3(1152921504606846976.0);
  vec3 outside = mix(mix(vec3(0.0), -L, lessThan(p, vec3(0.0))), L, greaterThan(p, vec3(0.0)));
  return mix(outside, p, lessThanEqual(abs(p), L));
}

float stylc_noise_clamp_frequency(float f) {
  const float L = 18446744073709551616.0;
  return abs(f) <= L ? f : (f > 0.0 ? L : (f < 0.0 ? -L : 0.0));
}

// An integer-valued float mod 2^32. Each step is exact (power-of-two scaling, trunc, Sterbenz
// subtraction, multiples of 256 beyond 2^31), so int() is always in range and matches the CPU.
uvec3 stylc_noise_wrap(vec3 v) {
  precise vec3 r = v - 4294967296.0 * trunc(v * 2.3283064365386963e-10);
  r -= 4294967296.0 * vec3(greaterThanEqual(r, vec3(2147483648.0)));
  r += 4294967296.0 * vec3(lessThan(r, vec3(-2147483648.0)));
  return uvec3(ivec3(r));
}

// p * f as lattice cell + fraction without losing the fraction to float32 rounding: at p = 1e5,
// f = 100 the product's ulp is a whole cell. TwoProduct gives hi + lo == p * f exactly; each
// part's floor and remainder are exact, and the remainders' sum is the only rounding.
// lo comes from Dekker's product (Veltkamp's 12 + 12 bit halves), not fma(): Vulkan lets fma() be
// a multiply and an add (lavapipe's is), which makes lo 0. `precise` keeps the driver from
// fusing or reassociating any of it; the CPU's std::fma gives the same lo, bit for bit.
// frac is in [0, 1] (1 only when a tiny negative lo rounds up), cell wraps mod 2^32.
void stylc_noise_split(vec3 p, float f, out uvec3 cell, out vec3 frac) {
  precise vec3 hi = p * f;
  precise vec3 cp = 4097.0 * p;
  precise vec3 ph = cp - (cp - p);
  precise vec3 pl = p - ph;
  precise float cf = 4097.0 * f;
  precise float fh = cf - (cf - f);
  precise float fl = f - fh;
  precise vec3 lo = pl * fl - (((hi - ph * fh) - pl * fh) - ph * fl);
  precise vec3 ih = floor(hi);
  precise vec3 il = floor(lo);
  precise vec3 t = (hi - ih) + (lo - il);
  bvec3 carry = greaterThanEqual(t, vec3(1.0));
  cell = stylc_noise_wrap(ih) + stylc_noise_wrap(il) + uvec3(carry);
  frac = t - vec3(carry);
}

// Spec: d = clamp(0.5 + amplitude (n - 0.5), 0, 1), amplitude in [0, 16].
float stylc_noise_amplitude(float n, float amplitude) {
  float a = amplitude >= 0.0 ? min(amplitude, 16.0) : 0.0;
  return clamp(0.5 + a * (n - 0.5), 0.0, 1.0);
}
