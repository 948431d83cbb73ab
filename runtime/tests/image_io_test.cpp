#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/image_io.h"
#include "test_support.h"

namespace stylrun {
namespace {

using test::TempDir;

FloatImage gradient(uint32_t channels) {
  FloatImage image(7, 5, channels);
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x)
      for (uint32_t c = 0; c < channels; ++c) image.at(x, y, c) = 0.1f * x - 0.05f * y + 0.3f * c;
  return image;
}

size_t entries(const std::filesystem::path& dir) {
  return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(ImageIo, PngStoresClampedRoundedEightBitValues) {
  TempDir dir;
  const FloatImage image = gradient(4);
  write_png(dir / "out.png", image);
  const FloatImage back = read_image(dir / "out.png");
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  ASSERT_EQ(back.channels, 4u);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float want = std::round(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f) / 255.0f;
    ASSERT_FLOAT_EQ(back.pixels[i], want) << i;
  }
  EXPECT_EQ(entries(dir.path()), 1u) << "no temporary file may remain";
}

TEST(ImageIo, ExrKeepsFloatsExactly) {
  TempDir dir;
  for (uint32_t channels : {1u, 4u}) {
    const FloatImage image = gradient(channels);
    write_exr(dir / "out.exr", image);  // the second write replaces the first
    const FloatImage back = read_image(dir / "out.exr");
    ASSERT_EQ(back.channels, channels);
    EXPECT_EQ(back.pixels, image.pixels);
  }
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(ImageIo, FailedWritesLeaveNothingBehind) {
  TempDir dir;
  EXPECT_THROW(write_png(dir / "missing" / "out.png", gradient(4)), Error);
  // The rename onto a (non-empty) directory fails after the temporary file was written.
  std::filesystem::create_directories(dir / "taken.png" / "inside");
  try {
    write_png(dir / "taken.png", gradient(4));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("taken.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path()), 1u) << "only the pre-existing directory may remain";
  EXPECT_THROW(write_png(dir / "empty.png", FloatImage()), Error);
  EXPECT_THROW(read_image(dir / "nothing.png"), Error);
}

}  // namespace
}  // namespace stylrun
