// The distance passes' CPU kernel (stylc/distance.h) against docs/style-format.md, "Distance to
// contours": the jump flood against a brute-force nearest seed, the step rules, and the contour
// seed rule on hand-made G-buffers.
#include "stylc/distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <limits>
#include <random>
#include <vector>

namespace stylc {
namespace {

FloodImage no_seeds(int w, int h) {
  FloodImage f;
  f.width = w;
  f.height = h;
  f.x.assign(static_cast<size_t>(w) * h, -1);
  f.y = f.x;
  return f;
}

void seed(FloodImage& f, int x, int y) {
  f.x[static_cast<size_t>(y) * f.width + x] = x;
  f.y[static_cast<size_t>(y) * f.width + x] = y;
}

int64_t d2(int ax, int ay, int bx, int by) { return int64_t{ax - bx} * (ax - bx) + int64_t{ay - by} * (ay - by); }

DistanceSettings settings_for(double reach, Quality q = {}) {
  DistanceSettings s;
  s.reach = reach;
  s.steps = distance_steps(q, reach);
  return s;
}

// Pixels whose flood seed is farther than the nearest seed (brute force).
size_t misses(const FloodImage& seeds, const FloodImage& flood) {
  std::vector<std::pair<int, int>> all;
  for (int y = 0; y < seeds.height; ++y)
    for (int x = 0; x < seeds.width; ++x)
      if (seeds.has(x, y)) all.push_back({x, y});
  size_t off = 0;
  for (int y = 0; y < flood.height; ++y)
    for (int x = 0; x < flood.width; ++x) {
      int64_t best = std::numeric_limits<int64_t>::max();
      for (const auto& [sx, sy] : all) best = std::min(best, d2(x, y, sx, sy));
      const size_t t = static_cast<size_t>(y) * flood.width + x;
      if (flood.x[t] < 0 || d2(x, y, flood.x[t], flood.y[t]) != best) ++off;
    }
  return off;
}

TEST(DistanceKernel, JumpFloodFindsTheNearestSeedOnAlmostEveryPixel) {
  std::mt19937 rng(27);
  // A reach that covers these images: every step the doc's rule keeps runs.
  const DistanceSettings s = settings_for(1080);
  size_t pixels = 0, off = 0;
  for (const auto& [w, h] : {std::pair{97, 61}, std::pair{128, 128}, std::pair{61, 97}})
    for (double density : {0.0005, 0.003, 0.02, 0.1}) {
      FloodImage seeds = no_seeds(w, h);
      std::bernoulli_distribution pick(density);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (pick(rng)) seed(seeds, x, y);
      seed(seeds, w / 3, h / 2);  // never an empty mask
      off += misses(seeds, jump_flood(seeds, s));
      pixels += static_cast<size_t>(w) * h;
    }
  EXPECT_LE(static_cast<double>(off), 0.001 * static_cast<double>(pixels)) << off << " of " << pixels;
}

TEST(DistanceKernel, JumpFloodIsExactOnASingleSeed) {
  // distance_max 1080 at 61 lines: 61 pixels, which the passes of step 32 down to 1 reach.
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{96, 60}, std::pair{40, 17}}) {
    FloodImage seeds = no_seeds(97, 61);
    seed(seeds, x, y);
    const FloodImage f = jump_flood(seeds, settings_for(1080));
    size_t found = 0;
    for (int ty = 0; ty < f.height; ++ty)
      for (int tx = 0; tx < f.width; ++tx) {
        const size_t t = static_cast<size_t>(ty) * f.width + tx;
        if (d2(tx, ty, x, y) <= 61 * 61) {
          ASSERT_TRUE(f.x[t] >= 0) << tx << "," << ty << " is within reach";
        }
        if (f.x[t] < 0) continue;
        ++found;
        ASSERT_EQ(f.x[t], x) << tx << "," << ty;
        ASSERT_EQ(f.y[t], y) << tx << "," << ty;
      }
    EXPECT_GT(found, 2000u);
  }
}

// Ties go to the first candidate in the doc's order: itself, then rows from -s to +s, columns
// from -s to +s within each.
TEST(DistanceKernel, JumpPassKeepsTheFirstOfEqualSeeds) {
  FloodImage f = no_seeds(5, 5);
  seed(f, 1, 2);
  seed(f, 3, 2);
  EXPECT_EQ(jump_pass(f, 1, 1080).x[2 * 5 + 2], 1);
  f = no_seeds(5, 5);
  seed(f, 2, 3);
  seed(f, 2, 1);
  EXPECT_EQ(jump_pass(f, 1, 1080).y[2 * 5 + 2], 1);
  // A texel keeps its own seed over a neighbour's as near.
  f = no_seeds(5, 5);
  f.x[2 * 5 + 2] = 4, f.y[2 * 5 + 2] = 2;  // (2, 2) holds (4, 2), at 2; (0, 2) is as near
  seed(f, 0, 2);
  EXPECT_EQ(jump_pass(f, 2, 1080).x[2 * 5 + 2], 4);
}

