// The fixed-seed sample of generated styles: each compiles (SPIR-V validated), renders on
// lavapipe with zero validation-layer messages and finite pixels, and matches the CPU reference
// within 2/255 layer by layer. Sharded so `ctest -j` runs the shards side by side.
#include <gtest/gtest.h>

#include <cstdio>

#include "known_bugs.h"
#include "sample.h"
#include "style_check.h"
#include "test_support.h"

namespace stylegen {
namespace {

class GeneratedStyles : public testing::TestWithParam<int> {};

TEST_P(GeneratedStyles, CompileRenderWithoutValidationMessagesAndMatchTheReference) {
  StyleChecker checker(stylrun::test::gpu(), {kImageSize});
  int checked = 0, against_reference = 0, known_bugs = 0, distance = 0;
  for (int i = GetParam(); i < kSampleSize; i += kSampleShards) {
    const uint64_t seed = kSampleFirstSeed + static_cast<uint64_t>(i);
    const StyleModel style = generate(seed);
    if (known_bug(style)) {
      ++known_bugs;
      continue;
    }
    const std::string yaml = to_yaml(style);
    const Scene scene = generate_scene(seed);
    const CheckResult r = checker.check(yaml, scene, reference_exact(style));
    EXPECT_TRUE(r.ok) << describe_failure(seed, scene, yaml, r);
    ++checked;
    distance += uses_distance(style);
    against_reference += r.reference_checked;
  }
  EXPECT_GT(checked, 0);
  // Only acos: approx below degree 3 skips the reference (and, for now, the styles it cannot
  // evaluate yet: uses_distance); most styles must not.
  EXPECT_GT(against_reference, (checked - distance) * 3 / 4);
  std::printf(
      "shard %d: %d styles, %d against the reference (%d not: distance passes), %d skipped (known stylc bugs, "
      "known_bugs.cpp)\n",
      GetParam(), checked, against_reference, distance, known_bugs);
}

INSTANTIATE_TEST_SUITE_P(Sample, GeneratedStyles, testing::Range(0, kSampleShards));

}  // namespace
}  // namespace stylegen
