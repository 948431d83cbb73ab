#include "bake/map_baker.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "stylc/diagnostics.h"

namespace stylc {
namespace {

Map value_map(std::vector<std::pair<double, double>> stops, int resolution, Interpolation interp = Interpolation::Linear) {
  Map m;
  m.name = "m";
  m.kind = MapKind::Value;
  m.interpolation = interp;
  m.resolution = resolution;
  for (auto [p, v] : stops) m.stops.push_back(MapStop{p, Color{v, v, v, 1}, Span{}});
  return m;
}

BakedMap bake(const Map& m) {
  Diagnostics d;
  auto b = bake_map(m, d);
  EXPECT_TRUE(b.has_value());
  return b ? *b : BakedMap{};
}

}  // namespace

TEST(MapBaker, TexelCentresHoldExactStopValues) {
  // Texel i sits at i / (N - 1): 0, 0.25, 0.5, 0.75, 1.
  BakedMap b = bake(value_map({{0, 0.2}, {1, 0.6}}, 5));
  ASSERT_EQ(b.resolution(), 5);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(b.texels[i][0], 0.2 + 0.4 * i / 4.0);
  // A lookup between centres interpolates linearly and reproduces the linear map exactly.
  EXPECT_NEAR(lookup(b.texels, b.filter, 0.1)[0], 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(lookup(b.texels, b.filter, 1.0)[0], 0.6);
  EXPECT_DOUBLE_EQ(lookup(b.texels, b.filter, -3.0)[0], 0.2);   // clamped
  EXPECT_DOUBLE_EQ(lookup(b.texels, b.filter, std::nan(""))[0], 0.2);  // NaN reads texel 0
}

TEST(MapBaker, EndValuesHoldOutsideTheStops) {
  BakedMap b = bake(value_map({{0.25, 0.1}, {0.75, 0.9}}, 5));
  EXPECT_DOUBLE_EQ(b.texels[0][0], 0.1);
  EXPECT_DOUBLE_EQ(b.texels[2][0], 0.5);
  EXPECT_DOUBLE_EQ(b.texels[4][0], 0.9);
}

TEST(MapBaker, HardStepIsRightContinuous) {
  // Two stops at 0.5: the texel exactly at 0.5 takes the value after the step.
  BakedMap b = bake(value_map({{0, 0}, {0.5, 0}, {0.5, 1}, {1, 1}}, 3));
  EXPECT_DOUBLE_EQ(b.texels[0][0], 0);
  EXPECT_DOUBLE_EQ(b.texels[1][0], 1);
  EXPECT_DOUBLE_EQ(b.texels[2][0], 1);
}

TEST(MapBaker, SmoothAndConstantInterpolation) {
  Map smooth = value_map({{0, 0}, {1, 1}}, 5, Interpolation::Smooth);
  BakedMap s = bake(smooth);
  EXPECT_DOUBLE_EQ(s.texels[1][0], 0.25 * 0.25 * (3 - 0.5));
  Map constant = value_map({{0, 0.1}, {0.5, 0.7}, {1, 0.9}}, 5, Interpolation::Constant);
  BakedMap c = bake(constant);
  EXPECT_EQ(c.filter, MapFilter::Nearest);
  EXPECT_DOUBLE_EQ(c.texels[1][0], 0.1);
  EXPECT_DOUBLE_EQ(c.texels[2][0], 0.7);
  EXPECT_DOUBLE_EQ(c.texels[3][0], 0.7);
  EXPECT_DOUBLE_EQ(c.texels[4][0], 0.9);
  // Nearest lookups never blend two bands.
  EXPECT_DOUBLE_EQ(lookup(c.texels, c.filter, 0.3)[0], 0.1);
  EXPECT_DOUBLE_EQ(lookup(c.texels, c.filter, 0.4)[0], 0.7);
}

TEST(MapBaker, PaintFlatGradientAndBlurApplyInOrderInsideTheirRange) {
  Map m = value_map({{0, 0}, {1, 0}}, 11);
  PaintOp flat;
  flat.tool = PaintOp::Tool::Flat;
  flat.from_param = 0.5;
  flat.to_param = 1;
  flat.value = Color{1, 1, 1, 1};
  PaintOp grad;
  grad.tool = PaintOp::Tool::Gradient;
  grad.from_param = 0;
  grad.to_param = 0.2;
  grad.from = Color{0.2, 0.2, 0.2, 1};
  grad.to = Color{0.4, 0.4, 0.4, 1};
  m.paint = {flat, grad};
  BakedMap b = bake(m);
  EXPECT_DOUBLE_EQ(b.texels[0][0], 0.2);
  EXPECT_NEAR(b.texels[1][0], 0.3, 1e-12);
  EXPECT_NEAR(b.texels[2][0], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(b.texels[3][0], 0);
  EXPECT_DOUBLE_EQ(b.texels[5][0], 1);

  PaintOp blur;
  blur.tool = PaintOp::Tool::Blur;
  blur.from_param = 0.4;
  blur.to_param = 0.6;
  blur.sigma = 0.1;
  m.paint.push_back(blur);
  BakedMap blurred = bake(m);
  // Inside the range the step is softened, symmetric about it; outside nothing changed.
  EXPECT_GT(blurred.texels[4][0], 0.0);
  EXPECT_LT(blurred.texels[5][0], 1.0);
  EXPECT_LT(blurred.texels[4][0], blurred.texels[5][0]);
  EXPECT_LT(blurred.texels[5][0], blurred.texels[6][0]);
  EXPECT_DOUBLE_EQ(blurred.texels[3][0], 0);
  EXPECT_DOUBLE_EQ(blurred.texels[7][0], 1);
}

TEST(MapBaker, BlurWorkIsBounded) {
  Map m = value_map({{0, 0}, {1, 1}}, 16384);
  PaintOp blur;
  blur.tool = PaintOp::Tool::Blur;
  blur.from_param = 0;
  blur.to_param = 1;
  blur.sigma = 1;
  m.paint = {blur, blur};
  Diagnostics d;
  EXPECT_FALSE(bake_map(m, d).has_value());
  EXPECT_NE(d.all().at(0).message.find("too expensive"), std::string::npos);
}

TEST(MapBaker, IdentityMaps) {
  EXPECT_TRUE(is_identity_map(value_map({{0, 0}, {1, 1}}, 256)));
  EXPECT_TRUE(is_identity_map(value_map({{0, 0}, {0.3, 0.3}, {1, 1}}, 16)));
  EXPECT_FALSE(is_identity_map(value_map({{0, 0}, {1, 1}}, 256, Interpolation::Smooth)));
  EXPECT_FALSE(is_identity_map(value_map({{0, 0}, {0.5, 0.5}, {0.5, 0.5}, {1, 1}}, 256)));
  EXPECT_FALSE(is_identity_map(value_map({{0, 0.1}, {1, 1}}, 256)));
  EXPECT_FALSE(is_identity_map(value_map({{0.2, 0.2}, {1, 1}}, 256)));  // flat below 0.2
}

TEST(MapBaker, ImageRowIsReadAsStored) {
  const std::string path = (std::filesystem::temp_directory_path() / "stylc_map_baker_row.png").string();
  {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(3, 2, 3, OIIO::TypeDesc::UINT8);
    const unsigned char px[18] = {0, 0, 0, 255, 0, 0, 0, 255, 0, 10, 20, 30, 40, 50, 60, 70, 80, 90};
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
    out->close();
  }
  Map m;
  m.name = "img";
  m.kind = MapKind::Color;
  m.image = "row.png";
  m.image_path = path;
  m.row = 1;
  m.resolution = 3;
  BakedMap b = bake(m);
  EXPECT_NEAR(b.texels[0][0], 10 / 255.0, 1e-6);
  EXPECT_NEAR(b.texels[2][2], 90 / 255.0, 1e-6);
  EXPECT_DOUBLE_EQ(b.texels[1][3], 1);
  std::filesystem::remove(path);
}

}  // namespace stylc
