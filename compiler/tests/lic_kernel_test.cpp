#include "stylc/lic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "stylc/spirv.h"
#include "emit/glsl_writer.h"
#include "emit/template_library.h"

namespace stylc {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Every image the kernel reads; covered and at depth 1 unless a test says otherwise.
struct Scene {
  int w, h;
  std::vector<float> noise, guide, coverage, depth, tangent;
  Scene(int width, int height)
      : w(width), h(height), noise(w * h, 0.5f), guide(w * h, 0.0f), coverage(w * h, 1.0f), depth(w * h, 1.0f),
        tangent(w * h * 4, 0.0f) {}
  size_t at(int x, int y) const { return static_cast<size_t>(y) * w + x; }
  LicImages images() const {
    LicImages img;
    img.width = w;
    img.height = h;
    img.noise = noise.data();
    img.guide = guide.data();
    img.coverage = coverage.data();
    img.depth = depth.data();
    img.tangent = tangent.data();
    img.tangent_stride = 4;
    return img;
  }
  // White noise in [0, 1) from a fixed integer hash (the same on every platform).
  void random_noise(uint32_t seed) {
    for (size_t i = 0; i < noise.size(); ++i) {
      uint32_t v = static_cast<uint32_t>(i) * 747796405u + seed * 2891336453u + 1u;
      v = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
      v = (v >> 22u) ^ v;
      noise[i] = static_cast<float>(v >> 8) / 16777216.0f;
    }
  }
};

// Bilinear read at a real position (pixel centres at integers), for the measurements only.
double bilinear(const std::vector<float>& f, int w, double x, double y) {
  int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  double ax = x - x0, ay = y - y0;
  auto v = [&](int xx, int yy) { return static_cast<double>(f[static_cast<size_t>(yy) * w + xx]); };
  double top = v(x0, y0) + ax * (v(x0 + 1, y0) - v(x0, y0));
  double bottom = v(x0, y0 + 1) + ax * (v(x0 + 1, y0 + 1) - v(x0, y0 + 1));
  return top + ay * (bottom - top);
}

using Pixels = std::vector<std::pair<int, int>>;
using Dir = std::pair<double, double>;

// Normalized structure function along a unit direction field u: mean (f(p + u) - f(p))^2 over
// 2 var(f) = 1 - (correlation one pixel along u). About 1 for white noise, small where f has been
// smeared along u. Normalized by the image's own variance because averaging lowers the variance
// in every direction; what LIC must not do is correlate neighbours ACROSS the field.
template <class Field>
double structure(const std::vector<float>& f, int w, const Pixels& pixels, Field u) {
  double mean = 0, m2 = 0, sum = 0;
  for (auto [x, y] : pixels) mean += f[static_cast<size_t>(y) * w + x];
  mean /= static_cast<double>(pixels.size());
  for (auto [x, y] : pixels) {
    double c = f[static_cast<size_t>(y) * w + x];
    m2 += (c - mean) * (c - mean);
    Dir d = u(x, y);
    double diff = bilinear(f, w, x + d.first, y + d.second) - c;
    sum += diff * diff;
  }
  return sum / (2.0 * m2);
}

struct Anisotropy {
  double along_in, across_in, along_out, across_out;
  double along_ratio() const { return along_out / along_in; }
  double across_ratio() const { return across_out / across_in; }
};

// Structure along the screen field `u` (unit, x right, y down) and across it, before and after.
template <class Field>
Anisotropy measure(const Scene& s, const std::vector<float>& out, const Pixels& pixels, Field u) {
  auto across = [&](int x, int y) {
    Dir d = u(x, y);
    return Dir{-d.second, d.first};
  };
  return {structure(s.noise, s.w, pixels, u), structure(s.noise, s.w, pixels, across),
          structure(out, s.w, pixels, u), structure(out, s.w, pixels, across)};
}

// Pixels of a 128 x 128 image whose radius from the centre lies in [r0, r1].
Pixels annulus(int size, double r0, double r1) {
  Pixels p;
  double c = size / 2;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double r = std::hypot(x - c, y - c);
      if (r >= r0 && r <= r1) p.push_back({x, y});
    }
  return p;
}

Dir radial(int x, int y, int size) {
  double dx = x - size / 2, dy = y - size / 2, r = std::hypot(dx, dy);
  return {dx / r, dy / r};
}

