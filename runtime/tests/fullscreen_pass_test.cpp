#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/fullscreen_pass.h"
#include "stylrun/gbuffer.h"
#include "stylrun/pixel_format.h"
#include "stylrun_shaders/test_chain_frag.h"
#include "stylrun_shaders/test_style_frag.h"
#include "test_support.h"

namespace stylrun {
namespace {

constexpr uint32_t kSize = 64;
constexpr uint32_t kAtlasWidth = 16;

struct StyleParams {  // std140 layout of test_style.frag's block
  glm::vec4 light;
  glm::vec4 tint;
};
struct ChainParams {
  glm::vec4 gain;
};

// Row 0 is a decoy (a wrong row would show), row 1 a ramp with distinct channels.
FloatImage make_atlas() {
  FloatImage atlas(kAtlasWidth, 2, 4);
  for (uint32_t i = 0; i < kAtlasWidth; ++i) {
    const float s = static_cast<float>(i) / (kAtlasWidth - 1);
    const float row0[4] = {1.0f, 0.0f, 1.0f, 1.0f};
    const float row1[4] = {s, s * s, 1.0f - s, 1.0f};
    for (uint32_t c = 0; c < 4; ++c) {
      atlas.at(i, 0, c) = row0[c];
      atlas.at(i, 1, c) = row1[c];
    }
  }
  return atlas;
}

// What the GPU sees of the atlas: the float values quantised through `format`.
FloatImage quantised(const FloatImage& image, VkFormat format) {
  const PixelFormatInfo& info = pixel_format_info(format);
  std::vector<std::byte> bytes(image.pixels.size() * info.bytes_per_channel);
  encode_texels(info, image.pixels, bytes);
  FloatImage out(image.width, image.height, image.channels);
  decode_texels(info, bytes, out.pixels);
  return out;
}

// test_style.frag on the CPU.
glm::vec4 reference_style(const FloatImage& normal, const FloatImage& atlas, const StyleParams& p, uint32_t x, uint32_t y) {
  const glm::vec3 n(normal.at(x, y, 0), normal.at(x, y, 1), normal.at(x, y, 2));
  const float ndl = std::clamp(glm::dot(n, glm::vec3(p.light)), 0.0f, 1.0f);
  const int size = static_cast<int>(atlas.width);
  const float fx = ndl * static_cast<float>(size - 1);
  const int i0 = std::min(static_cast<int>(std::floor(fx)), size - 1);
  const int i1 = std::min(i0 + 1, size - 1);
  const float f = fx - static_cast<float>(i0);
  glm::vec3 ramp;
  for (int c = 0; c < 3; ++c) ramp[c] = glm::mix(atlas.at(i0, 1, c), atlas.at(i1, 1, c), f);
  return {ramp * glm::vec3(p.tint) + p.tint.a * static_cast<float>(y), normal.at(x, y, 3)};
}

std::vector<uint32_t> words(const uint32_t* data, size_t count) { return {data, data + count}; }

class FullscreenPassTest : public test::GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    static const GpuMesh sphere(test::gpu(), make_builtin("sphere"));
    gbuffer_ = std::make_unique<GBuffer>(test::gpu(), GBufferChannels{GBufferChannel::normal}, VkExtent2D{kSize, kSize});
    OrbitParams orbit;
    orbit.azimuth_deg = 20.0f;
    orbit.elevation_deg = 10.0f;
    gbuffer_->render(sphere, orbit_camera(orbit, {glm::vec3(0.0f), 1.0f}, 1.0f));
    normal_ = gbuffer_->read_back(GBufferChannel::normal);
  }

  FullscreenPassDesc style_desc(const GpuImage& atlas, VkFormat output) const {
    FullscreenPassDesc desc;
    desc.name = "test style pass";
    desc.fragment_spirv = words(test_style_frag, std::size(test_style_frag));
    desc.bindings = {UniformBinding{0, to_bytes(params_)},
                     ImageBinding{1, &gbuffer_->image(GBufferChannel::normal)},
                     ImageBinding{2, &atlas}};
    desc.outputs = {output};
    desc.extent = {kSize, kSize};
    return desc;
  }

