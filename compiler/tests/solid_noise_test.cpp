#include "stylc/noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "stylc/spirv.h"
#include "test_util.h"
#include "emit/template_library.h"

namespace stylc {
namespace {

using noise_detail::LatticeCoord;
using Type = NoiseParams::Type;

NoiseParams gradient(float frequency = 1, int octaves = 1, int32_t seed = 0) {
  NoiseParams p;
  p.frequency = frequency;
  p.octaves = octaves;
  p.seed = seed;
  return p;
}

NoiseParams cellular(float frequency, float regularity, int32_t seed = 0) {
  NoiseParams p;
  p.type = Type::Cellular;
  p.frequency = frequency;
  p.regularity = regularity;
  p.seed = seed;
  return p;
}

struct Stats {
  double mean = 0, std = 0, min = 1, max = 0;
  bool all_finite_in_range = true;
};

Stats sample(const NoiseParams& p, int count, float extent, uint32_t rng_seed = 1) {
  std::mt19937 rng(rng_seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  double s = 0, s2 = 0;
  Stats st;
  for (int i = 0; i < count; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    double d = evaluate_noise(p, x, y, z);
    if (!std::isfinite(d) || d < 0 || d > 1) st.all_finite_in_range = false;
    s += d;
    s2 += d * d;
    st.min = std::min(st.min, d);
    st.max = std::max(st.max, d);
  }
  st.mean = s / count;
  st.std = std::sqrt(std::max(0.0, s2 / count - st.mean * st.mean));
  return st;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size();
  mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

std::vector<double> field(const NoiseParams& p, int count, float extent) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<double> out;
  for (int i = 0; i < count; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    out.push_back(evaluate_noise(p, x, y, z));
  }
  return out;
}

// The split computed independently in double, where a float product is exact (24 + 24 bits).
struct ExactSplit {
  uint32_t cell;
  double frac;
};
ExactSplit exact_split(float x, float f) {
  double prod = static_cast<double>(x) * static_cast<double>(f);
  double fl = std::floor(prod);
  double m = std::fmod(fl, 4294967296.0);  // exact
  if (m < 0) m += 4294967296.0;
  return {static_cast<uint32_t>(m), prod - fl};
}

// The largest slope of d per cell is 1.46 for one octave (measured over 2M pairs, docs/noise.md);
// this bound leaves a margin and is still far below what a discontinuity would show.
constexpr double kGradientSlope = 2.5;
constexpr double kCellularSlope = 1.1547005383792515 * 1.01;  // 2 / sqrt(3): F1 is 1-Lipschitz

TEST(SolidNoise, ValuesAreFiniteInRangeWithTheDocumentedMeans) {
  struct Case {
    const char* what;
    NoiseParams p;
    float extent;
    int count;
    double mean_lo, mean_hi;  // mean_lo > mean_hi: range only (amplitude != 1)
  };
  NoiseParams extreme = gradient(100, 16);
  extreme.lacunarity = 16;
  extreme.gain = 1;
  extreme.amplitude = 16;
  NoiseParams widest = gradient(1e6f, 16);
  widest.lacunarity = 16;
  NoiseParams grain = gradient(8, 3, 7);
  NoiseParams fine = gradient(60, 8, -123456);
  NoiseParams cell_loud = cellular(1e6f, 0, 9);
  cell_loud.amplitude = 16;
  const Case cases[] = {
      {"gradient defaults", gradient(), 100, 100000, 0.45, 0.55},
      {"gradient grain", grain, 100, 100000, 0.45, 0.55},
      {"gradient 8 octaves, far", fine, 1e5f, 100000, 0.45, 0.55},
      {"gradient 16 octaves, lacunarity 16, gain 1, amplitude 16", extreme, 1e3f, 20000, 1, 0},
      {"gradient frequency 1e6, 16 octaves, lacunarity 16", widest, 1e6f, 20000, 1, 0},
      {"cellular regularity 0", cellular(12, 0), 100, 100000, 0.55, 0.65},
      {"cellular regularity 0.5", cellular(12, 0.5f, 3), 1e5f, 100000, 0.52, 0.62},
      {"cellular regularity 1", cellular(12, 1), 100, 100000, 0.50, 0.60},
      {"cellular frequency 1e6, amplitude 16", cell_loud, 1e6f, 20000, 1, 0},
  };
  for (const auto& c : cases) {
    Stats st = sample(c.p, c.count, c.extent);
    EXPECT_TRUE(st.all_finite_in_range) << c.what;
    if (c.mean_lo <= c.mean_hi) {
      EXPECT_GT(st.mean, c.mean_lo) << c.what;
      EXPECT_LT(st.mean, c.mean_hi) << c.what;
      EXPECT_GT(st.std, 0.05) << c.what;  // not a constant
    }
  }
}

TEST(SolidNoise, NoNanOrInfForAnyFiniteOrSpecialInput) {
  const float inf = std::numeric_limits<float>::infinity();
  const float specials[] = {0.0f, -0.0f, 1e-45f, -1e-38f, 0.5f, -1.0f, 1e4f, -1e5f, 1e6f, -1e6f, 16777217.0f,
                            2147483648.0f, -2147483904.0f, 1e18f, -3e30f, 3.4e38f, -3.4e38f, inf, -inf,
                            std::numeric_limits<float>::quiet_NaN()};
  std::vector<NoiseParams> params = {gradient(), gradient(1e6f, 16, -1), cellular(1, 0), cellular(1e6f, 1, 5)};
  params[1].lacunarity = 16;
  params[1].gain = 1;
  params[1].amplitude = 16;
  NoiseParams out_of_range = gradient(std::numeric_limits<float>::max(), 99);
  out_of_range.lacunarity = 1e30f;
  out_of_range.gain = 7;
  out_of_range.amplitude = -3;
  params.push_back(out_of_range);
  // The octave frequency chain saturates instead of overflowing: 1e6 * 16^15 > 2^64.
  EXPECT_EQ(noise_detail::octave_frequency(1e6f, 16, 15), noise_detail::kMaxFrequency);
  EXPECT_EQ(noise_detail::octave_frequency(8, 2, 3), 64.0f);
  for (const auto& p : params)
    for (float x : specials)
      for (float y : {0.25f, x})
        for (float z : {-0.75f, x}) {
          double d = evaluate_noise(p, x, y, z);
          EXPECT_TRUE(std::isfinite(d) && d >= 0 && d <= 1) << x << " " << y << " " << z << " -> " << d;
        }
}

TEST(SolidNoise, SplitIsExactForEveryMagnitude) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> mantissa(1, 2);
  std::uniform_int_distribution<int> exponent(-20, 60);
  std::uniform_int_distribution<int> fexponent(-10, 64);
  for (int i = 0; i < 200000; ++i) {
    float x = std::ldexp(mantissa(rng), exponent(rng)) * (rng() & 1 ? -1.0f : 1.0f);
    float f = std::min(std::ldexp(mantissa(rng), fexponent(rng)), noise_detail::kMaxFrequency);
    if (i % 4 == 0) f = std::ldexp(mantissa(rng), 6);  // ~100, the spec's high frequencies
    if (i % 8 == 1) x = std::nextafter(std::floor(x), x < 0 ? -INFINITY : INFINITY);  // near a cell face
    LatticeCoord s = noise_detail::split_lattice(x, f);
    ExactSplit e = exact_split(x, f);
    // The GLSL's fma-free product error is the CPU's fma error (both exact unless the error
    // underflows, which moves the fraction by less than 2^-100).
    const float hi = x * f;
    if (std::abs(hi) >= 0x1p-100f) {
      ASSERT_EQ(noise_detail::two_product_error_dekker(x, f, hi), std::fma(x, f, -hi)) << x << " * " << f;
    }
    ASSERT_TRUE(s.frac >= 0.0f && s.frac <= 1.0f) << x << " * " << f;
    // Same point: cells equal, or one apart when the fraction rounded to the face (carry).
    double diff = static_cast<double>(static_cast<int32_t>(s.cell - e.cell)) + (s.frac - e.frac);
    ASSERT_LE(std::abs(diff), 0x1p-23) << x << " * " << f << ": cell " << s.cell << " vs " << e.cell << ", frac "
                                         << s.frac << " vs " << e.frac;
  }
  // Where naive float32 loses the whole fraction: 100000.0078125 * 100 = 10000000.78125.
  LatticeCoord s = noise_detail::split_lattice(100000.0078125f, 100.0f);
  EXPECT_EQ(s.cell, 10000000u);
  EXPECT_EQ(s.frac, 0.78125f);
  EXPECT_EQ(std::floor(100000.0078125f * 100.0f), 10000001.0f);  // what naive float32 would use
  // Negative cells are two's complement, huge ones wrap mod 2^32.
  EXPECT_EQ(noise_detail::split_lattice(-0.25f, 1).cell, 0xFFFFFFFFu);
  EXPECT_EQ(noise_detail::split_lattice(-0.25f, 1).frac, 0.75f);
  EXPECT_EQ(noise_detail::split_lattice(1e6f, noise_detail::kMaxFrequency).cell, 0u);
  EXPECT_EQ(noise_detail::split_lattice(4294967296.0f + 1024.0f, 1).cell, 1024u);
}

TEST(SolidNoise, OctavesAreDecorrelatedAndOneOctaveIsOnePerlinEvaluation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-50, 50);
  for (int i = 0; i < 2000; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    NoiseParams p = gradient(3, 1, 42);
    auto sx = noise_detail::split_lattice(x, 3), sy = noise_detail::split_lattice(y, 3),
         sz = noise_detail::split_lattice(z, 3);
    float n = noise_detail::perlin({sx.cell, sy.cell, sz.cell}, {sx.frac, sy.frac, sz.frac},
                                   noise_detail::octave_key(42, 0));
    ASSERT_EQ(evaluate_noise(p, x, y, z), static_cast<double>(0.5f + 0.5f * n));
    // gain 0 weighs the octaves above the first by 0: the same value exactly.
    NoiseParams silent = gradient(3, 8, 42);
    silent.gain = 0;
    ASSERT_EQ(evaluate_noise(silent, x, y, z), evaluate_noise(p, x, y, z));
  }
  // Same lattice point, consecutive octaves' keys: unrelated values.
  std::vector<double> a, b;
  for (int i = 0; i < 20000; ++i) {
    std::array<uint32_t, 3> c = {static_cast<uint32_t>(rng()), static_cast<uint32_t>(rng()), static_cast<uint32_t>(rng())};
    std::array<float, 3> t = {0.3f, 0.6f, 0.2f};
    a.push_back(noise_detail::perlin(c, t, noise_detail::octave_key(0, 0)));
    b.push_back(noise_detail::perlin(c, t, noise_detail::octave_key(0, 1)));
  }
  EXPECT_LT(std::abs(correlation(a, b)), 0.05);
  for (int k = 1; k < noise_detail::kMaxOctaves; ++k)
    EXPECT_NE(noise_detail::octave_key(7, k), noise_detail::octave_key(7, k - 1));
}

TEST(SolidNoise, MoreOctavesAddHighFrequencyEnergy) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-50, 50);
  std::uniform_real_distribution<float> dir(-1, 1);
  std::vector<std::array<float, 6>> pairs;
  for (int i = 0; i < 20000; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    pairs.push_back({x, y, z, x + 1e-3f * dir(rng), y + 1e-3f * dir(rng), z + 1e-3f * dir(rng)});
  }
  // The fBm sum is normalized by the sum of amplitudes, which lowers the overall contrast as
  // octaves are added: compare the small-step difference relative to the field's deviation.
  double previous = 0;
  for (int octaves : {1, 2, 4, 8}) {
    NoiseParams p = gradient(1, octaves);
    double mad = 0, s = 0, s2 = 0;
    for (const auto& q : pairs) {
      double a = evaluate_noise(p, q[0], q[1], q[2]);
      mad += std::abs(a - evaluate_noise(p, q[3], q[4], q[5]));
      s += a;
      s2 += a * a;
    }
    double n = static_cast<double>(pairs.size());
    double roughness = (mad / n) / std::sqrt(s2 / n - (s / n) * (s / n));
    EXPECT_GT(roughness, previous * 1.2) << octaves << " octaves";
    previous = roughness;
  }
}