void print(const char* what, const Anisotropy& a) {
  std::printf("[ lic      ] %s: along %.3f -> %.3f (x%.3f), across %.3f -> %.3f (x%.3f)\n", what, a.along_in,
              a.along_out, a.along_ratio(), a.across_in, a.across_out, a.across_ratio());
}

TEST(LicKernel, HannPolynomialIsTheHannWindow) {
  EXPECT_EQ(lic_hann(0.0f), 1.0f);
  double worst = 0;
  for (int i = -1000; i <= 1000; ++i) {
    float u = static_cast<float>(i) / 1000.0f;
    double exact = 0.5 * (1.0 + std::cos(kPi * u));
    worst = std::max(worst, std::fabs(lic_hann(u) - exact));
    EXPECT_GE(lic_hann(u), 0.0f);
    EXPECT_EQ(lic_hann(u), lic_hann(-u));
  }
  EXPECT_LT(worst, 3e-7);
  std::printf("[ lic      ] Hann polynomial: max |error| %.2g\n", worst);
}

TEST(LicKernel, ConstantNoiseStaysConstant) {
  Scene s(64, 64);
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) s.guide[s.at(x, y)] = static_cast<float>(std::hypot(x - 20.3, y - 37.9));
  for (float c : {0.37f, 1.0f, 0.0f, 123.456f}) {
    std::fill(s.noise.begin(), s.noise.end(), c);
    for (bool rot : {false, true}) {
      LicParams p{false, rot, 9.5f, 12};
      auto out = lic_image(s.images(), p);
      int smeared = 0;
      for (int y = 0; y < s.h; ++y)
        for (int x = 0; x < s.w; ++x) {
          float dx, dy;
          smeared += lic_direction(s.images(), p, x, y, dx, dy);
          EXPECT_NEAR(out[s.at(x, y)], c, 2e-6 * std::max(1.0f, c)) << x << "," << y;
        }
      EXPECT_GT(smeared, s.w * s.h - 5);
    }
  }
}

// g = distance from the centre: the gradient is radial, so it rotates through every angle.
TEST(LicKernel, RadialGuideSmearsAlongTheGradientAndRotate90Swaps) {
  const int n = 128;
  Scene s(n, n);
  s.random_noise(1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) s.guide[s.at(x, y)] = static_cast<float>(std::hypot(x - n / 2, y - n / 2));
  Pixels ring = annulus(n, 25, 55);
  auto rad = [&](int x, int y) { return radial(x, y, n); };
  auto out = lic_image(s.images(), LicParams{false, false, 6.0f, 6});
  Anisotropy a = measure(s, out, ring, rad);
  print("radial gradient", a);
  EXPECT_LT(a.along_ratio(), 0.25);
  EXPECT_GT(a.across_ratio(), 0.85);
  auto out90 = lic_image(s.images(), LicParams{false, true, 6.0f, 6});
  Anisotropy b = measure(s, out90, ring, rad);
  print("radial gradient, rotate 90", b);
  EXPECT_GT(b.along_ratio(), 0.85);  // radial is now across the field
  EXPECT_LT(b.across_ratio(), 0.25);
}

// g = a linear ramp whose direction is turned through several angles.
TEST(LicKernel, RampGuideSmearsAlongItsDirectionAtEveryAngle) {
  const int n = 96;
  Scene s(n, n);
  s.random_noise(2);
  Pixels inner;
  for (int y = 12; y < n - 12; ++y)
    for (int x = 12; x < n - 12; ++x) inner.push_back({x, y});
  for (double deg : {0.0, 17.0, 45.0, 90.0, 123.0, 200.0, 301.0}) {
    double ca = std::cos(deg * kPi / 180), sa = std::sin(deg * kPi / 180);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) s.guide[s.at(x, y)] = static_cast<float>(0.01 * (ca * x + sa * y));
    auto out = lic_image(s.images(), LicParams{false, false, 8.0f, 8});
    Anisotropy a = measure(s, out, inner, [&](int, int) { return Dir{ca, sa}; });
    char what[64];
    std::snprintf(what, sizeof what, "ramp at %g deg", deg);
    print(what, a);
    EXPECT_LT(a.along_ratio(), 0.25) << deg;
    EXPECT_GT(a.across_ratio(), 0.85) << deg;
  }
}

