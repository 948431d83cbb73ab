#include "stylc/noise.h"

#include <algorithm>
#include <cmath>

#include "no_fp_contract.h"

namespace stylc {
namespace noise_detail {
namespace {

constexpr float kTwo32 = 0x1p32f;
constexpr float kTwo31 = 0x1p31f;
constexpr float kInvTwo32 = 0x1p-32f;
constexpr float kInvTwo24 = 0x1p-24f;
// Worley F1 is mapped to [0, 1] in units of a cell's half diagonal, sqrt(3) / 2: the largest F1
// of a regular grid (regularity 1), so that case fills [0, 1] exactly.
constexpr float kInvHalfDiagonal = 1.1547005383792515f;  // 2 / sqrt(3)

// An integer-valued float to its value mod 2^32. Every step is exact: scaling by 2^-32 and 2^32,
// trunc, and the subtractions (Sterbenz, or both operands multiples of 256 beyond 2^31), so the
// int conversion is always in range and the GLSL gets the same bits.
uint32_t wrap_integer(float v) {
  float r = v - kTwo32 * std::trunc(v * kInvTwo32);
  if (r >= kTwo31) r -= kTwo32;
  if (r < -kTwo31) r += kTwo32;
  return static_cast<uint32_t>(static_cast<int32_t>(r));
}

// t^3 (t (6 t - 15) + 10): C2 at the cell faces (Perlin 2002).
float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float lerp(float a, float b, float t) { return a + t * (b - a); }

// Improved Perlin's 12 cube-edge gradients (16 entries, 4 repeated) as a table: see
// gradient_dot.
constexpr float kGradients[16][3] = {{1, 1, 0},  {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                     {1, 0, -1}, {-1, 0, -1}, {0, 1, 1},  {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                     {1, 1, 0},  {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};

uint32_t corner_hash(const std::array<uint32_t, 3>& c, uint32_t i, uint32_t j, uint32_t k, uint32_t key) {
  return pcg4d({c[0] + i, c[1] + j, c[2] + k, key})[0];
}

// NaN fails every comparison, so it takes `otherwise`.
float clamp_or(float x, float lo, float hi, float otherwise) {
  return x >= lo ? (x <= hi ? x : hi) : (x < lo ? lo : otherwise);
}

}  // namespace

float amplitude_map(float n, float amplitude) {
  float a = clamp_or(amplitude, 0.0f, 16.0f, 0.0f);
  return std::clamp(0.5f + a * (n - 0.5f), 0.0f, 1.0f);
}

std::array<uint32_t, 4> pcg4d(std::array<uint32_t, 4> v) {
  // Four scalars rather than a loop over the array: GCC's SSE2 vectorization of the multiplies
  // (no pmulld before SSE4.1) made this three times slower.
  uint32_t x = v[0] * 1664525u + 1013904223u, y = v[1] * 1664525u + 1013904223u;
  uint32_t z = v[2] * 1664525u + 1013904223u, w = v[3] * 1664525u + 1013904223u;
  x += y * w;
  y += z * x;
  z += x * y;
  w += y * z;
  x ^= x >> 16;
  y ^= y >> 16;
  z ^= z >> 16;
  w ^= w >> 16;
  x += y * w;
  y += z * x;
  z += x * y;
  w += y * z;
  return {x, y, z, w};
}

float gradient_dot(uint32_t h, float x, float y, float z) {
  // The GLSL picks the two signed coordinates with selects; the table avoids three unpredictable
  // branches per corner (2.5x faster here) and gives the same value: x * 0 adds a zero, the
  // +-1 products are exact and the addition commutes.
  const float* g = kGradients[h >> 28];
  return g[0] * x + g[1] * y + g[2] * z;
}

uint32_t octave_key(int32_t seed, int octave) {
  // The golden-ratio step keeps consecutive octaves' keys far apart; PCG4D does the mixing.
  return static_cast<uint32_t>(seed) + static_cast<uint32_t>(octave) * 0x9E3779B9u;
}

float clamp_coordinate(float x) {
  if (std::abs(x) <= kMaxCoordinate) return x;
  return x > 0.0f ? kMaxCoordinate : (x < 0.0f ? -kMaxCoordinate : 0.0f);
}

float clamp_frequency(float f) {
  if (std::abs(f) <= kMaxFrequency) return f;
  return f > 0.0f ? kMaxFrequency : (f < 0.0f ? -kMaxFrequency : 0.0f);
}

float octave_frequency(float frequency, float lacunarity, int octave) {
  float f = clamp_frequency(frequency);
  for (int k = 0; k < octave; ++k) f = clamp_frequency(f * lacunarity);
  return f;
}

float two_product_error_dekker(float a, float b, float hi) {
  const float ca = 4097.0f * a, cb = 4097.0f * b;  // 2^12 + 1: halves of 12 significant bits
  const float ah = ca - (ca - a), al = a - ah;
  const float bh = cb - (cb - b), bl = b - bh;
  return al * bl - (((hi - ah * bh) - al * bh) - ah * bl);
}

LatticeCoord split_lattice(float x, float frequency) {
  // TwoProduct: hi + lo == x * frequency exactly (no overflow: |x| <= 2^60, |f| <= 2^64).
  float hi = x * frequency;
  float lo = std::fma(x, frequency, -hi);
  float fh = std::floor(hi);
  float fl = std::floor(lo);
  // Both differences are exact; their sum is the one rounding of the whole split.
  float t = (hi - fh) + (lo - fl);
  uint32_t cell = wrap_integer(fh) + wrap_integer(fl);
  if (t >= 1.0f) {
    t -= 1.0f;
    cell += 1u;
  }
  return {cell, t};
}

float perlin(const std::array<uint32_t, 3>& c, const std::array<float, 3>& t, uint32_t key) {
  const float x = t[0], y = t[1], z = t[2];
  const float x1 = x - 1.0f, y1 = y - 1.0f, z1 = z - 1.0f;
  float n000 = gradient_dot(corner_hash(c, 0, 0, 0, key), x, y, z);
  float n100 = gradient_dot(corner_hash(c, 1, 0, 0, key), x1, y, z);
  float n010 = gradient_dot(corner_hash(c, 0, 1, 0, key), x, y1, z);
  float n110 = gradient_dot(corner_hash(c, 1, 1, 0, key), x1, y1, z);
  float n001 = gradient_dot(corner_hash(c, 0, 0, 1, key), x, y, z1);
  float n101 = gradient_dot(corner_hash(c, 1, 0, 1, key), x1, y, z1);
  float n011 = gradient_dot(corner_hash(c, 0, 1, 1, key), x, y1, z1);
  float n111 = gradient_dot(corner_hash(c, 1, 1, 1, key), x1, y1, z1);
  float u = fade(x), v = fade(y), w = fade(z);
  float nx00 = lerp(n000, n100, u);
  float nx10 = lerp(n010, n110, u);
  float nx01 = lerp(n001, n101, u);
  float nx11 = lerp(n011, n111, u);
  float nxy0 = lerp(nx00, nx10, v);
  float nxy1 = lerp(nx01, nx11, v);
  return lerp(nxy0, nxy1, w);
}

std::array<float, 3> cellular_offset(uint32_t key) {
  auto h = pcg4d({key, 0x632BE5ABu, 0x85EBCA6Bu, 0xC2B2AE35u});
  return {static_cast<float>(h[0] >> 20) * 0x1p-12f, static_cast<float>(h[1] >> 20) * 0x1p-12f,
          static_cast<float>(h[2] >> 20) * 0x1p-12f};
}

float worley_f1(const std::array<uint32_t, 3>& c, const std::array<float, 3>& t, float regularity,
                uint32_t key) {
  const float jitter = 1.0f - clamp_or(regularity, 0.0f, 1.0f, 0.5f);
  // One feature point per cell and a 3x3x3 search: every point beyond the block is more than one
  // cell away, so the block's F1 is exact wherever it is below sqrt(3) / 2, the top of the mapping.
  float best = 27.0f;  // above any squared distance inside the block (at most 12)
  for (int k = -1; k <= 1; ++k)
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        auto h = pcg4d({c[0] + static_cast<uint32_t>(i), c[1] + static_cast<uint32_t>(j),
                        c[2] + static_cast<uint32_t>(k), key});
        // The top 24 bits convert to float exactly.
        float fx = 0.5f + jitter * (static_cast<float>(h[0] >> 8) * kInvTwo24 - 0.5f);
        float fy = 0.5f + jitter * (static_cast<float>(h[1] >> 8) * kInvTwo24 - 0.5f);
        float fz = 0.5f + jitter * (static_cast<float>(h[2] >> 8) * kInvTwo24 - 0.5f);
        float dx = (static_cast<float>(i) + fx) - t[0];
        float dy = (static_cast<float>(j) + fy) - t[1];
        float dz = (static_cast<float>(k) + fz) - t[2];
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
  return std::sqrt(best);
}

float subpixel_weight(float frequency, float footprint) {
  if (!(footprint > 0.0f)) return 1.0f;
  return std::clamp(2.0f - 4.0f * (frequency * footprint), 0.0f, 1.0f);
}

float fbm(const NoiseParams& p, float x, float y, float z, float footprint) {
  x = clamp_coordinate(x);
  y = clamp_coordinate(y);
  z = clamp_coordinate(z);
  const int octaves = std::clamp(p.octaves, 1, kMaxOctaves);
  const float gain = clamp_or(p.gain, 0.0f, 1.0f, 0.0f);
  float f = clamp_frequency(p.frequency);
  float sum = 0.0f, norm = 0.0f, a = 1.0f;
  for (int k = 0; k < octaves; ++k) {
    // The normalization keeps every octave, so dropping fine ones low-passes the field instead
    // of raising its contrast. Frequencies never fall (lacunarity >= 1): once an octave's weight
    // is 0, every later one's is too.
    const float w = subpixel_weight(f, footprint);
    if (w > 0.0f) {
      LatticeCoord sx = split_lattice(x, f), sy = split_lattice(y, f), sz = split_lattice(z, f);
      sum += (a * w) * perlin({sx.cell, sy.cell, sz.cell}, {sx.frac, sy.frac, sz.frac}, octave_key(p.seed, k));
    }
    norm += a;
    a *= gain;
    f = clamp_frequency(f * p.lacunarity);
  }
  return sum / norm;  // norm >= 1: the first octave's weight is 1
}

}  // namespace noise_detail

double evaluate_noise(const NoiseParams& p, float x, float y, float z, float footprint) {
  using namespace noise_detail;
  float n;
  if (p.type == NoiseParams::Type::Gradient) {
    n = 0.5f + 0.5f * fbm(p, x, y, z, footprint);
  } else {
    const float f = clamp_frequency(p.frequency);
    const uint32_t key = octave_key(p.seed, 0);
    const auto offset = cellular_offset(key);
    const float xyz[3] = {clamp_coordinate(x), clamp_coordinate(y), clamp_coordinate(z)};
    std::array<uint32_t, 3> cell;
    std::array<float, 3> frac;
    for (int i = 0; i < 3; ++i) {
      LatticeCoord s = split_lattice(xyz[i], f);
      // t + offset rounds at most once (offset has 12 fraction bits); the carry is exact.
      float t = s.frac + offset[i];
      cell[i] = s.cell;
      if (t >= 1.0f) {
        t -= 1.0f;
        cell[i] += 1u;
      }
      frac[i] = t;
    }
    n = std::min(worley_f1(cell, frac, p.regularity, key) * kInvHalfDiagonal, 1.0f);
  }
  return amplitude_map(n, p.amplitude);
}

}  // namespace stylc
