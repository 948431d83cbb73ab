#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/pixel_format.h"

namespace stylrun {
namespace {

TEST(PixelFormat, EncodesAndDecodesEveryKind) {
  const std::vector<float> values = {0.0f, 0.25f, 1.0f, -0.5f, 2.0f, 0.5f, 1.0f / 3.0f, 0.75f};
  for (const char* name : {"rgba8_unorm", "rgba16_unorm", "rgba16f", "rgba32f", "r32f", "rg16f"}) {
    const PixelFormatInfo& info = pixel_format_info(parse_pixel_format(name));
    std::vector<std::byte> bytes(values.size() * info.bytes_per_channel);
    encode_texels(info, values, bytes);
    std::vector<float> back(values.size());
    decode_texels(info, bytes, back);
    for (size_t i = 0; i < values.size(); ++i) {
      float want = values[i];
      if (info.kind == PixelFormatInfo::Kind::unorm) {
        const float max = info.bytes_per_channel == 1 ? 255.0f : 65535.0f;
        want = std::round(std::clamp(want, 0.0f, 1.0f) * max) / max;
      }
      const float tolerance = info.kind == PixelFormatInfo::Kind::sfloat && info.bytes_per_channel == 2 ? 1e-3f : 0.0f;
      EXPECT_NEAR(back[i], want, tolerance) << name << " value " << i;
    }
  }
  EXPECT_EQ(parse_pixel_format("rgba8"), VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_THROW(parse_pixel_format("rgb8"), Error);
  EXPECT_THROW(pixel_format_info(VK_FORMAT_B8G8R8A8_SRGB), Error);
}

// Every 8-bit code comes back from its own value and from just either side of its rounding
// bounds; NaN is 0, as a unorm target stores it.
TEST(PixelFormat, Unorm8RoundsToTheNearestCode) {
  const PixelFormatInfo& info = pixel_format_info(VK_FORMAT_R8G8B8A8_UNORM);
  std::vector<float> values;
  std::vector<int> want;
  for (int k = 0; k < 256; ++k) {
    values.insert(values.end(), {k / 255.0f, std::nextafter((k - 0.5f) / 255.0f, 1.0f), std::nextafter((k + 0.5f) / 255.0f, 0.0f)});
    want.insert(want.end(), {k, k, k});
  }
  values.insert(values.end(), {std::nanf(""), -1.0f, 7.0f, 0.5f / 255.0f});
  want.insert(want.end(), {0, 0, 255, 1});  // half a code rounds away from zero
  std::vector<std::byte> bytes(values.size());
  encode_texels(info, values, bytes);
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(static_cast<int>(bytes[i]), want[i]) << "value " << values[i];
}

}  // namespace
}  // namespace stylrun