TEST(LicKernel, FlatGuideLeavesTheNoiseUnchanged) {
  Scene s(48, 32);
  s.random_noise(3);
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) s.guide[s.at(x, y)] = x < 24 ? 0.25f : 0.25f + 0.1f * (x - 23);
  auto out = lic_image(s.images(), LicParams{false, false, 8.0f, 8});
  int changed = 0;
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      float v = out[s.at(x, y)];
      ASSERT_TRUE(std::isfinite(v));
      if (x < 23) {
        EXPECT_EQ(v, s.noise[s.at(x, y)]) << x << "," << y;  // both neighbours flat
      }
      if (x > 24) changed += v != s.noise[s.at(x, y)];
    }
  EXPECT_GT(changed, 20 * s.h);  // the ramp half is smeared
  LicParams zero{false, false, 0.0f, 8};  // L = 0: nothing to smear over
  EXPECT_EQ(lic_at(s.images(), zero, 40, 10), s.noise[s.at(40, 10)]);
}

// Nothing from the background or another surface blends in: those texels get no weight.
TEST(LicKernel, StopsAtSilhouettesAndDepthJumps) {
  const int n = 64;
  for (double deg : {0.0, 30.0, 45.0, 160.0}) {
    double ca = std::cos(deg * kPi / 180), sa = std::sin(deg * kPi / 180);
    // Background on the right half, holding 1000 in the noise image.
    Scene s(n, n);
    s.random_noise(4);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        s.guide[s.at(x, y)] = static_cast<float>(ca * x + sa * y);
        if (x >= n / 2) {
          s.coverage[s.at(x, y)] = 0.0f;
          s.noise[s.at(x, y)] = 1000.0f;
        }
      }
    auto out = lic_image(s.images(), LicParams{false, false, 10.0f, 10});
    int near_edge_smeared = 0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n / 2; ++x) {
        EXPECT_LE(out[s.at(x, y)], 1.0f) << deg << ": " << x << "," << y;
        if (x >= n / 2 - 4 && y > 12 && y < n - 12) near_edge_smeared += out[s.at(x, y)] != s.noise[s.at(x, y)];
      }
    for (int y = 0; y < n; ++y) EXPECT_EQ(out[s.at(n - 1, y)], 0.0f);  // uncovered: 0
    if (deg != 0.0) {
      EXPECT_GT(near_edge_smeared, 100) << deg;  // still smeared up to the edge
    }

    // One covered image, two surfaces: depth 1 (noise in [0, 1)) and depth 1.2 (noise >= 1000).
    Scene d(n, n);
    d.random_noise(5);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        d.guide[d.at(x, y)] = static_cast<float>(ca * x + sa * y);
        if (x >= n / 2) {
          d.depth[d.at(x, y)] = 1.2f;
          d.noise[d.at(x, y)] += 1000.0f;
        }
      }
    auto out2 = lic_image(d.images(), LicParams{false, false, 10.0f, 10});
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (x < n / 2) EXPECT_LT(out2[d.at(x, y)], 1.0f) << deg << ": " << x << "," << y;
        else EXPECT_GE(out2[d.at(x, y)], 1000.0f) << deg << ": " << x << "," << y;
      }
  }
}

// The view-space tangent, projected: view +y is up, so a tangent (c, s) runs along (c, -s) on
// the screen.
TEST(LicKernel, TangentFieldSmearsAlongTheProjectedTangent) {
  const int n = 128;
  for (int stride : {4, 3}) {
    Scene s(n, n);
    s.random_noise(6);
    std::vector<float> tan3(n * n * 3);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        Dir r = radial(x, y, n);
        // Circles around the centre: screen direction (-r.y, r.x), in view space (-r.y, -r.x).
        float t[3] = {static_cast<float>(-r.second) * 0.3f, static_cast<float>(-r.first) * 0.3f, 0.7f};
        for (int c = 0; c < 3; ++c) {
          s.tangent[s.at(x, y) * 4 + c] = t[c];
          tan3[s.at(x, y) * 3 + c] = t[c];
        }
      }
    LicImages img = s.images();
    img.guide = nullptr;
    if (stride == 3) {
      img.tangent = tan3.data();
      img.tangent_stride = 3;
    }
    Pixels ring = annulus(n, 25, 55);
    auto circ = [&](int x, int y) {
      Dir r = radial(x, y, n);
      return Dir{-r.second, r.first};
    };
    auto out = lic_image(img, LicParams{true, false, 6.0f, 6});
    Anisotropy a = measure(s, out, ring, circ);
    print(stride == 4 ? "tangent (circles)" : "tangent (circles), stride 3", a);
    EXPECT_LT(a.along_ratio(), 0.25);
    EXPECT_GT(a.across_ratio(), 0.85);
    auto out90 = lic_image(img, LicParams{true, true, 6.0f, 6});
    Anisotropy b = measure(s, out90, ring, circ);
    print("tangent (circles), rotate 90", b);
    EXPECT_GT(b.along_ratio(), 0.85);
    EXPECT_LT(b.across_ratio(), 0.25);
  }
}