TEST(DistanceKernel, StepsReachDistanceMaxAt4320Lines) {
  const Quality q;
  // 24 px at 1080 lines: 96 at 4320, so N = 7 (reach 127).
  EXPECT_EQ(distance_steps(q, 24), (std::vector<int>{64, 32, 16, 8, 4, 2, 1}));
  // 255.75 -> 1023 = 2^10 - 1: N = 10; 256 -> 1024: N = 11.
  EXPECT_EQ(distance_steps(q, 255.75).front(), 512);
  EXPECT_EQ(distance_steps(q, 255.75).size(), 10u);
  EXPECT_EQ(distance_steps(q, 256).front(), 1024);
  EXPECT_EQ(distance_steps(q, 256).size(), 11u);
  EXPECT_EQ(distance_steps(q, 0.1), (std::vector<int>{1}));
  Quality plus = q;
  plus.distance_passes = Quality::DistancePasses::JfaPlus1;
  EXPECT_EQ(distance_steps(plus, 24), (std::vector<int>{64, 32, 16, 8, 4, 2, 1, 1}));
  plus.distance_passes = Quality::DistancePasses::OnePlusJfa;
  EXPECT_EQ(distance_steps(plus, 24), (std::vector<int>{1, 64, 32, 16, 8, 4, 2, 1}));
}

TEST(DistanceKernel, AStepRunsUnlessItIsBeyondOnePlusTheReachAtThisHeight) {
  // 1 + 24 * 1080 / 1080 = 25: 16 runs, 32 copies; at 2160 lines 1 + 48 = 49: 32 runs.
  EXPECT_TRUE(distance_step_runs(16, 24, 1080));
  EXPECT_FALSE(distance_step_runs(32, 24, 1080));
  EXPECT_TRUE(distance_step_runs(32, 24, 2160));
  EXPECT_FALSE(distance_step_runs(64, 24, 2160));
  // Equal to the bound: runs.
  EXPECT_TRUE(distance_step_runs(32, 31, 1080));
  // The first step always runs, even on a one-line image.
  EXPECT_TRUE(distance_step_runs(1, 0.001, 1));
  // A pass that copies changes nothing.
  FloodImage f = no_seeds(9, 9);
  seed(f, 0, 0);
  const FloodImage out = jump_pass(f, 8, 1);
  EXPECT_EQ(out.x, f.x);
}

TEST(DistanceKernel, ReachIsDistanceMaxOrTheWidestOrSculptsDefault) {
  Quality q;
  EXPECT_EQ(distance_reach(q, 24, false), 24);
  EXPECT_EQ(distance_reach(q, 24, true), kSculptReach);
  EXPECT_EQ(distance_reach(q, 600, true), 600);
  q.distance_max = 10;
  EXPECT_EQ(distance_reach(q, 24, true), 10);
}

// A hand-made G-buffer: '#' covered at depth 1, '.' uncovered, digits covered at other depths.
struct Tiny {
  int w = 0, h = 0;
  std::vector<float> coverage, depth;
  Tiny(std::initializer_list<const char*> rows) {
    for (const char* r : rows) {
      w = static_cast<int>(std::strlen(r));
      ++h;
      for (const char* c = r; *c; ++c) {
        coverage.push_back(*c == '.' ? 0.0f : 1.0f);
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        depth.push_back(*c == 'n' ? nan : *c == 'i' ? inf : *c == 'j' ? 1.06f : *c == 'k' ? 1.04f : *c == 'a' ? 1.0526f : 1.0f);
      }
    }
  }
  DistanceGBuffer g() const { return {w, h, coverage.data(), depth.data()}; }
  // The contour pixels as a picture.
  std::vector<std::string> contours() const {
    std::vector<std::string> out(h, std::string(w, ' '));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) out[y][x] = is_contour_pixel(g(), x, y) ? 'C' : '-';
    return out;
  }
};

