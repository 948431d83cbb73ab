#include "bake/atlas.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

namespace stylc {
namespace {

BakedMap table(std::vector<Color> texels, MapKind kind = MapKind::Color) {
  BakedMap b;
  b.kind = kind;
  b.texels = std::move(texels);
  return b;
}

}  // namespace

TEST(Atlas, OneRowPerMapWidthOfTheWidestAndQuantized) {
  BakedMap a = table({{0, 0, 0, 1}, {1, 0.5, 0.25, 0.2}});
  BakedMap b = table({{0.1, 0.1, 0.1, 1}, {0.2, 0.2, 0.2, 1}, {0.3, 0.3, 0.3, 1}, {0.4, 0.4, 0.4, 1}}, MapKind::Value);
  Atlas atlas = build_atlas({{3, &a}, {7, &b}}, Quality::AtlasFormat::Unorm8);
  EXPECT_EQ(atlas.width, 4);
  EXPECT_EQ(atlas.height, 2);
  ASSERT_EQ(atlas.rows.size(), 2u);
  EXPECT_EQ(atlas.rows[0].map, 3);
  EXPECT_EQ(atlas.rows[1].resolution, 4);
  // 0.5 is not a multiple of 1/255: it is stored as 128/255.
  EXPECT_DOUBLE_EQ(atlas.texels(0)[1][1], static_cast<float>(128 / 255.0));
  EXPECT_EQ(atlas.texels(0).size(), 2u);
  // Texels past a short row repeat its last one.
  EXPECT_EQ(atlas.pixels[3 * 4 + 0], atlas.pixels[1 * 4 + 0]);
  std::vector<uint8_t> bytes = atlas.encoded();
  EXPECT_EQ(bytes.size(), 4u * 2 * 4);
  EXPECT_EQ(bytes[4 + 1], 128);
}

TEST(Atlas, QuantizeMatchesEachFormat) {
  EXPECT_DOUBLE_EQ(quantize(0.5, Quality::AtlasFormat::Unorm8), 128 / 255.0);
  EXPECT_DOUBLE_EQ(quantize(0.5, Quality::AtlasFormat::Unorm16), 32768 / 65535.0);
  EXPECT_DOUBLE_EQ(quantize(0.1, Quality::AtlasFormat::Float32), static_cast<double>(0.1f));
  EXPECT_DOUBLE_EQ(quantize(7, Quality::AtlasFormat::Unorm8), 1.0);
}

TEST(Atlas, WrittenFilesReadBackBitExactWithStraightAlpha) {
  BakedMap a = table({{1, 0.5, 0, 0.25}, {0.2, 0.4, 0.6, 0.0}});
  for (auto format : {Quality::AtlasFormat::Unorm8, Quality::AtlasFormat::Unorm16, Quality::AtlasFormat::Float32}) {
    Atlas atlas = build_atlas({{0, &a}}, format);
    const std::string path = (std::filesystem::temp_directory_path() /
                              (std::string("stylc_atlas_test_") + atlas_format_name(format) + atlas_extension(format)))
                                 .string();
    std::string error;
    ASSERT_TRUE(write_atlas(atlas, path, error)) << error;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 2);
    EXPECT_EQ(in->spec().nchannels, 4);
    std::vector<float> px(8);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    in->close();
    // Colour under alpha 0 survives: nothing premultiplied it away.
    for (size_t i = 0; i < px.size(); ++i) EXPECT_FLOAT_EQ(px[i], atlas.pixels[i]) << atlas_format_name(format) << " " << i;
    std::filesystem::remove(path);
  }
}

}  // namespace stylc