TEST(LicKernel, NonFiniteInputsGiveFiniteUnsmearedResults) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  Scene s(40, 40);
  s.random_noise(7);
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      float g = 0.05f * x + 0.02f * y;
      if (y >= 5 && y < 10) g = nan;
      if (y >= 15 && y < 20) g = (x % 2 ? inf : -inf);
      if (y >= 25 && y < 30) g = ((x + y) % 2 ? 3e38f : -3e38f);  // finite, differences overflow
      s.guide[s.at(x, y)] = g;
    }
  s.depth[s.at(3, 35)] = nan;
  s.coverage[s.at(6, 35)] = nan;
  auto out = lic_image(s.images(), LicParams{false, false, 8.0f, 8});
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      ASSERT_TRUE(std::isfinite(out[s.at(x, y)])) << x << "," << y;
      bool bad_rows = (y >= 6 && y < 9) || (y >= 16 && y < 19) || (y >= 26 && y < 29);
      if (bad_rows) {
        EXPECT_EQ(out[s.at(x, y)], s.noise[s.at(x, y)]) << x << "," << y;
      }
    }
  EXPECT_EQ(out[s.at(3, 35)], s.noise[s.at(3, 35)]);  // NaN depth: no neighbour, no sample
  EXPECT_EQ(out[s.at(6, 35)], 0.0f);                  // NaN coverage: not covered
  EXPECT_NE(out[s.at(20, 12)], s.noise[s.at(20, 12)]);  // the finite rows are smeared

  // Non-finite tangents, and absurd parameters.
  LicImages img = s.images();
  s.tangent[s.at(10, 10) * 4] = nan;
  s.tangent[s.at(11, 10) * 4 + 1] = inf;
  s.tangent[s.at(12, 10) * 4] = 1e-30f;  // below 1e-4: no smearing
  s.tangent[s.at(13, 10) * 4] = 3e38f;   // huge but finite: a valid direction
  s.tangent[s.at(13, 10) * 4 + 1] = 3e38f;
  for (int x : {10, 11, 12}) EXPECT_EQ(lic_at(img, LicParams{true, false, 8, 8}, x, 10), s.noise[s.at(x, 10)]);
  EXPECT_NE(lic_at(img, LicParams{true, false, 8, 8}, 13, 10), s.noise[s.at(13, 10)]);
  for (float len : {inf, nan, -3.0f, 3e38f, 1e-30f})
    for (int steps : {-5, 0, 1, 64, 1000}) {
      EXPECT_TRUE(std::isfinite(lic_at(img, LicParams{false, false, len, steps}, 20, 12))) << len << " " << steps;
    }
  EXPECT_EQ(lic_at(img, LicParams{false, false, 8, 0}, 20, 12), lic_at(img, LicParams{false, false, 8, 1}, 20, 12));
  EXPECT_EQ(lic_at(img, LicParams{false, false, 30, 1000}, 20, 12),
            lic_at(img, LicParams{false, false, 30, 64}, 20, 12));
}

// Bilinear samples: the result moves continuously as the direction turns.
TEST(LicKernel, ResultIsContinuousInTheDirection) {
  Scene s(64, 64);
  s.random_noise(8);
  double prev = 0, worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    double a = 0.3 + 1e-4 * i;
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < s.w; ++x) {
        s.tangent[s.at(x, y) * 4] = static_cast<float>(std::cos(a));
        s.tangent[s.at(x, y) * 4 + 1] = static_cast<float>(std::sin(a));
      }
    double v = lic_at(s.images(), LicParams{true, false, 10, 10}, 32, 32);
    if (i > 0) worst = std::max(worst, std::fabs(v - prev));
    prev = v;
  }
  // A 1e-4 radian turn moves the farthest sample by 1e-3 pixel.
  EXPECT_LT(worst, 2e-3);
}

