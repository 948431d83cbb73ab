// The exact distances of distance_reference.h on analytic G-buffers, where the answer is known
// without them: brute force, a disc, strips of constant width, a corner, degenerate frames; and
// StyleReference's use of them (contour, outside, sculpt, extend and the distance knobs) through
// small style files. No stylrun: these run without a GPU.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>

#include "distance_reference.h"
#include "style_reference.h"

namespace {
namespace fs = std::filesystem;
using namespace independent;

constexpr double kPi = 3.14159265358979323846, kInf = std::numeric_limits<double>::infinity();

// A w x h frame: covered where `inside`, normal `normal` there ((0, 0, 1) by default), positive
// view depth `depth` (1 by default), the view position on the axis at that depth (v = +z).
GBufferImages frame(int w, int h, const std::function<bool(int, int)>& inside,
                    const std::function<double(int, int)>& depth = {},
                    const std::function<Vec3(int, int)>& normal = {}) {
  GBufferImages g;
  const size_t n = static_cast<size_t>(w) * h;
  g.normal = {w, h, 4, std::vector<float>(n * 4, 0)};
  g.depth = {w, h, 1, std::vector<float>(n, 1)};
  g.view_position = {w, h, 3, std::vector<float>(n * 3, 0)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const Vec3 nv = normal ? normal(x, y) : Vec3{0, 0, 1};
      for (int c = 0; c < 3; ++c) g.normal.pixels[4 * i + c] = static_cast<float>(nv[c]);
      g.normal.pixels[4 * i + 3] = inside(x, y) ? 1.0f : 0.0f;
      g.depth.pixels[i] = static_cast<float>(depth ? depth(x, y) : 1.0);
      g.view_position.pixels[3 * i + 2] = -g.depth.pixels[i];
    }
  return g;
}

// The disc of radius r about (cx, cy) with a sphere's normals and depths: no depth jump inside.
struct Disc {
  int w = 120, h = 108;  // 10 pixels at 1080 lines per pixel
  double cx = 60, cy = 54, r = 40;
  double rho(int x, int y) const { return std::hypot(x - cx, y - cy); }
  GBufferImages g = frame(
      w, h, [this](int x, int y) { return rho(x, y) <= r; },
      [this](int x, int y) { return 10 - 0.5 * std::sqrt(std::max(0.0, 1 - rho(x, y) * rho(x, y) / (r * r))); },
      [this](int x, int y) {
        const double nx = (x - cx) / r, ny = -(y - cy) / r;  // rows go down, view +y up
        return Vec3{nx, ny, std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny))};
      });
};

std::vector<uint8_t> random_mask(int w, int h, double density, std::mt19937& rng) {
  std::bernoulli_distribution seed(density);
  std::vector<uint8_t> m(static_cast<size_t>(w) * h);
  for (auto& v : m) v = seed(rng);
  return m;
}

