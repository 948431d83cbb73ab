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

// space: screen: gradient noise at object-space (x, y, z) whose octaves follow the zoom, so that
// it keeps `frequency` cycles per view height on screen (docs/noise.md, "Zoom-coherent noise").
// view_height: zoom_view_height() of the pixel. Octaves are independent and their weights are
// normalized by the root of their energy, so the variance is that of one octave at every zoom.
// lacunarity is 2 in this space; a cellular `p` is evaluated as gradient noise.
double evaluate_zoom_noise(const NoiseParams& p, float x, float y, float z, float view_height);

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
// n in [0, 1] to d: clamp(0.5 + amplitude (n - 0.5), 0, 1), amplitude clamped to [0, 16] (NaN: 0).
float amplitude_map(float n, float amplitude);

// space: screen (docs/noise.md, "Zoom-coherent noise"). s = log2(frequency / view_height) in
// octaves picks the levels: level j (object-space frequency 2^(j/2), key octave_key(seed, j)) sits
// at r = j - 2s + octaves + 1 half-octave steps into the band (0, 2 octaves + 2), whose energy weight
// ramps up over its first octave and down over its last with smoothstep (ramps one step apart sum
// to 1), so the blend is continuous in s and its spectrum keeps its shape.
struct ZoomBand {
  int first;  // the levels are first + i for i = 1 .. 2 octaves + 2
  float t;    // fract: level first + i sits at r = i - t
};
ZoomBand zoom_band(float frequency, float view_height, int octaves);
float zoom_energy(float r, int octaves);
// The gain in this space: an amplitude ratio per octave, clamped to [1/16, 1] (NaN: 1/16).
float zoom_gain(float gain);
// The view's height in object units at a pixel of view-space depth `depth`: 2 view.y depth (a
// perspective view) or 2 view.y (orthographic, view.z > 0.5), times 1 / radius.
float zoom_view_height(float depth, float view_y, float view_z, float inv_radius);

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