// Where a streamline runs into a silhouette its side fades out with the on-surface part of its
// samples instead of stopping at the first one that touches the background: turning the
// direction by 1e-4 rad moves the result by no more than in the open (a stop would jump by a
// whole sample's weight, about 1/10 of the range here).
TEST(LicKernel, ResultIsContinuousWhereTheStreamlineLeavesTheSurface) {
  Scene s(64, 64);
  s.random_noise(9);
  for (int y = 0; y < s.h; ++y)
    for (int x = 40; x < s.w; ++x) s.coverage[s.at(x, y)] = 0.0f;
  double prev = 0, worst = 0;
  for (int i = 0; i <= 4000; ++i) {
    double a = -0.2 + 1e-4 * i;  // toward the background edge 8 px away, L = 12
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < s.w; ++x) {
        s.tangent[s.at(x, y) * 4] = static_cast<float>(std::cos(a));
        s.tangent[s.at(x, y) * 4 + 1] = static_cast<float>(std::sin(a));
      }
    double v = lic_at(s.images(), LicParams{true, false, 12, 12}, 32, 32);
    ASSERT_TRUE(std::isfinite(v));
    if (i > 0) worst = std::max(worst, std::fabs(v - prev));
    prev = v;
  }
  std::printf("[ lic      ] largest change per 1e-4 rad toward a silhouette: %.2e\n", worst);
  EXPECT_LT(worst, 2e-4);  // 5e-5 measured; a hard stop jumps by about 1e-2 here
}

// quality.lic_field: half. Every pixel takes the direction of the even pixel at or before it,
// the guide differenced 2 pixels away (checked against that difference by hand on a cubic guide,
// where differences 1 and 2 pixels away disagree), the threshold stays 1e-4 per pixel, and an
// uncovered field sample leaves its 2 x 2 block unsmeared.
// quality.lic_resolution: half: the even pixels are the full filter; the others the mean of the
// even neighbours on their own surface, never one across a depth jump.
TEST(LicKernel, AHalfResolutionOutputUpsamplesOnlyFromTheSameSurface) {
  Scene s(41, 40);  // odd width: the last column is even, a half texel of its own
  s.random_noise(12);
  auto g = [](double x, double y) { return 0.01 * x + 0.004 * y; };
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      s.guide[s.at(x, y)] = static_cast<float>(g(x, y));
      if (x >= 25) s.depth[s.at(x, y)] = 2.0f;  // a second surface behind, from column 25 on
    }
  s.coverage[s.at(10, 10)] = 0.0f;
  LicParams full{false, false, 5.0f, 5};
  LicParams half = full;
  half.output_stride = 2;
  const LicImages img = s.images();
  const LicHalfImage h = lic_half_image(img, half);
  ASSERT_EQ(h.width, 21);
  ASSERT_EQ(h.height, 20);
  EXPECT_TRUE(std::isnan(h.key[5 * h.width + 5])) << "the uncovered pixel (10, 10) has no surface";
  EXPECT_EQ(h.key[3 * h.width + 20], 2.0f);
  const std::vector<float> up = lic_image(img, half);
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      if (s.coverage[s.at(x, y)] < 0.5f) continue;
      const float v = up[s.at(x, y)];
      if (x % 2 == 0 && y % 2 == 0) {
        EXPECT_EQ(v, static_cast<float>(lic_at(img, full, x, y))) << x << "," << y;
        continue;
      }
      // The distinct even neighbours (clamped to the last even pixel) on the same side of column 25 and
      // covered, equally weighted.
      std::set<std::pair<int, int>> around;
      for (int ey : {y - y % 2, y + y % 2})
        for (int ex : {x - x % 2, x + x % 2}) around.insert({std::min(ex, 2 * (h.width - 1)), std::min(ey, 2 * (h.height - 1))});
      double sum = 0;
      int n = 0;
      for (const auto& [cx, cy] : around) {
        if ((cx >= 25) != (x >= 25) || s.coverage[s.at(cx, cy)] < 0.5f) continue;
        sum += lic_at(img, full, cx, cy);
        ++n;
      }
      ASSERT_GT(n, 0) << x << "," << y;
      EXPECT_NEAR(v, sum / n, 1e-6) << x << "," << y;
    }
}