// quality.noise_subpixel: drop: octaves fade out between a quarter and half a cycle per pixel,
// the normalization keeps every octave (the mean stays 0.5), and footprint 0 changes nothing.
TEST(SolidNoise, SubpixelOctavesFadeOutWithTheFootprint) {
  EXPECT_EQ(noise_detail::subpixel_weight(4, 0), 1.0f);
  EXPECT_EQ(noise_detail::subpixel_weight(4, 0.25f / 4), 1.0f);
  EXPECT_EQ(noise_detail::subpixel_weight(4, 0.5f / 4), 0.0f);
  EXPECT_NEAR(noise_detail::subpixel_weight(4, 0.375f / 4), 0.5f, 1e-6);
  EXPECT_EQ(noise_detail::subpixel_weight(4, std::numeric_limits<float>::quiet_NaN()), 1.0f);
  NoiseParams four;
  four.frequency = 4;
  four.octaves = 4;
  NoiseParams two = four;
  two.octaves = 2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-3, 3);
  for (int i = 0; i < 2000; ++i) {
    const float x = u(rng), y = u(rng), z = u(rng);
    EXPECT_EQ(evaluate_noise(four, x, y, z, 0), evaluate_noise(four, x, y, z));
    // Every octave beyond Nyquist: the field is its mean.
    EXPECT_EQ(evaluate_noise(four, x, y, z, 0.125f), 0.5);
    // Octaves 0 and 1 kept whole (f * footprint <= 0.25), 2 and 3 dropped: the two-octave field
    // with the four-octave normalization (1.875 against 1.5).
    const double dropped = evaluate_noise(four, x, y, z, 0.03125f) - 0.5;
    const double kept = evaluate_noise(two, x, y, z) - 0.5;
    EXPECT_NEAR(dropped * 1.875, kept * 1.5, 2e-6);
  }
}

