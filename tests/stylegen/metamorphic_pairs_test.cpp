// Metamorphic pairs from the generator: a generated style and a rewrite of it that must not
// change the image (rewrites.h lists them and why each is exact) render the same on lavapipe.
// The optimizer often makes both shaders identical (CSE sorts commutative operands, folding
// cancels double inversions, identity maps are removed); the check is on the images anyway.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "known_bugs.h"
#include "rewrites.h"
#include "sample.h"
#include "style_check.h"
#include "test_support.h"

namespace stylegen {
namespace {

// Pixels are compared where a map-lookup shift of 1e-4 moves the reference by at most 2/255
// (a map slope below ~80): there a float-rounding difference between the two shaders (a
// reordered product differs by an ulp or so) moves a pixel by far less than this.
constexpr double kUnstable = 2.0 / 255.0;
constexpr double kPairTolerance = 1e-3;

class MetamorphicPairs : public testing::TestWithParam<int> {};

TEST_P(MetamorphicPairs, RewrittenStylesRenderTheSameImage) {
  StyleChecker checker(stylrun::test::gpu(), {kImageSize});
  int pairs = 0, identical_spirv = 0, known_bugs = 0, distance = 0;
  size_t compared = 0, skipped = 0;
  const uint64_t messages_before = stylrun::test::gpu().validation_message_count();
  for (int i = GetParam(); i < kPairCount; i += kPairShards) {
    const uint64_t seed = kPairFirstSeed + static_cast<uint64_t>(i);
    const StyleModel a = generate(seed);
    const RewrittenStyle b = rewrite(a, seed);
    ASSERT_FALSE(b.applied.empty()) << "seed " << seed;
    if (known_bug(a) || known_bug(b.style)) {
      ++known_bugs;
      continue;
    }
    if (uses_distance(a)) {  // unstable_pixels() needs the CPU reference, which cannot evaluate it yet
      ++distance;
      continue;
    }
    const std::string ya = to_yaml(a), yb = to_yaml(b.style);
    std::string applied;
    for (const std::string& s : b.applied) applied += "  " + s + "\n";
    const Scene scene = generate_scene(seed);
    CheckResult fa, fb;
    std::optional<Render> ra = checker.render(ya, scene, fa);
    std::optional<Render> rb = checker.render(yb, scene, fb);
    ASSERT_TRUE(ra) << describe_failure(seed, scene, ya, fa);
    ASSERT_TRUE(rb) << "rewritten:\n" << applied << describe_failure(seed, scene, yb, fb);
    ++pairs;
    identical_spirv += ra->compiled.spirv == rb->compiled.spirv;
    const std::vector<bool> unstable = unstable_pixels(*ra, kUnstable);
    double worst = 0;
    uint32_t wx = 0, wy = 0;
    for (uint32_t y = 0; y < ra->color.height; ++y)
      for (uint32_t x = 0; x < ra->color.width; ++x) {
        // Counted over pixels either image covers; the transparent background is compared too.
        const bool shown = ra->color.at(x, y, 3) > 0 || rb->color.at(x, y, 3) > 0;
        if (unstable[static_cast<size_t>(y) * ra->color.width + x]) {
          skipped += shown;
          continue;
        }
        compared += shown;
        for (uint32_t c = 0; c < 4; ++c) {
          const double d = std::abs(static_cast<double>(ra->color.at(x, y, c)) - rb->color.at(x, y, c));
          if (!(d <= worst)) worst = d, wx = x, wy = y;  // NaN counts as worst
        }
      }
    EXPECT_LE(worst, kPairTolerance) << "pair seed " << seed << ": max difference " << worst << " at " << wx << ","
                                     << wy << "\nrewrites:\n"
                                     << applied << "--- original ---\n"
                                     << ya << "--- rewritten ---\n"
                                     << yb;
  }
  EXPECT_EQ(stylrun::test::gpu().validation_message_count(), messages_before);
  EXPECT_GT(compared, 4 * skipped) << "most shown pixels should be comparable";
  std::printf(
      "shard %d: %d pairs (%d with identical SPIR-V), %zu pixels compared, %zu on steps skipped, %d pairs skipped (known "
      "stylc bugs), %d (distance passes: no reference yet)\n",
      GetParam(), pairs, identical_spirv, compared, skipped, known_bugs, distance);
}

INSTANTIATE_TEST_SUITE_P(Pairs, MetamorphicPairs, testing::Range(0, kPairShards));

}  // namespace
}  // namespace stylegen