TEST(DistanceReference, ExactTransformEqualsBruteForce) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 rng(27);
  int masks = 0;
  const std::pair<int, int> sizes[] = {{1, 1}, {1, 9}, {9, 1}, {2, 2}, {13, 17}, {31, 32}, {64, 47}, {200, 150}};
  for (auto [w, h] : sizes)
    for (double density : {0.0, 0.0005, 0.01, 0.1, 0.5, 1.0}) {
      if (w * h > 10000 && density > 0.01) continue;  // brute force: pixels times seeds
      const auto seeds = random_mask(w, h, density, rng);
      const auto exact = exact_nearest_sites(w, h, seeds), brute = brute_force_nearest_sites(w, h, seeds);
      ASSERT_EQ(exact.size(), static_cast<size_t>(w) * h);
      ++masks;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const size_t i = static_cast<size_t>(y) * w + x;
          // Exactly equal, and the site named is a seed at that distance (ties may name another).
          ASSERT_EQ(exact[i].distance, brute[i].distance) << w << "x" << h << " at " << x << "," << y;
          ASSERT_EQ(exact[i].found(), brute[i].found());
          if (!exact[i].found()) continue;
          ASSERT_TRUE(seeds[static_cast<size_t>(exact[i].y) * w + exact[i].x]);
          ASSERT_EQ(std::sqrt(double((x - exact[i].x) * (x - exact[i].x) + (y - exact[i].y) * (y - exact[i].y))),
                    exact[i].distance);
        }
    }
  // An empty mask has no site; a full one is its own site everywhere.
  EXPECT_FALSE(exact_nearest_sites(5, 3, std::vector<uint8_t>(15, 0))[7].found());
  const auto full = exact_nearest_sites(5, 3, std::vector<uint8_t>(15, 1));
  EXPECT_EQ(full[7].x, 2);
  EXPECT_EQ(full[7].distance, 0);
  // Two seeds in one corner each: the far corner's distance is exact, sqrt(8^2 + 6^2).
  std::vector<uint8_t> two(9 * 7, 0);
  two[0] = two[8] = 1;
  EXPECT_EQ(exact_nearest_sites(9, 7, two)[6 * 9 + 0].distance, 6);
  EXPECT_EQ(exact_nearest_sites(9, 7, two)[6 * 9 + 4].distance, std::sqrt(52.0));
  EXPECT_EQ(masks, 45);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(DistanceReference, ContourPixelsFollowTheDocumentedRule) {
  // A covered square: its ring of pixels is the contour, the inside is not.
  auto square = frame(10, 8, [](int x, int y) { return x >= 2 && x <= 6 && y >= 1 && y <= 5; });
  const auto c = contour_pixels(square);
  EXPECT_TRUE(c[1 * 10 + 2] && c[3 * 10 + 6] && c[5 * 10 + 4]);
  EXPECT_FALSE(c[3 * 10 + 4] || c[2 * 10 + 3] || c[0] || c[3 * 10 + 7]);
  // A frame covered to its border has none: the border is not a contour.
  const auto full = contour_pixels(frame(6, 5, [](int, int) { return true; }));
  EXPECT_EQ(std::count(full.begin(), full.end(), 1), 0);
  // A depth jump: both sides are contour pixels, a 1 % ramp is none.
  const auto step = contour_pixels(frame(
      8, 3, [](int, int) { return true; }, [](int x, int) { return x < 4 ? 1.0 : 2.0; }));
  EXPECT_TRUE(step[1 * 8 + 3] && step[1 * 8 + 4]);
  EXPECT_FALSE(step[1 * 8 + 2] || step[1 * 8 + 5]);
  const auto ramp = contour_pixels(frame(
      8, 3, [](int, int) { return true; }, [](int x, int) { return 1 + 0.01 * x; }));
  EXPECT_EQ(std::count(ramp.begin(), ramp.end(), 1), 0);
  // The jump is relative to the nearer depth, so both sides agree: 1 and 1.0526 differ by more
  // than 5 % of 1 (though less than 5 % of 1.0526), 1 and 1.049 by less.
  const auto relative = contour_pixels(frame(
      2, 1, [](int, int) { return true; }, [](int x, int) { return x == 0 ? 1.0 : 1.0526; }));
  EXPECT_TRUE(relative[0] && relative[1]);
  const auto under = contour_pixels(frame(
      2, 1, [](int, int) { return true; }, [](int x, int) { return x == 0 ? 1.0 : 1.049; }));
  EXPECT_FALSE(under[0] || under[1]);
  // A depth that is not finite makes no jump, on either side.
  for (double bad : {std::nan(""), kInf, -kInf}) {
    const auto hole = contour_pixels(frame(
        5, 5, [](int, int) { return true; }, [&](int x, int y) { return x == 2 && y == 2 ? bad : 1.0; }));
    EXPECT_EQ(std::count(hole.begin(), hole.end(), 1), 0) << bad;
  }
}