TEST(SolidNoise, SeedsGiveUnrelatedFieldsAndTheSameSeedTheSameField) {
  for (Type type : {Type::Gradient, Type::Cellular}) {
    NoiseParams a = type == Type::Gradient ? gradient(2, 3, 0) : cellular(2, 0, 0);
    auto base = field(a, 20000, 50);
    EXPECT_EQ(base, field(a, 20000, 50));
    for (int32_t seed : {1, -1, 2, 7, 0x7fffffff, static_cast<int32_t>(0x9E3779B9u)}) {
      NoiseParams b = a;
      b.seed = seed;
      double r = correlation(base, field(b, 20000, 50));
      EXPECT_LT(std::abs(r), 0.05) << "seed " << seed << (type == Type::Gradient ? " gradient" : " cellular");
    }
  }
  // Partly regular cells share the grid's structure: only the per-seed lattice shift separates
  // them, so one pair can correlate (0.27 at worst over 40 seeds at 0.5) but not on average.
  NoiseParams a = cellular(2, 0.5f, 0);
  auto base = field(a, 10000, 50);
  double sum = 0;
  for (int32_t seed = 1; seed <= 16; ++seed) {
    NoiseParams b = a;
    b.seed = seed;
    double r = correlation(base, field(b, 10000, 50));
    EXPECT_LT(std::abs(r), 0.4) << "seed " << seed;
    sum += r;
  }
  EXPECT_LT(std::abs(sum / 16), 0.05);
}

