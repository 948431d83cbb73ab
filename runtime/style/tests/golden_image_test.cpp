// Golden images: every example style on the built-in knot at 128 x 128, compared with
// tests/golden/images/NAME.png within a tolerance. The Mesa/lavapipe version that made them is
// recorded beside them (device.txt): another driver may differ by more than rounding near hard
// steps, which the tolerance allows on a few pixels. Regenerate with
// STYLC_UPDATE_GOLDENS=1 build/bin/stylc_style_tests --gtest_filter='*GoldenImages*'
// (scripts/update-goldens.sh does it) and look at the images before committing them.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "stylrun/image_io.h"
#include "style_test_support.h"

namespace stylrun::test {
namespace fs = std::filesystem;

class GoldenImages : public GpuTest, public testing::WithParamInterface<std::string> {};

TEST_P(GoldenImages, MatchWithinTolerance) {
  const fs::path dir = fs::path(STYLC_SOURCE_DIR) / "tests/golden/images";
  const fs::path golden = dir / (fs::path(GetParam()).stem().string() + ".png");
  Rendered r = render(compile_file(GetParam()), "builtin:knot", 128);
  if (std::getenv("STYLC_UPDATE_GOLDENS")) {
    write_png(golden, r.color);
    std::ofstream(dir / "device.txt") << gpu().driver_description() << "\n";
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; regenerate the goldens";
  const FloatImage expected = read_image(golden);
  ASSERT_EQ(expected.width, 128u);
  ASSERT_EQ(expected.channels, 4u);
  size_t off = 0;
  double worst = 0;
  for (size_t i = 0; i < expected.pixels.size(); ++i) {
    // The golden is 8-bit: half a step of rounding, plus 2/255 of driver arithmetic.
    const double d = std::abs(static_cast<double>(r.color.pixels[i]) - expected.pixels[i]);
    worst = std::max(worst, d);
    if (d > 2.5 / 255.0) ++off;
  }
  EXPECT_LE(off, expected.pixels.size() / 1000) << "max difference " << worst * 255 << "/255";
}

INSTANTIATE_TEST_SUITE_P(Styles, GoldenImages, testing::ValuesIn(example_styles()), style_test_name);

}  // namespace stylrun::test
