#pragma once
// Solid procedural noise (RR-9225 sec. 6; spec "Noise"): the CPU reference of the GLSL snippets
// templates/lib/noise_common.glsl, noise_gradient.glsl and noise_cellular.glsl. Both sides run the
// same algorithm operation for operation (docs/noise.md lists what must match): the lattice split
// and the hash are bit-exact between them, the interpolation agrees to a few float32 ulps.
#include <array>
#include <algorithm>
#include <cstdint>

#include "stylc/style.h"

namespace stylc {

// Mirrors resolve/style.h's Noise without depending on it, so the runtime's reference evaluator
// can use it alone.
struct NoiseParams {
  enum class Type { Gradient, Cellular } type = Type::Gradient;
  float frequency = 1;
  int octaves = 1;  // 1..16; clamped
  float lacunarity = 2;
  float gain = 0.5f;
  float amplitude = 1;
  float regularity = 0.5f;  // cellular: 1 = feature points on the cell centres
  int32_t seed = 0;
};

// d in [0, 1] at model-space position (x, y, z), finite for every input (NaN positions count as 0).
// `footprint` > 0 (quality.noise_subpixel: drop) is the model-space size of the pixel: gradient
// octaves fade out as their frequency times it goes from 0.25 to 0.5, and finer ones are skipped.
double evaluate_noise(const NoiseParams& p, float x, float y, float z, float footprint = 0);

// The building blocks, exposed for tests and for documentation of what the GLSL must reproduce.
namespace noise_detail {

inline constexpr int kMaxOctaves = 16;
// |position| and |frequency| are clamped to these so p * f (<= 2^124) never overflows float32.
inline constexpr float kMaxCoordinate = 0x1p60f;
inline constexpr float kMaxFrequency = 0x1p64f;

// An octave's weight under quality.noise_subpixel: drop: 1 up to a quarter cycle per pixel, 0
// from half a cycle (Nyquist) on, linear between; 1 when footprint is 0 (keep every octave).
float subpixel_weight(float frequency, float footprint);

// PCG4D (Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020), wrapping uint32.
std::array<uint32_t, 4> pcg4d(std::array<uint32_t, 4> v);

// Improved Perlin's gradient (Perlin 2002: 12 cube-edge directions, 16 entries) picked by the
// hash's top four bits, dotted with (x, y, z). Components are 0 or +-1: no normalization.
float gradient_dot(uint32_t hash, float x, float y, float z);

// The hash key of octave k: the fourth PCG4D input next to the cell's three lattice coordinates.
uint32_t octave_key(int32_t seed, int octave);

// x * frequency split exactly into a lattice cell (mod 2^32, two's complement) and a fraction in
// [0, 1] (1 only in a rounding corner case, where the noise is continuous anyway).
struct LatticeCoord {
  uint32_t cell;
  float frac;
};
LatticeCoord split_lattice(float x, float frequency);
// What the GLSL computes instead of fma(a, b, -hi), whose fusing Vulkan does not guarantee:
// Dekker's exact product error from Veltkamp halves. Equal to std::fma(a, b, -hi) for hi = a * b
// whenever nothing underflows (|a|, |b| within the clamps above).
float two_product_error_dekker(float a, float b, float hi);

float clamp_coordinate(float x);  // NaN -> 0, +-inf and beyond +-2^60 -> +-2^60
float clamp_frequency(float f);   // NaN -> 0, beyond +-2^64 -> +-2^64
// Octave k's frequency: frequency * lacunarity^k by repeated float32 multiplication, clamped.
float octave_frequency(float frequency, float lacunarity, int octave);

// One octave of improved Perlin noise at a split position, in about [-1, 1].
float perlin(const std::array<uint32_t, 3>& cell, const std::array<float, 3>& frac, uint32_t key);
// The cellular lattice's shift for a key, in cells, multiples of 2^-12 in [0, 1): without it every
// seed would share the grid, and regular cells (regularity 0.5: correlation 0.37 between seeds)
// would line up from one seed to the next.
std::array<float, 3> cellular_offset(uint32_t key);
// Worley F1 at a split (and shifted) position, in cell units (0 at a feature point).
float worley_f1(const std::array<uint32_t, 3>& cell, const std::array<float, 3>& frac, float regularity,
                uint32_t key);
// fBm sum / sum of amplitudes, in about [-1, 1], before the mapping to [0, 1].
float fbm(const NoiseParams& p, float x, float y, float z);

}  // namespace noise_detail
// A style's noise as the float parameters both the shader and the CPU reference use, with
// quality.noise_octaves_max applied, so the two evaluate exactly the same function.
inline NoiseParams noise_params(const Noise& n, const Quality& q) {
  NoiseParams p;
  p.type = n.type == Noise::Type::Cellular ? NoiseParams::Type::Cellular : NoiseParams::Type::Gradient;
  p.frequency = static_cast<float>(n.frequency);
  p.octaves = std::min(n.octaves, q.noise_octaves_max);
  p.lacunarity = static_cast<float>(n.lacunarity);
  p.gain = static_cast<float>(n.gain);
  p.amplitude = static_cast<float>(n.amplitude);
  p.regularity = static_cast<float>(n.regularity);
  p.seed = n.seed;
  return p;
}

}  // namespace stylc
