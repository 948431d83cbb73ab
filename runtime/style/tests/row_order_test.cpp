// The row-order constant (STYLC_ROWS_DOWN, docs/targets.md): the GL targets get -1, since an
// OpenGL engine's G-buffer has row 0 at the bottom and gl_FragCoord starts bottom-left. Every
// example style is run both ways on Vulkan: as usual, and over the G-buffer turned upside down
// with the constant at -1 (RowOrder::up), as a GL engine would run the glsl330 / essl300
// output (the same SPIR-V, cross-compiled). Turned back, the two images must be the same: the
// curvature keeps its sign, LIC its direction and the view vector its reconstruction. Without
// the constant (or with it ignored) the curvature and LIC styles differ by whole tones.
#include <gtest/gtest.h>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

class RowOrderTest : public testing::TestWithParam<std::string> {};

TEST_P(RowOrderTest, AnUpsideDownGBufferWithTheConstantGivesTheSameImage) {
  ViewSettings view;
  view.orbit.azimuth_deg = 35;
  view.orbit.elevation_deg = 25;
  // The knot: not symmetric under a vertical flip from this view, and curved everywhere.
  const Rendered down = render(compile_file(GetParam()), "builtin:knot", 96, view, RowOrder::down);
  const Rendered up = render(compile_file(GetParam()), "builtin:knot", 96, view, RowOrder::up);
  ASSERT_EQ(down.color.pixels.size(), up.color.pixels.size());
  double worst = 0;
  size_t covered = 0;
  for (size_t i = 0; i < down.color.pixels.size(); ++i) {
    worst = std::max(worst, static_cast<double>(std::abs(down.color.pixels[i] - up.color.pixels[i])));
    covered += i % 4 == 3 && down.color.pixels[i] > 0.5f;
  }
  EXPECT_GT(covered, 96u * 96u / 10) << "the knot must cover the image";
  // The same operations on the same values, but for the view vector's rows counted from the
  // other end, (h - 1 - y + 0.5) / h, which rounds differently: 1.3e-5 at most, measured.
  EXPECT_LE(worst, 1e-4) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Styles, RowOrderTest, testing::ValuesIn(example_styles()), style_test_name);

}  // namespace
}  // namespace stylrun::test