  std::unique_ptr<GBuffer> gbuffer_;
  FloatImage normal_;
  StyleParams params_{glm::vec4(glm::normalize(glm::vec3(0.3f, 0.6f, 0.74f)), 0.0f),
                      glm::vec4(0.9f, 0.7f, 0.5f, 1.0f / 256.0f)};
};

class AtlasFormat : public FullscreenPassTest, public ::testing::WithParamInterface<VkFormat> {};

TEST_P(AtlasFormat, MatchesTheCpuReference) {
  const FloatImage atlas = make_atlas();
  const GpuImage atlas_gpu = GpuImage::texture(test::gpu(), atlas, GetParam());
  const FloatImage seen_atlas = quantised(atlas, GetParam());
  FullscreenPass pass(test::gpu(), style_desc(atlas_gpu, VK_FORMAT_R32G32B32A32_SFLOAT));
  const std::optional<double> ms = pass.run();
  ASSERT_TRUE(ms.has_value());
  const FloatImage out = pass.read_back();
  ASSERT_EQ(out.channels, 4u);
  size_t covered = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec4 want = reference_style(normal_, seen_atlas, params_, x, y);
      covered += want.a > 0.0f;
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(out.at(x, y, c), want[c], 2e-5f) << x << "," << y << " channel " << c;
    }
  }
  EXPECT_GT(covered, kSize * kSize / 2);
}

INSTANTIATE_TEST_SUITE_P(Formats, AtlasFormat,
                         ::testing::Values(VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_UNORM,
                                           VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT),
                         [](const auto& info) { return std::string(pixel_format_info(info.param).name); });

TEST_F(FullscreenPassTest, Unorm8OutputQuantisesTheSameFunction) {
  const FloatImage atlas = make_atlas();
  const GpuImage atlas_gpu = GpuImage::texture(test::gpu(), atlas, VK_FORMAT_R8G8B8A8_UNORM);
  FullscreenPass pass(test::gpu(), style_desc(atlas_gpu, VK_FORMAT_R8G8B8A8_UNORM));
  pass.run();
  const FloatImage out = pass.read_back();
  const FloatImage seen_atlas = quantised(atlas, VK_FORMAT_R8G8B8A8_UNORM);
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec4 want = glm::clamp(reference_style(normal_, seen_atlas, params_, x, y), 0.0f, 1.0f);
      // Vulkan allows unorm conversion to round either way, hence one step of tolerance.
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(out.at(x, y, c), want[c], 1.0f / 255.0f + 1e-6f) << x << "," << y;
    }
  }
}

TEST_F(FullscreenPassTest, ScissorLimitsTheDrawnPixels) {
  const GpuImage atlas_gpu = GpuImage::texture(test::gpu(), make_atlas(), VK_FORMAT_R32G32B32A32_SFLOAT);
  FullscreenPass pass(test::gpu(), style_desc(atlas_gpu, VK_FORMAT_R32G32B32A32_SFLOAT));
  pass.run();
  const FloatImage full = pass.read_back();
  const VkRect2D rect{{10, 20}, {30, 12}};
  pass.run(rect);
  const FloatImage clipped = pass.read_back();
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const bool inside = x >= 10 && x < 40 && y >= 20 && y < 32;
      for (uint32_t c = 0; c < 4; ++c) ASSERT_EQ(clipped.at(x, y, c), inside ? full.at(x, y, c) : 0.0f) << x << "," << y;
    }
  }
  // Rectangles reaching past the image are clipped, not rejected.
  pass.run(VkRect2D{{-5, 60}, {20, 100}});
  const FloatImage edge = pass.read_back();
  EXPECT_EQ(edge.at(14, 63, 0), full.at(14, 63, 0));
  EXPECT_EQ(edge.at(15, 63, 0), 0.0f);
  EXPECT_EQ(edge.at(0, 59, 3), 0.0f);
}