TEST(SolidNoise, GradientTableIsTheGlslSelection) {
  // noise_gradient.glsl's stylc_noise_grad, verbatim but for the types.
  auto glsl = [](uint32_t h, float x, float y, float z) {
    uint32_t b = h >> 28u;
    float u = b < 8u ? x : y;
    float v = b < 4u ? y : ((b == 12u || b == 14u) ? x : z);
    return ((b & 1u) == 0u ? u : -u) + ((b & 2u) == 0u ? v : -v);
  };
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  for (int i = 0; i < 100000; ++i) {
    uint32_t h = rng();
    float x = u(rng), y = u(rng), z = u(rng);
    ASSERT_EQ(noise_detail::gradient_dot(h, x, y, z), glsl(h, x, y, z)) << (h >> 28);
  }
}

TEST(SolidNoise, GradientSelectionIsUniform) {
  // The top four bits of the hash pick one of 16 gradients; a bias would show as a mean offset.
  int bins[16] = {};
  for (uint32_t z = 0; z < 10; ++z)
    for (uint32_t y = 0; y < 100; ++y)
      for (uint32_t x = 0; x < 160; ++x) ++bins[noise_detail::pcg4d({x, y, z, 0})[0] >> 28];
  for (int b : bins) EXPECT_NEAR(b, 10000, 400);
}

