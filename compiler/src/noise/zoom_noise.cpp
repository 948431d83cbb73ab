// space: screen, the CPU twin of templates/lib/noise_zoom.glsl (docs/noise.md, "Zoom-coherent
// noise"): an infinite-zoom blend of gradient octaves after Bénard, Bousseau and Thollot (I3D 2009).
#include <algorithm>
#include <cmath>

#include "stylc/noise.h"

#include "no_fp_contract.h"

namespace stylc {
namespace noise_detail {
namespace {

// s is clamped so that every octave's frequency 2^j stays a normal float well inside the split's
// range (|j| <= 48 + 9).
constexpr float kMaxZoomLevel = 48.0f;
// Level j's frequency: 2^(j / 2), exact (a power of two times the float nearest sqrt(2)).
constexpr float kSqrt2 = 1.41421356f;

}  // namespace

float zoom_view_height(float depth, float view_y, float view_z, float inv_radius) {
  return 2.0f * view_y * (view_z > 0.5f ? 1.0f : depth) * inv_radius;
}

float zoom_gain(float gain) { return gain >= 0.0625f ? std::min(gain, 1.0f) : 0.0625f; }

float zoom_energy(float r, int octaves) {
  const float e = std::clamp(0.5f * std::min(r, static_cast<float>(2 * octaves + 2) - r), 0.0f, 1.0f);
  return e * e * (3.0f - 2.0f * e);
}

ZoomBand zoom_band(float frequency, float view_height, int octaves) {
  // A view height that is not a positive finite number (background, a broken depth) counts as 1:
  // the noise stays finite and continuous, it only loses its zoom there.
  const float h = view_height > 0.0f && view_height <= 3.4e38f ? view_height : 1.0f;
  const float f = frequency > 0.0f && frequency <= 3.4e38f ? frequency : 1.0f;
  // NaN cannot reach here; the clamp keeps infinities (f / h overflowing) in range.
  const float s = std::clamp(std::log2(f / h), -kMaxZoomLevel, kMaxZoomLevel);
  const float u = 2.0f * s - static_cast<float>(octaves + 1);
  const float first = std::floor(u);
  return {static_cast<int>(first), u - first};
}

}  // namespace noise_detail

double evaluate_zoom_noise(const NoiseParams& p, float x, float y, float z, float view_height) {
  using namespace noise_detail;
  x = clamp_coordinate(x);
  y = clamp_coordinate(y);
  z = clamp_coordinate(z);
  const int octaves = std::clamp(p.octaves, 1, kMaxOctaves);
  const float log_gain = std::log2(zoom_gain(p.gain));
  const ZoomBand band = zoom_band(p.frequency, view_height, octaves);
  float sum = 0.0f, energy = 0.0f;
  for (int i = 1; i <= 2 * octaves + 2; ++i) {
    const float r = static_cast<float>(i) - band.t;
    const float e = zoom_energy(r, octaves);
    if (!(e > 0.0f)) continue;
    // Level j is the same function of the surface at every zoom (its frequency and key depend on
    // j alone), so only its weight moves with s: the blend is continuous in s.
    const int j = band.first + i;
    const float f = std::ldexp((j & 1) != 0 ? kSqrt2 : 1.0f, j >> 1);
    const float a = std::sqrt(e) * std::exp2((0.5f * r) * log_gain);
    LatticeCoord sx = split_lattice(x, f), sy = split_lattice(y, f), sz = split_lattice(z, f);
    sum += a * perlin({sx.cell, sy.cell, sz.cell}, {sx.frac, sy.frac, sz.frac}, octave_key(p.seed, j));
    energy += a * a;
  }
  // energy > 0: the level at r = 2 - t has e >= S(1/2) = 1/2 and a >= 1/16.
  const float n = sum / std::sqrt(energy);
  return amplitude_map(0.5f + 0.5f * n, p.amplitude);
}

}  // namespace stylc