TEST_F(FullscreenPassTest, PassesChainAndRebind) {
  const GpuImage atlas_gpu = GpuImage::texture(test::gpu(), make_atlas(), VK_FORMAT_R32G32B32A32_SFLOAT);
  FullscreenPass first(test::gpu(), style_desc(atlas_gpu, VK_FORMAT_R32G32B32A32_SFLOAT));
  FullscreenPassDesc chain_desc;
  chain_desc.name = "test chain pass";
  chain_desc.fragment_spirv = words(test_chain_frag, std::size(test_chain_frag));
  ChainParams gain{glm::vec4(2.0f, 1.0f, 0.5f, 0.0f)};
  chain_desc.bindings = {UniformBinding{0, to_bytes(gain)}, ImageBinding{1, &first.output()}};
  chain_desc.outputs = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT};
  chain_desc.extent = {kSize, kSize};
  FullscreenPass second(test::gpu(), chain_desc);
  ASSERT_EQ(second.output_count(), 2u);

  auto check = [&](const FloatImage& input, const glm::vec4& g) {
    const FloatImage blurred = second.read_back(0);
    const FloatImage copied = second.read_back(1);
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const uint32_t xr = std::min(x + 1, kSize - 1);
        for (uint32_t c = 0; c < 3; ++c) {
          const float want = 0.5f * (input.at(x, y, c) + input.at(xr, y, c)) * g[c];
          ASSERT_NEAR(blurred.at(x, y, c), want, 1e-5f) << x << "," << y;
          ASSERT_NEAR(copied.at(x, y, c), input.at(x, y, c), 2e-3f);  // rgba16f copy
        }
        ASSERT_EQ(blurred.at(x, y, 3), input.at(x, y, 3));
      }
    }
  };

  first.run();
  second.run();
  const FloatImage first_out = first.read_back();
  check(first_out, gain.gain);

  // New uniform values between runs.
  gain.gain = glm::vec4(0.25f, 3.0f, 1.0f, 0.0f);
  second.set_uniform(0, to_bytes(gain));
  second.run();
  check(first_out, gain.gain);

  // Re-pointing the input: now the chain reads the atlas-independent normal G-buffer.
  second.set_image(1, gbuffer_->image(GBufferChannel::normal));
  second.run();
  check(normal_, gain.gain);
}

TEST_F(FullscreenPassTest, RejectsBadInputs) {
  const GpuImage atlas_gpu = GpuImage::texture(test::gpu(), make_atlas(), VK_FORMAT_R8G8B8A8_UNORM);
  FullscreenPassDesc desc = style_desc(atlas_gpu, VK_FORMAT_R32G32B32A32_SFLOAT);

  FullscreenPassDesc not_spirv = desc;
  not_spirv.fragment_spirv = {0x12345678, 0, 0, 0, 0};
  EXPECT_THROW(FullscreenPass(test::gpu(), not_spirv), Error);

  FullscreenPassDesc duplicate = desc;
  duplicate.bindings.push_back(UniformBinding{1, to_bytes(params_)});
  EXPECT_THROW(FullscreenPass(test::gpu(), duplicate), Error);

  FullscreenPass pass(test::gpu(), desc);
  EXPECT_THROW(pass.set_uniform(0, std::vector<std::byte>(8)), Error);  // wrong size
  EXPECT_THROW(pass.set_uniform(1, to_bytes(params_)), Error);          // an image binding
  EXPECT_THROW(pass.set_image(7, atlas_gpu), Error);                    // no such binding
  EXPECT_THROW(pass.output(1), Error);

  // Sampling an image that holds nothing yet is refused instead of reading garbage.
  const GpuImage blank = GpuImage::render_target(test::gpu(), {kSize, kSize}, VK_FORMAT_R32G32B32A32_SFLOAT);
  pass.set_image(2, blank);
  try {
    pass.run();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("binding 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stylrun