TEST(DistanceKernel, ContourSeedsAreCoveredPixelsBesideTheUncoveredOrADepthJump) {
  // The border is not a contour; a covered pixel beside an uncovered one is.
  EXPECT_EQ(Tiny({"####", "####", "####"}).contours(), (std::vector<std::string>{"----", "----", "----"}));
  EXPECT_EQ(Tiny({"###.", "####", "...."}).contours(), (std::vector<std::string>{"--C-", "CCCC", "----"}));
  // A jump of 6 %: both sides; of 4 %: none; 5.26 % of the nearer depth: both sides too.
  EXPECT_EQ(Tiny({"##jj", "####"}).contours(), (std::vector<std::string>{"-CCC", "--CC"}));
  EXPECT_EQ(Tiny({"##kk", "####"}).contours(), (std::vector<std::string>{"----", "----"}));
  EXPECT_EQ(Tiny({"#a"}).contours(), (std::vector<std::string>{"CC"}));
  // A depth that is not finite makes no jump, from either side.
  EXPECT_EQ(Tiny({"#n#", "#i#", "###"}).contours(), (std::vector<std::string>{"---", "---", "---"}));
  EXPECT_EQ(Tiny({"#n.", "i##"}).contours(), (std::vector<std::string>{"-C-", "--C"}));
}

TEST(DistanceKernel, HalfResolutionSeedsHoldTheFirstAndLastContourPixelsOfTheirFour) {
  const Tiny t({"#####", "##.##", "#####"});
  const FloodImage f = contour_seeds(t.g(), 2);
  ASSERT_EQ(f.width, 3);
  ASSERT_EQ(f.height, 2);
  // Texel (0, 0): pixels (0,0) (1,0) (0,1) (1,1): (1,1) alone is a contour pixel (beside (2,1)).
  EXPECT_EQ(f.x[0], 1);
  EXPECT_EQ(f.y[0], 1);
  EXPECT_EQ(f.x2[0], -1);
  // Texel (1, 0): (2,0) first, (3,1) last: both kept.
  EXPECT_EQ(f.x[1], 2);
  EXPECT_EQ(f.y[1], 0);
  EXPECT_EQ(f.x2[1], 3);
  EXPECT_EQ(f.y2[1], 1);
  // Texel (2, 1): pixel (4, 2) alone, no contour.
  EXPECT_FALSE(f.has(2, 1));
  // Texel (1, 1): (2, 2), then (3, 2), beyond the image's last row nothing.
  EXPECT_EQ(f.x[4], 2);
  EXPECT_EQ(f.y[4], 2);
  EXPECT_EQ(f.x2[4], -1);
}

FloodImage no_seeds_half(int w, int h) {
  FloodImage f = no_seeds((w + 1) / 2, (h + 1) / 2);
  f.stride = 2;
  f.x2 = f.y2 = f.x;
  return f;
}

// A half-resolution texel keeps the two nearest distinct seeds to its centre (2t + 0.5), and the
// style pass's read takes the nearer of every slot around a pixel.
TEST(DistanceKernel, HalfResolutionJumpPassKeepsTheTwoNearestToTheTexelCentre) {
  FloodImage f = no_seeds_half(10, 10);
  // Texel (2, 2) (centre (4.5, 4.5)) holds (4, 4) and (5, 5); texel (3, 2) holds (6, 4).
  const size_t t = 2 * 5 + 2, u = 2 * 5 + 3;
  f.x[t] = 4, f.y[t] = 4, f.x2[t] = 5, f.y2[t] = 5;
  f.x[u] = 6, f.y[u] = 4;
  const FloodImage out = jump_pass(f, 1, 1080);
  // Texel (3, 2), centre (6.5, 4.5): its own (6, 4) at 0.71, then (5, 5) at 1.58 (before (4, 4)).
  EXPECT_EQ(out.x[u], 6);
  EXPECT_EQ(out.x2[u], 5);
  EXPECT_EQ(out.y2[u], 5);
  // Texel (2, 2) keeps its own two: (6, 4) at 1.58 ties (5, 5) and comes later.
  EXPECT_EQ(out.x[t], 4);
  EXPECT_EQ(out.x2[t], 5);
  // A seed already held is not taken twice: texel (1, 2), centre (2.5, 4.5), gets (4, 4) then (5, 5).
  const size_t v = 2 * 5 + 1;
  EXPECT_EQ(out.x[v], 4);
  EXPECT_EQ(out.x2[v], 5);
  // The read, on the seeds before the pass: pixel (5, 4) has (4, 4), (5, 5) and (6, 4) all at 1:
  // texel (2, 2)'s first slot, the first strictly nearest.
  int sx, sy;
  ASSERT_TRUE(flood_seed(f, 5, 4, sx, sy));
  EXPECT_EQ(sx, 4);
  EXPECT_EQ(sy, 4);
  // Pixel (6, 5) has (5, 5) and (6, 4) at 1: texel (2, 2)'s second slot comes before texel
  // (3, 2)'s first.
  ASSERT_TRUE(flood_seed(f, 6, 5, sx, sy));
  EXPECT_EQ(sx, 5);
  EXPECT_EQ(sy, 5);
}