TEST(SolidNoise, GradientIsContinuousAcrossCellFaces) {
  for (int octaves : {1, 4}) {
    NoiseParams p = gradient(1, octaves, 3);
    double slope = 0, norm = 0, a = 1, f = 1;
    for (int k = 0; k < octaves; ++k, a *= 0.5, f *= 2) slope += a * f, norm += a;
    slope = kGradientSlope * slope / norm;
    // A dense walk over five cells and through a lattice corner.
    auto at = [&](int i) {
      float x = -0.5f + i * 1e-4f;
      return evaluate_noise(p, x, 0.25f + x * 0.5f, 1.0f + x);
    };
    double prev = at(0);
    for (int i = 1; i <= 50000; ++i) {
      double d = at(i);
      // The step is 1e-4 along x, 1.5e-4 in length (plus float rounding of the positions).
      ASSERT_LE(std::abs(d - prev), slope * 1.6e-4 + 1e-6) << i;
      prev = d;
    }
    // Either side of a face: adjacent floats.
    for (float face : {-3.0f, -1.0f, 0.0f, 1.0f, 2.0f, 17.0f}) {
      float below = std::nextafter(face, -INFINITY), above = std::nextafter(face, INFINITY);
      double at = evaluate_noise(p, face, face, face);
      EXPECT_NEAR(evaluate_noise(p, below, below, below), at, 1e-5) << face;
      EXPECT_NEAR(evaluate_noise(p, above, above, above), at, 1e-5) << face;
    }
  }
}

TEST(SolidNoise, GradientStaysContinuousAndAliveAtLargeCoordinates) {
  NoiseParams p = gradient(1, 1, 5);
  for (float base : {1e4f, 1e5f, 1e6f}) {
    // Consecutive floats: the finest step the G-buffer can hold there.
    float x = base, y = base * 0.5f, z = -base;
    double prev = evaluate_noise(p, x, y, z), lo = prev, hi = prev;
    for (int i = 0; i < 3000; ++i) {
      float nx = std::nextafter(x, INFINITY);
      double step = static_cast<double>(nx) - x;
      x = nx;
      double d = evaluate_noise(p, x, y, z);
      ASSERT_TRUE(std::isfinite(d));
      ASSERT_LE(std::abs(d - prev), kGradientSlope * step + 1e-6) << base << " + " << i << " ulps";
      prev = d;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    EXPECT_GT(hi - lo, 0.1) << base;
  }
  // frequency 100 at 1e5 and 1e6: a step of one ulp spans most of a cell, so no continuity to test,
  // but the noise must be the noise at the exact position. Naive float32 (floor(x * 100)) would
  // see a fraction of 0 for every x there: the noise on the lattice planes only.
  for (float base : {1e5f, 1e6f}) {
    NoiseParams q = gradient(100, 1, 5);
    float x = base;
    double lo = 1, hi = 0;
    for (int i = 0; i < 1000; ++i, x = std::nextafter(x, INFINITY)) {
      float y = 0.37f, z = base * 0.25f;
      double d = evaluate_noise(q, x, y, z);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      ExactSplit ex = exact_split(x, 100), ey = exact_split(y, 100), ez = exact_split(z, 100);
      float n = noise_detail::perlin({ex.cell, ey.cell, ez.cell},
                                     {static_cast<float>(ex.frac), static_cast<float>(ey.frac), static_cast<float>(ez.frac)},
                                     noise_detail::octave_key(5, 0));
      ASSERT_NEAR(d, 0.5 + 0.5 * n, 1e-5) << base << " + " << i << " ulps";
    }
    EXPECT_GT(hi - lo, 0.2) << base;
  }
}

TEST(SolidNoise, CellularIsContinuous) {
  for (float regularity : {0.0f, 0.5f, 1.0f}) {
    NoiseParams p = cellular(1, regularity, 2);
    auto at = [&](int i) {
      float x = 0.1f + i * 1e-4f;
      return evaluate_noise(p, x, 0.2f + 0.3f * x, 0.3f - 0.7f * x);
    };
    double prev = at(0);
    for (int i = 1; i <= 50000; ++i) {
      double d = at(i);
      ASSERT_LE(std::abs(d - prev), kCellularSlope * 1.3e-4 + 1e-6) << i;
      prev = d;
    }
  }
}

TEST(SolidNoise, RegularCellularHasItsFeaturePointsAtTheCellCentres) {
  NoiseParams p = cellular(4, 1, 77);
  // The lattice is shifted by the seed's offset (12 fraction bits): cell c's centre lies at
  // (c + 0.5 - offset) / 4 in model space, exactly representable for small c.
  const auto o = noise_detail::cellular_offset(noise_detail::octave_key(77, 0));
  EXPECT_NE(o, (noise_detail::cellular_offset(noise_detail::octave_key(78, 0))));
  for (float c : {-2.0f, 0.0f, 1.0f, 250.0f, 1999.0f}) {
    float cx = (c + 0.5f - o[0]) / 4, cy = (c + 0.5f - o[1]) / 4, cz = (-c + 0.5f - o[2]) / 4;
    EXPECT_EQ(evaluate_noise(p, cx, cy, cz), 0.0) << c;
    // A cell corner is sqrt(3)/2 from the nearest centres: the top of the mapping.
    EXPECT_NEAR(evaluate_noise(p, (c - o[0]) / 4, (c - o[1]) / 4, (c - o[2]) / 4), 1.0, 1e-6) << c;
  }
  // Everywhere: F1 is the distance to the nearest cell centre.
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-30, 30);
  for (int i = 0; i < 5000; ++i) {
    float v[3] = {u(rng), u(rng), u(rng)};
    float x = v[0], y = v[1], z = v[2];
    double f1 = 0;
    for (int k = 0; k < 3; ++k) {
      double t = static_cast<double>(v[k]) * 4 + o[k];
      double e = t - std::floor(t) - 0.5;
      f1 += e * e;
    }
    ASSERT_NEAR(evaluate_noise(p, x, y, z), std::min(std::sqrt(f1) / (std::sqrt(3.0) / 2), 1.0), 2e-6);
  }
  // Less regular: the feature points leave the centres.
  NoiseParams jittered = cellular(4, 0, 77);
  EXPECT_GT(evaluate_noise(jittered, (0.5f - o[0]) / 4, (0.5f - o[1]) / 4, (0.5f - o[2]) / 4), 0.0);
  // Another seed: the same regular grid, shifted.
  NoiseParams other = cellular(4, 1, 78);
  EXPECT_GT(evaluate_noise(other, (0.5f - o[0]) / 4, (0.5f - o[1]) / 4, (0.5f - o[2]) / 4), 0.0);
}