// Contour pixels lie in (r - 1, r]: every covered pixel's distance to the nearest is r - rho
// within a pixel, and contour is that over contour_width, in pixels at 1080 lines.
TEST(DistanceReference, ContourOfADiscIsTheDistanceToItsCircle) {
  const Disc disc;
  const DistanceFrame f = distance_frame(disc.g);
  const double width = 256, reach = 256;  // 25.6 pixels at 108 lines
  int inside = 0, saturated = 0;
  for (int y = 0; y < disc.h; ++y)
    for (int x = 0; x < disc.w; ++x) {
      const double rho = disc.rho(x, y);
      if (rho > disc.r) continue;
      const double to_circle = disc.r - rho, value = contour_at(f, x, y, width, reach);
      if (to_circle < 24) {
        EXPECT_NEAR(value * width / 10, to_circle, 1.0) << x << "," << y;
        ++inside;
      } else if (to_circle > 27) {
        EXPECT_EQ(value, 1) << x << "," << y;
        ++saturated;
      }
    }
  EXPECT_GT(inside, 3000);
  EXPECT_GT(saturated, 100);
  // The disc's centre line is its centre alone (no pixel hugging a slanted, staircase contour),
  // so sculpt is about d / r across it.
  int off = 0, covered = 0;
  for (int y = 0; y < disc.h; ++y)
    for (int x = 0; x < disc.w; ++x) {
      if (f.centre_line[static_cast<size_t>(y) * disc.w + x]) EXPECT_LE(disc.rho(x, y), 2) << x << "," << y;
      if (disc.rho(x, y) > disc.r) continue;
      ++covered;
      off += std::abs(sculpt_at(f, x, y, 540) - (disc.r - disc.rho(x, y)) / disc.r) > 0.1;
    }
  EXPECT_LT(off, covered / 100) << off << " of " << covered << " pixels more than 0.1 off d / r";
  EXPECT_EQ(sculpt_at(f, 60, 54, 540), 1);
}

// A strip 2w wide (contour rows w apart from its middle) across the whole image: sculpt is d / w
// within a pixel's error at every row, 1 on the centre line, whatever the width.
TEST(DistanceReference, SculptIsLinearAcrossAStripOfConstantWidth) {
  for (int rows : {9, 20, 21, 41})
    for (bool vertical : {false, true}) {
      const int across = rows + 10, along = 37;
      const int w = vertical ? across : along, h = vertical ? along : across, top = 5, bottom = top + rows - 1;
      const auto g = frame(w, h, [&](int x, int y) {
        const int a = vertical ? x : y;
        return a >= top && a <= bottom;
      });
      const DistanceFrame f = distance_frame(g);
      const double half = (bottom - top) / 2.0;  // w, in pixels between contour pixels' centres
      for (int a = top; a <= bottom; ++a)
        for (int b = 0; b < along; ++b) {
          const int x = vertical ? a : b, y = vertical ? b : a;
          const double d = std::min(a - top, bottom - a), s = sculpt_at(f, x, y, 540);
          EXPECT_NEAR(s, d / half, 1.0 / half + 1e-12) << rows << (vertical ? " columns" : " rows") << " at " << a;
          if (f.centre_line[static_cast<size_t>(y) * w + x]) {
            EXPECT_EQ(s, 1);
          }
          if (d == 0) {
            EXPECT_EQ(s, 0);
          }
        }
      // The middle (or both middles) is centre line along the whole strip, image border included.
      int centre = 0;
      for (int b = 0; b < along; ++b) {
        const int a = top + (rows - 1) / 2;
        centre += f.centre_line[vertical ? static_cast<size_t>(b) * w + a : static_cast<size_t>(a) * w + b];
      }
      EXPECT_EQ(centre, along) << rows;
    }
}

// An L of arms 2w + 1 wide. The centre-line rule drops the branch a convex 90-degree corner grows
// (its bisector, where the directions to the two nearest contour points are 90 degrees apart,
// under the rule's 100), whatever the part's width, and keeps each arm's axis. (A rule on the
// distance between the two contour pixels, |c(p) - c(q)| > max(2, 1.5 d), kept the branch up to 16
// pixels from both edges: docs/independent-checks.md.)
TEST(DistanceReference, ACornersBranchIsDropped) {
  for (int hw : {8, 20, 40}) {
    const int t = 2 * hw + 1, x0 = 2, y0 = 2, w = x0 + t + 3 * hw, h = w;
    const auto g = frame(w, h, [&](int x, int y) { return x >= x0 && y >= y0 && (x < x0 + t || y < y0 + t); });
    const DistanceFrame f = distance_frame(g);
    int near_corner = 0, arm = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!f.centre_line[static_cast<size_t>(y) * w + x]) continue;
        near_corner += x - x0 < hw - 1 && y - y0 < hw - 1;  // toward the corner
        arm += y == y0 + hw && x > x0 + t + hw / 2;
      }
    EXPECT_EQ(near_corner, 0) << hw;
    EXPECT_EQ(arm, w - 1 - (x0 + t + hw / 2)) << "the arm's centre line, to the image border: " << hw;
  }
}