TEST(LicKernel, AHalfResolutionFieldTakesTheEvenPixelsDirection) {
  Scene s(40, 40);
  s.random_noise(10);
  auto g = [](double x, double y) { return 1e-5 * x * x * x + 0.002 * y + 1e-4 * y * y; };
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) s.guide[s.at(x, y)] = static_cast<float>(g(x, y));
  s.coverage[s.at(20, 20)] = 0.0f;
  LicParams half{false, true, 6.0f, 6};
  half.field_stride = 2;
  const LicImages img = s.images();
  int compared = 0, off_by_stride_one = 0;
  for (int y = 4; y < 36; ++y)
    for (int x = 4; x < 36; ++x) {
      if (s.coverage[s.at(x, y)] < 0.5f) continue;
      const int ex = x - x % 2, ey = y - y % 2;
      float hx, hy;
      const bool has = lic_direction(img, half, x, y, hx, hy);
      ASSERT_EQ(has, !(ex == 20 && ey == 20)) << x << "," << y;
      if (!has) {
        EXPECT_EQ(lic_at(img, half, x, y), s.noise[s.at(x, y)]);  // its field sample is uncovered
        continue;
      }
      // Central differences 2 pixels away from the even pixel, turned 90 degrees; one-sided
      // where the neighbour is the uncovered pixel.
      auto d = [&](int ax, int ay) {
        const bool a = !(ex + 2 * ax == 20 && ey + 2 * ay == 20), b = !(ex - 2 * ax == 20 && ey - 2 * ay == 20);
        const double c = s.guide[s.at(ex, ey)], p = s.guide[s.at(ex + 2 * ax, ey + 2 * ay)], m = s.guide[s.at(ex - 2 * ax, ey - 2 * ay)];
        return a && b ? 0.5 * (p - m) : a ? p - c : c - m;
      };
      const double gx = d(1, 0), gy = d(0, 1), len = std::hypot(gx, gy);
      EXPECT_NEAR(hx, -gy / len, 1e-5) << x << "," << y;
      EXPECT_NEAR(hy, gx / len, 1e-5) << x << "," << y;
      // Differencing 1 pixel away would give another direction on this guide.
      const double ox = 0.5 * (g(ex + 1, ey) - g(ex - 1, ey)), oy = 0.5 * (g(ex, ey + 1) - g(ex, ey - 1));
      off_by_stride_one += std::abs(hx + oy / std::hypot(ox, oy)) > 1e-4;
      ++compared;
    }
  EXPECT_GT(compared, 900);
  EXPECT_GT(off_by_stride_one, 100);

  // 0.7e-4 per pixel is below the threshold at either stride (1.4e-4 per 2 pixels is not
  // divided back to per pixel, it would smear); 1.5e-4 per pixel is above it.
  for (float slope : {0.7e-4f, 1.5e-4f}) {
    Scene r(24, 24);
    r.random_noise(11);
    for (int y = 0; y < r.h; ++y)
      for (int x = 0; x < r.w; ++x) r.guide[r.at(x, y)] = slope * static_cast<float>(x);
    LicParams p{false, false, 6.0f, 6};
    p.field_stride = 2;
    float dx, dy;
    EXPECT_EQ(lic_direction(r.images(), p, 11, 11, dx, dy), slope > 1e-4f) << slope;
  }
}

// --- GLSL -------------------------------------------------------------------------------------

const char* kSeparate =
    "layout(set = 0, binding = 0) uniform sampler2D g_normal;\n"
    "layout(set = 0, binding = 1) uniform sampler2D g_depth;\n"
    "layout(set = 0, binding = 2) uniform sampler2D stylc_lic_noise;\n"
    "layout(set = 0, binding = 3) uniform sampler2D stylc_lic_guide;\n";
const char* kPacked =
    "layout(set = 0, binding = 0) uniform sampler2D g_normal;\n"
    "layout(set = 0, binding = 1) uniform sampler2D g_depth;\n"
    "layout(set = 0, binding = 2) uniform sampler2D g_tangent;\n"
    "layout(set = 0, binding = 3) uniform sampler2D stylc_lic_noise;\n"
    "#define stylc_lic_guide stylc_lic_noise\n";