// The second slot is what makes half resolution close: a contour drawn as a staircase, where
// most 2x2 blocks hold two contour pixels, against the brute-force nearest.
TEST(DistanceKernel, HalfResolutionFloodFindsNearlyTheExactDistanceNearAContour) {
  std::vector<std::string> rows;
  const int w = 64, h = 64;
  for (int y = 0; y < h; ++y) {
    std::string r(w, '.');
    for (int x = 0; x < w; ++x)
      if ((x - 31.5) * (x - 31.5) + (y - 31.5) * (y - 31.5) < 22.0 * 22.0) r[x] = '#';
    rows.push_back(r);
  }
  std::vector<float> coverage, depth;
  for (const auto& r : rows)
    for (char c : r) {
      coverage.push_back(c == '#' ? 1.0f : 0.0f);
      depth.push_back(1.0f);
    }
  const DistanceGBuffer g{w, h, coverage.data(), depth.data()};
  std::vector<std::pair<int, int>> all;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (is_contour_pixel(g, x, y)) all.push_back({x, y});
  const DistanceSettings s = settings_for(1080);
  const FloodImage half = jump_flood(contour_seeds(g, 2), s);
  double worst = 0, sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int64_t best = std::numeric_limits<int64_t>::max();
      for (const auto& [sx, sy] : all) best = std::min(best, d2(x, y, sx, sy));
      int sx, sy;
      ASSERT_TRUE(flood_seed(half, x, y, sx, sy));
      const double err = std::sqrt(static_cast<double>(d2(x, y, sx, sy))) - std::sqrt(static_cast<double>(best));
      ASSERT_GE(err, 0);
      worst = std::max(worst, err);
      sum += err;
    }
  // Measured on this circle: keeping only a texel's first seed, 0.13 px off on average and 1.41 at
  // worst; with the second, 0.00002 and 0.04.
  EXPECT_LT(sum / (w * h), 0.02);
  EXPECT_LT(worst, 1.0);
}

TEST(DistanceKernel, FloodTexelsAreReadInEachResolutionsEncoding) {
  // Full resolution: (x, y, 1, 0) or 0; half: (x + 1, y + 1, x2 + 1, y2 + 1), 0 for none.
  const std::vector<float> full{3, 4, 1, 0, 0, 0, 0, 0};
  FloodImage f = flood_from_texels(full.data(), 2, 1, 4, 1);
  EXPECT_EQ(f.x, (std::vector<int32_t>{3, -1}));
  EXPECT_EQ(f.y, (std::vector<int32_t>{4, -1}));
  const std::vector<float> half{1, 1, 0, 0, 4, 5, 2, 1, 0, 0, 0, 0};
  f = flood_from_texels(half.data(), 3, 1, 4, 2);
  EXPECT_EQ(f.x, (std::vector<int32_t>{0, 3, -1}));
  EXPECT_EQ(f.y, (std::vector<int32_t>{0, 4, -1}));
  EXPECT_EQ(f.x2, (std::vector<int32_t>{-1, 1, -1}));
  EXPECT_EQ(f.y2, (std::vector<int32_t>{-1, 0, -1}));
}

TEST(DistanceKernel, SeedDistanceIsInPixelsAt1080Lines) {
  FloodImage f = no_seeds(10, 540);
  f.x[0] = 3, f.y[0] = 4;  // pixel (0, 0) holds the seed (3, 4): 5 pixels at 540 lines
  EXPECT_FLOAT_EQ(seed_distance(f, 0, 0, 540, 10), 10.0f);
  EXPECT_EQ(seed_distance(f, 0, 0, 540, 9.9), kFar);  // beyond the reach: none
  EXPECT_EQ(seed_distance(no_seeds(2, 2), 0, 0, 2, 1080), kFar);
  EXPECT_EQ(contour_value(kFar, 6), 1.0f);
  EXPECT_FLOAT_EQ(contour_value(3, 6), 0.5f);
  EXPECT_EQ(sculpt_value(0, 5, 540), 0.0f);
  EXPECT_FLOAT_EQ(sculpt_value(5, 5, 540), 0.5f);
  EXPECT_FLOAT_EQ(sculpt_value(kFar, kFar, 540), 0.5f);
  EXPECT_FLOAT_EQ(outside_value(12, 24), 0.5f);
}

}  // namespace
}  // namespace stylc