TEST(DistanceReference, DegenerateFramesGiveFiniteValues) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<GBufferImages> frames = {
      frame(16, 9, [](int, int) { return false; }),  // no object in view
      frame(16, 9, [](int, int) { return true; }),   // filling the frame: no contour
      frame(1, 1, [](int, int) { return true; }),
      frame(1, 1, [](int, int) { return false; }),
      frame(7, 5, [](int x, int y) { return x == 3 && y == 2; }),  // a one-pixel object
      frame(
          13, 11, [](int x, int y) { return x > 2 || y > 4; },
          [&](int x, int y) {
            const double r = u(rng);
            return r < 0.2 ? std::nan("") : r < 0.3 ? kInf : r < 0.35 ? -kInf : r < 0.4 ? 0.0 : 1 + x + y;
          })};
  for (size_t k = 0; k < frames.size(); ++k) {
    const DistanceFrame f = distance_frame(frames[k]);
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x)
        for (double v : {contour_at(f, x, y, 8, 540), outside_at(f, x, y, 16, 540), sculpt_at(f, x, y, 540)}) {
          EXPECT_TRUE(std::isfinite(v)) << "frame " << k << " at " << x << "," << y;
          EXPECT_TRUE(v >= 0 && v <= 1) << "frame " << k << " at " << x << "," << y << ": " << v;
        }
  }
  // Nothing to measure from: contour reads as far (1), sculpt as R / (R + R).
  const DistanceFrame empty = distance_frame(frames[1]);
  EXPECT_EQ(contour_at(empty, 3, 3, 8, 540), 1);
  EXPECT_EQ(sculpt_at(empty, 3, 3, 540), 0.5);
  EXPECT_EQ(contour_at(distance_frame(frames[4]), 3, 2, 8, 540), 0);
}