std::string lic_shader(const std::string& decls, const std::string& body, const std::string& call) {
  return "#version 450\n" + decls + body +
         "layout(location = 0) out vec4 o;\n"
         "layout(push_constant) uniform P { float len; int steps; int rot; } pc;\n"
         "void main() {\n"
         "  ivec2 px = ivec2(gl_FragCoord.xy);\n"
         "  ivec2 size = textureSize(g_normal, 0);\n"
         "  o = vec4(" + call + ");\n"
         "}\n";
}

TEST(LicGlsl, CompilesAndValidatesForBothFieldsAndSamplerLayouts) {
  TemplateLibrary lib;
  std::string file(lib.file("lib/lic.glsl"));
  EXPECT_EQ(file.rfind("// requires: screen_rows\n", 0), 0u);  // only the target's row order
  struct Case {
    const char* decls;
    std::set<std::string> wanted;
    std::string call;
  };
  std::vector<Case> cases = {
      {kSeparate, {"lic"}, "stylc_lic(px, size, 0, 2, STYLC_LIC_FIELD_GRADIENT, vec3(0.0), pc.rot != 0, pc.len, pc.steps)"},
      {kSeparate, {"lic"}, "stylc_lic(px, size, 1, 1, STYLC_LIC_FIELD_GRADIENT, vec3(0.0), true, 16.0, 24)"},
      {kPacked, {"lic"},
       "stylc_lic(px, size, 0, 1, STYLC_LIC_FIELD_TANGENT, texelFetch(g_tangent, px, 0).xyz, false, pc.len, 8)"},
      // Next to the curvature snippet (its own depth-jump constant): no name clashes.
      {kPacked, {"lic", "curvature"},
       "stylc_lic(px, size, 3, 2, STYLC_LIC_FIELD_GRADIENT, vec3(0.0), false, 4.0, 4) + "
       "stylc_curvature(px, size, vec3(0.0, 0.0, 1.0), 1.0, 1.0)"},
  };
  for (const Case& c : cases) {
    const Quality q;
    std::string glsl = lic_shader(c.decls, lib.functions(c.wanted, snippet_choices(q), snippet_values(q)), c.call);
    std::string log;
    auto words = compile_glsl_fragment(glsl, log);
    ASSERT_TRUE(words) << log << "\n" << glsl;
    EXPECT_EQ(validate_spirv(*words), "") << c.call;
    auto opt = optimize_spirv(*words, log);
    ASSERT_TRUE(opt) << log;
    EXPECT_EQ(validate_spirv(*opt), "") << c.call;
  }
}

// No GPU here: the agreement rests on the GLSL being the same algorithm. This catches one side's
// constants being edited without the other's.
TEST(LicGlsl, UsesTheCpuConstants) {
  TemplateLibrary lib;
  std::string text(lib.file("lib/lic.glsl"));
  for (const char* c : {"1.57079637 * u", "-0.5 + v * (0.0416666679 + v * (-0.00138888892 +",
                        "v * (2.48015876e-05 + v * (-2.755732e-07 + v * 2.08767559e-09)", "return c * c;",
                        "STYLC_LIC_DEPTH_JUMP = 0.05;", "m * l >= 1e-4", "clamp(steps, 1, 64)",
                        "float t = float(side * k) * step;", "carried *= covered_part;",
                        "stylc_lic_hann(float(k) / float(s_count))", "return sum_wn / sum_w;"})
    EXPECT_NE(text.find(c), std::string::npos) << c;
  std::string code;  // without comments
  for (size_t i = 0; i < text.size();) {
    size_t end = text.find('\n', i);
    std::string line = text.substr(i, end == std::string::npos ? std::string::npos : end - i + 1);
    code += line.substr(0, line.find("//"));
    i = end == std::string::npos ? text.size() : end + 1;
  }
  EXPECT_NE(code.find("stylc_lic_hann("), std::string::npos);
  EXPECT_EQ(code.find("cos("), std::string::npos);  // the window is the polynomial, as on the CPU
  EXPECT_EQ(kLicDepthJump, 0.05f);
  EXPECT_EQ(kLicMaxSteps, 64);
}

}  // namespace
}  // namespace stylc