TEST(SolidNoise, AmplitudeScalesAroundOneHalf) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-20, 20);
  for (int i = 0; i < 2000; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    for (NoiseParams p : {gradient(2, 3, 1), cellular(2, 0.4f, 1)}) {
      double d1 = evaluate_noise(p, x, y, z);
      p.amplitude = 0;
      ASSERT_EQ(evaluate_noise(p, x, y, z), 0.5);
      p.amplitude = 3;
      ASSERT_NEAR(evaluate_noise(p, x, y, z), std::clamp(0.5 + 3 * (d1 - 0.5), 0.0, 1.0), 1e-6);
    }
  }
}

// Reference values of the CPU implementation. The GLSL must reproduce them (to ~1e-5) on every
// GPU; a change here means a change of the noise every existing style sees.
TEST(SolidNoise, ReferenceValuesAreStable) {
  struct Ref {
    NoiseParams p;
    float x, y, z;
    double d;
  };
  NoiseParams grain = gradient(8, 3, 7);
  NoiseParams strokes = gradient(60, 8, -5);
  const Ref refs[] = {
      {gradient(), 0.3f, -1.7f, 2.25f, 0.745610952},
      {grain, 0.3f, -1.7f, 2.25f, 0.489514410},
      {strokes, 12345.678f, -0.001f, 99999.5f, 0.495295554},
      {cellular(12, 0.5f, 3), 0.3f, -1.7f, 2.25f, 0.591057479},
      {cellular(12, 0.0f, -1), -4321.25f, 1e5f, 0.125f, 0.462357134},
      {gradient(1, 1, 123), 1e6f, -1e6f, 1e6f + 0.0625f, 0.531180680},
  };
  for (const auto& r : refs) EXPECT_NEAR(evaluate_noise(r.p, r.x, r.y, r.z), r.d, 1e-6) << r.x << " " << r.y << " " << r.z;
  // PCG4D of zero, checked against an independent implementation.
  EXPECT_EQ(noise_detail::pcg4d({0, 0, 0, 0}), (std::array<uint32_t, 4>{251852841u, 760645481u, 850445371u, 3542436074u}));
}

// --- GLSL -------------------------------------------------------------------------------------

std::string lib_file(const TemplateLibrary& lib, const std::string& name) {
  std::string text(lib.file("lib/" + name + ".glsl"));
  if (text.rfind("// requires:", 0) == 0) text = text.substr(text.find('\n') + 1);
  return text;
}