// Styles written into a folder of the test's own.
class DistanceStyleReference : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("distance-reference-" + std::to_string(getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::optional<StyleReference> load(const std::string& yaml, std::string& why) {
    const fs::path path = dir / "style.yaml";
    const bool lights = yaml.find("lights:") != std::string::npos;
    std::ofstream(path) << "stylc: 1\n" << (lights ? "" : "lights:\n  side: { azimuth: 90, elevation: 0 }\n") << yaml;
    return StyleReference::load(path, {1, 0, 0, 0, 1, 0, 0, 0, 1}, why);
  }
  std::optional<StyleReference> load(const std::string& yaml) {
    std::string why;
    auto r = load(yaml, why);
    EXPECT_TRUE(r) << why;
    return r;
  }
};

// Beyond the silhouette an extending layer reads the G-buffer at c(p) (a glow takes the colour
// of the side it comes from), outside is D / extend, other layers have alpha 0, and past the
// extend nothing is drawn.
TEST_F(DistanceStyleReference, ExtendingLayersAreDrawnBeyondTheSilhouette) {
  const Disc disc;  // 10 at 1080 lines per pixel
  const DistanceFrame f = distance_frame(disc.g);
  auto glow = load("layers:\n  - { behavior: diffuse, extend: 40 }\n  - { behavior: '0.5', blend: multiply }\n");
  auto ramp = load("layers:\n  - { behavior: outside, extend: 25 }\n");
  auto plain = load("layers:\n  - { behavior: diffuse }\n");
  ASSERT_TRUE(glow && ramp && plain);
  EXPECT_TRUE(glow->draws_outside());
  EXPECT_FALSE(plain->draws_outside());
  for (auto* r : {&*glow, &*ramp, &*plain}) r->set_frame(disc.g, {0, 0, 0}, 1);
  int drawn = 0, ramped = 0, lit = 0, unlit = 0;
  for (int y = 0; y < disc.h; ++y)
    for (int x = 0; x < disc.w; ++x) {
      const Value g = glow->shade(x, y), o = ramp->shade(x, y);
      const double rho = disc.rho(x, y);
      if (rho <= disc.r) {  // on the object: as without extend, outside 0
        EXPECT_EQ(g[0], 0.5 * plain->shade(x, y)[0]);
        EXPECT_EQ(o, (Value{0, 0, 0, 1}));
        continue;
      }
      const NearestSite& c = f.c(x, y);
      const double d = c.distance * 10;
      if (d <= 40) {
        const float* n = disc.g.normal.at(c.x, c.y);
        const double l = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
        const double side = 1 - std::acos(std::clamp(n[0] / l + 6.123233995736766e-17 * n[2] / l, -1.0, 1.0)) / kPi;
        EXPECT_NEAR(g[0], side, 1e-12) << x << "," << y;  // not halved: the multiply layer is not drawn here
        EXPECT_EQ(g[3], 1);
        ++drawn;
        lit += x > disc.cx + disc.r && g[0] > 0.95;
        unlit += x < disc.cx - disc.r && g[0] < 0.05;
      } else {
        EXPECT_EQ(g, (Value{0, 0, 0, 0})) << x << "," << y;
        EXPECT_GT(rho, disc.r + 3);
      }
      if (d <= 25) {
        EXPECT_EQ(o[0], d / 25);
        EXPECT_NEAR(o[0] * 2.5, rho - disc.r, 1.0);
        EXPECT_EQ(o[3], 1);
        ++ramped;
      } else {
        EXPECT_EQ(o, (Value{0, 0, 0, 0})) << x << "," << y;
      }
      if (rho <= disc.r + 3) {
        EXPECT_EQ(g[3], 1) << x << "," << y;
      }
    }
  EXPECT_GT(drawn, 900);
  EXPECT_GT(ramped, 500);
  EXPECT_LT(ramped, drawn - 300);
  EXPECT_GT(lit, 10);
  EXPECT_GT(unlit, 10);
}

// contour and sculpt on a strip of 41 rows (w = 20 pixels = 200 at 1080 lines), through the
// files' params and quality keys.
TEST_F(DistanceStyleReference, DistanceParamsAndKnobsAreRead) {
  const auto strip = frame(30, 108, [](int, int y) { return y >= 20 && y <= 60; });
  auto contour = load("params: { contour_width: 90 }\nlayers:\n  - { behavior: contour }\n");
  auto reached = load(
      "params: { contour_width: 90 }\nquality: { distance_max: 50, distance_passes: 1+jfa }\n"
      "layers:\n  - { behavior: contour }\n");
  auto sculpt = load("layers:\n  - { behavior: sculpt }\n");
  ASSERT_TRUE(contour && reached && sculpt);
  EXPECT_EQ(contour->param("contour_width"), 90);
  EXPECT_EQ(sculpt->param("contour_width"), 8);
  for (auto* r : {&*contour, &*reached, &*sculpt}) r->set_frame(strip, {0, 0, 0}, 1);
  EXPECT_EQ(contour->shade(7, 20)[0], 0);
  EXPECT_EQ(contour->shade(7, 24)[0], 40.0 / 90);
  EXPECT_EQ(contour->shade(7, 26)[0], 60.0 / 90);
  EXPECT_EQ(contour->shade(7, 40)[0], 1);
  EXPECT_EQ(reached->shade(7, 24)[0], 40.0 / 90);  // within distance_max
  EXPECT_EQ(reached->shade(7, 26)[0], 1);          // beyond it: reads as far
  // sculpt's reach is 540 by default, not the widest width (8): 5 rows in, d_m is 150 or 160.
  EXPECT_EQ(sculpt->shade(7, 20)[0], 0);
  EXPECT_NEAR(sculpt->shade(7, 25)[0], 0.25, 0.02);
  EXPECT_EQ(sculpt->shade(7, 40)[0], 1);
  std::string why;
  EXPECT_FALSE(load("quality: { distance_resolution: half }\nlayers:\n  - { behavior: sculpt }\n", why));
  EXPECT_NE(why.find("distance_resolution"), std::string::npos) << why;
  // A light named like a parametrization is not one: this style reads no distance.
  why.clear();
  EXPECT_TRUE(load("lights:\n  contour: { azimuth: 0, elevation: 0 }\nquality: { distance_resolution: half }\n"
                   "layers:\n  - { behavior: diffuse(contour) }\n",
                   why)
                  .has_value())
      << why;
}

}  // namespace