const char* kTestMain =
    "layout(location = 0) in vec3 position;\n"
    "layout(location = 1) flat in int octaves;\n"
    "layout(location = 0) out vec4 out_color;\n"
    "void main() {\n"
    "  float g = stylc_noise_gradient(position, 8.0, 3, 2.0, 0.5, 1.0, 7u, 0.0);\n"
    "  float h = stylc_noise_gradient(position, 60.0, octaves, 1.9, 0.6, 2.0, uint(-5), 0.01);\n"
    "  float c = stylc_noise_cellular(position, 12.0, 0.5, 1.0, 3u);\n"
    "  out_color = vec4(g, h, c, 1.0);\n"
    "}\n";

TEST(SolidNoiseGlsl, SnippetsCompileAndValidate) {
  TemplateLibrary lib;
  std::string glsl = "#version 450\n" + lib_file(lib, "noise_common") + lib_file(lib, "noise_gradient") +
                     lib_file(lib, "noise_cellular") + kTestMain;
  test::expect_spirv_keeps_precise(glsl);
}

TEST(SolidNoiseGlsl, RequiresLinesPullInTheCommonPart) {
  TemplateLibrary lib;
  for (const char* name : {"noise_gradient", "noise_cellular"}) {
    EXPECT_EQ(std::string(lib.file(std::string("lib/") + name + ".glsl")).rfind("// requires: noise_common\n", 0), 0u)
        << name;
    std::string body = lib.functions({name});
    EXPECT_NE(body.find("uvec4 stylc_pcg4d("), std::string::npos) << name;
    std::string call = std::string(name) == "noise_gradient" ? "stylc_noise_gradient(p, 4.0, 2, 2.0, 0.5, 1.0, 1u, 0.0)"
                                                             : "stylc_noise_cellular(p, 4.0, 0.5, 1.0, 1u)";
    std::string glsl = "#version 450\n" + body +
                       "layout(location = 0) in vec3 p;\nlayout(location = 0) out vec4 o;\n"
                       "void main() { o = vec4(" + call + "); }\n";
    std::string log;
    auto words = compile_glsl_fragment(glsl, log);
    ASSERT_TRUE(words) << name << "\n" << log;
    EXPECT_EQ(validate_spirv(*words), "") << name;
  }
}

// No GPU here: the agreement with the CPU rests on the GLSL being the same algorithm (the list
// in docs/noise.md). This catches one side's constants being edited without the other's.
TEST(SolidNoiseGlsl, UsesTheCpuConstantsAndNoFloatHash) {
  TemplateLibrary lib;
  std::string all = lib_file(lib, "noise_common") + lib_file(lib, "noise_gradient") + lib_file(lib, "noise_cellular");
  for (const char* needle :
       {"v * 1664525u + 1013904223u", "v ^= v >> 16u", "0x9E3779B9u", "h >> 28u", "b == 12u || b == 14u",
        "1152921504606846976.0", "18446744073709551616.0", "4294967296.0", "2147483648.0",
        "2.3283064365386963e-10", "5.9604644775390625e-08", "1.1547005383792515", "float best = 27.0",
        "min(amplitude, 16.0)", "uvec4(key, 0x632BE5ABu, 0x85EBCA6Bu, 0xC2B2AE35u)", "hs.xyz >> 20u", "h.xyz >> 8u",
        "2.44140625e-04", "clamp(octaves, 1, 16)", "precise vec3 cp = 4097.0 * p", "precise float cf = 4097.0 * f",
        "precise vec3 lo = pl * fl - (((hi - ph * fh) - pl * fh) - ph * fl)",
        "t * t * t * (t * (t * 6.0 - 15.0) + 10.0)"})
    EXPECT_NE(all.find(needle), std::string::npos) << needle;
  for (const char* banned : {"sin(", "fract(", "fma(p"}) EXPECT_EQ(all.find(banned), std::string::npos) << banned;
  static_assert(noise_detail::kMaxCoordinate == 1152921504606846976.0f);
  static_assert(noise_detail::kMaxFrequency == 18446744073709551616.0f);
  static_assert(0x1p-32f == 2.3283064365386963e-10f && 0x1p-24f == 5.9604644775390625e-08f);
}

}  // namespace
}  // namespace stylc
