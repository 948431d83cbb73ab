#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/gbuffer.h"
#include "test_support.h"

namespace stylrun {
namespace {

constexpr uint32_t kSize = 64;
constexpr float kDistance = 4.0f;

// The manifest's view-space reconstruction of pixel (x, y) at linear depth d.
glm::vec3 view_position(const Camera& cam, uint32_t x, uint32_t y, float d) {
  const glm::vec4 view = cam.view_uniform();
  const float ndc_x = (x + 0.5f) / kSize * 2.0f - 1.0f;
  const float ndc_y = 1.0f - (y + 0.5f) / kSize * 2.0f;
  return {ndc_x * view.x * d, ndc_y * view.y * d, -d};
}

// Exact depth where the ray through pixel (x, y) meets the unit sphere at the origin.
float sphere_hit_depth(const Camera& cam, uint32_t x, uint32_t y) {
  const glm::vec3 dir = view_position(cam, x, y, 1.0f);  // depth-1 point: ray direction scaled
  const glm::vec3 center(0.0f, 0.0f, -kDistance);
  // |t*dir - c|^2 = 1, the nearer root; depth = t since dir.z = -1.
  const float a = glm::dot(dir, dir), b = -2.0f * glm::dot(dir, center), c = glm::dot(center, center) - 1.0f;
  return (-b - std::sqrt(b * b - 4.0f * a * c)) / (2.0f * a);
}

class GBufferTest : public test::GpuTest {
 protected:
  static const GpuMesh& sphere() {
    static const GpuMesh mesh(test::gpu(), make_builtin("sphere"));
    return mesh;
  }
  static Camera camera(float azimuth = 0.0f, float elevation = 0.0f) {
    OrbitParams params;
    params.azimuth_deg = azimuth;
    params.elevation_deg = elevation;
    params.distance = kDistance;
    return orbit_camera(params, {glm::vec3(0.0f), 1.0f}, 1.0f);
  }
};

TEST_F(GBufferTest, SphereNormalDepthPositionTangent) {
  GBuffer gbuffer(test::gpu(), GBufferChannels::all(), {kSize, kSize});
  const Camera cam = camera();
  const std::optional<double> ms = gbuffer.render(sphere(), cam);
  ASSERT_TRUE(ms.has_value());
  EXPECT_GE(*ms, 0.0);

  const FloatImage normal = gbuffer.read_back(GBufferChannel::normal);
  const FloatImage depth = gbuffer.read_back(GBufferChannel::depth);
  const FloatImage position = gbuffer.read_back(GBufferChannel::position);
  const FloatImage tangent = gbuffer.read_back(GBufferChannel::tangent);
  ASSERT_EQ(normal.channels, 4u);
  ASSERT_EQ(depth.channels, 1u);

  // Centre: facing the camera, one sphere radius in front of the centre.
  const uint32_t c = kSize / 2;
  EXPECT_NEAR(normal.at(c, c, 0), 0.0f, 0.03f);
  EXPECT_NEAR(normal.at(c, c, 1), 0.0f, 0.03f);
  EXPECT_NEAR(normal.at(c, c, 2), 1.0f, 1e-3f);
  EXPECT_EQ(normal.at(c, c, 3), 1.0f);
  // "Within a pixel's worth": a pixel spans ~0.01 in x at this distance; the ray-exact value
  // is far tighter (tessellation only).
  EXPECT_NEAR(depth.at(c, c), kDistance - 1.0f, 0.01f);
  EXPECT_NEAR(depth.at(c, c), sphere_hit_depth(cam, c, c), 1e-3f);

  // Corners: background, all zero.
  for (uint32_t y : {0u, kSize - 1}) {
    for (uint32_t x : {0u, kSize - 1}) {
      for (uint32_t ch = 0; ch < 4; ++ch) {
        EXPECT_EQ(normal.at(x, y, ch), 0.0f);
        EXPECT_EQ(position.at(x, y, ch), 0.0f);
        EXPECT_EQ(tangent.at(x, y, ch), 0.0f);
      }
      EXPECT_EQ(depth.at(x, y), 0.0f);
    }
  }

  // Up is up: the row above the centre sees the northern hemisphere, in view and model space.
  EXPECT_GT(normal.at(c, c / 2, 1), 0.3f);
  EXPECT_GT(position.at(c, c / 2, 1), 0.3f);
  EXPECT_GT(normal.at(c + c / 2, c, 0), 0.3f);  // and right is +X

  size_t covered = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const float a = normal.at(x, y, 3);
      ASSERT_TRUE(a == 0.0f || a == 1.0f);
      EXPECT_EQ(position.at(x, y, 3), a);
      EXPECT_EQ(tangent.at(x, y, 3), a);
      if (a == 0.0f) continue;
      ++covered;
      const glm::vec3 n(normal.at(x, y, 0), normal.at(x, y, 1), normal.at(x, y, 2));
      const glm::vec3 t(tangent.at(x, y, 0), tangent.at(x, y, 1), tangent.at(x, y, 2));
      const glm::vec3 p(position.at(x, y, 0), position.at(x, y, 1), position.at(x, y, 2));
      EXPECT_NEAR(glm::length(n), 1.0f, 2e-3f);  // renormalised; rgba16f keeps ~3 digits
      EXPECT_NEAR(glm::length(t), 1.0f, 2e-3f);
      EXPECT_NEAR(glm::dot(n, t), 0.0f, 0.02f);
      EXPECT_NEAR(glm::length(p), 1.0f, 2e-3f);
      // The normal agrees with the surface point reconstructed from depth as the manifest says.
      const glm::vec3 v = view_position(cam, x, y, depth.at(x, y));
      const glm::vec3 expected = glm::normalize(v - glm::vec3(0.0f, 0.0f, -kDistance));
      EXPECT_GT(glm::dot(n, expected), 0.998f) << "pixel " << x << "," << y;
      // ... and so does the model-space position (camera at azimuth 0: view = world - eye).
      EXPECT_NEAR(glm::distance(p, v - glm::vec3(0.0f, 0.0f, -kDistance)), 0.0f, 0.01f);
    }
  }
  // The sphere's angular radius asin(1/4) against a half field of view of 15 degrees.
  const float expected_fraction = std::pow(std::tan(std::asin(0.25f)) / std::tan(glm::radians(15.0f)), 2.0f) *
                                  std::numbers::pi_v<float> / 4.0f;
  EXPECT_NEAR(static_cast<float>(covered) / (kSize * kSize), expected_fraction, 0.01f);
}

TEST_F(GBufferTest, BackDepthIsTheFarSide) {
  GBuffer gbuffer(test::gpu(), {GBufferChannel::depth, GBufferChannel::back_depth}, {kSize, kSize});
  EXPECT_EQ(gbuffer.color_attachment_count(), 2u);
  EXPECT_EQ(gbuffer.depth_buffer_count(), 2u);
  gbuffer.render(sphere(), camera());
  const FloatImage front = gbuffer.read_back(GBufferChannel::depth);
  const FloatImage back = gbuffer.read_back(GBufferChannel::back_depth);
  const uint32_t c = kSize / 2;
  EXPECT_NEAR(back.at(c, c) - front.at(c, c), 2.0f, 0.01f);
  EXPECT_NEAR(back.at(c, c), kDistance + 1.0f, 0.01f);
  EXPECT_EQ(back.at(0, 0), 0.0f);
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) EXPECT_EQ(back.at(x, y) > 0.0f, front.at(x, y) > 0.0f) << x << "," << y;
}

TEST_F(GBufferTest, BackDepthAloneNeedsNoFrontPass) {
  GBuffer gbuffer(test::gpu(), {GBufferChannel::back_depth}, {kSize, kSize});
  EXPECT_EQ(gbuffer.color_attachment_count(), 1u);
  EXPECT_EQ(gbuffer.depth_buffer_count(), 1u);
  gbuffer.render(sphere(), camera());
  EXPECT_NEAR(gbuffer.read_back(GBufferChannel::back_depth).at(kSize / 2, kSize / 2), kDistance + 1.0f, 0.01f);
}

TEST_F(GBufferTest, OnlyTheRequestedChannelsAreCreated) {
  GBuffer normal_only(test::gpu(), {GBufferChannel::normal}, {kSize, kSize});
  EXPECT_EQ(normal_only.color_attachment_count(), 1u);
  EXPECT_EQ(normal_only.depth_buffer_count(), 1u);
  EXPECT_THROW(normal_only.image(GBufferChannel::depth), Error);
  normal_only.render(sphere(), camera());
  EXPECT_NEAR(normal_only.read_back(GBufferChannel::normal).at(kSize / 2, kSize / 2, 2), 1.0f, 1e-3f);

  GBuffer all(test::gpu(), GBufferChannels::all(), {kSize, kSize});
  EXPECT_EQ(all.color_attachment_count(), kGBufferChannelCount);
  EXPECT_EQ(all.depth_buffer_count(), 2u);

  // Every subset has a working variant, and each channel holds the same values whichever
  // other channels share its pass.
  const Camera cam = camera(30.0f, 20.0f);
  all.render(sphere(), cam);
  for (uint32_t bits = 1; bits < (1u << kGBufferChannelCount); ++bits) {
    GBufferChannels set;
    for (uint32_t i = 0; i < kGBufferChannelCount; ++i)
      if (bits & (1u << i)) set.insert(static_cast<GBufferChannel>(i));
    GBuffer subset(test::gpu(), set, {16, 16});
    ASSERT_EQ(subset.color_attachment_count(), set.size());
    // Compare at 16x16 against a matching full G-buffer.
    static GBuffer reference(test::gpu(), GBufferChannels::all(), {16, 16});
    reference.render(sphere(), cam);
    subset.render(sphere(), cam);
    for (GBufferChannel ch : set.list()) {
      EXPECT_EQ(subset.read_back(ch).pixels, reference.read_back(ch).pixels)
          << channel_name(ch) << " in subset " << bits;
    }
  }
}

TEST_F(GBufferTest, OrbitAzimuthTurnsTowardsPlusX) {
  GBuffer gbuffer(test::gpu(), {GBufferChannel::position}, {kSize, kSize});
  gbuffer.render(sphere(), camera(90.0f));
  const FloatImage p = gbuffer.read_back(GBufferChannel::position);
  const uint32_t c = kSize / 2;
  EXPECT_NEAR(p.at(c, c, 0), 1.0f, 0.01f);  // nearest point of the sphere seen from +X
  EXPECT_NEAR(p.at(c, c, 2), 0.0f, 0.05f);
  // Rendering again from above re-uses the same G-buffer (turntables).
  gbuffer.render(sphere(), camera(0.0f, 90.0f));
  EXPECT_NEAR(gbuffer.read_back(GBufferChannel::position).at(c, c, 1), 1.0f, 0.01f);
}

TEST_F(GBufferTest, ScreenBoundsContainEveryCoveredPixel) {
  GBuffer gbuffer(test::gpu(), {GBufferChannel::depth}, {kSize, kSize});
  OrbitParams params;
  params.azimuth_deg = 40.0f;
  params.distance = 9.0f;
  const BoundingSphere unit{glm::vec3(0.0f), 1.0f};
  const Camera cam = orbit_camera(params, unit, 1.0f);
  gbuffer.render(sphere(), cam);
  const FloatImage depth = gbuffer.read_back(GBufferChannel::depth);
  const VkRect2D rect = screen_bounds(cam, unit, kSize, kSize);
  EXPECT_LT(rect.extent.width, kSize * 3 / 4);
  EXPECT_LT(rect.extent.height, kSize * 3 / 4);
  size_t covered = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      if (depth.at(x, y) == 0.0f) continue;
      ++covered;
      EXPECT_GE(x, static_cast<uint32_t>(rect.offset.x));
      EXPECT_LT(x, rect.offset.x + rect.extent.width);
      EXPECT_GE(y, static_cast<uint32_t>(rect.offset.y));
      EXPECT_LT(y, rect.offset.y + rect.extent.height);
    }
  }
  EXPECT_GT(covered, 100u);
}

TEST_F(GBufferTest, PlaneFacesTheDefaultCamera) {
  const GpuMesh plane(test::gpu(), make_builtin("plane"));
  GBuffer gbuffer(test::gpu(), {GBufferChannel::normal, GBufferChannel::tangent}, {kSize, kSize});
  gbuffer.render(plane, camera());
  const FloatImage n = gbuffer.read_back(GBufferChannel::normal);
  const FloatImage t = gbuffer.read_back(GBufferChannel::tangent);
  const uint32_t c = kSize / 2;
  EXPECT_EQ(n.at(c, c, 2), 1.0f);
  EXPECT_EQ(t.at(c, c, 0), 1.0f);  // +u is screen right
  // Seen from behind, the plane is culled: nothing covers the image.
  gbuffer.render(plane, camera(180.0f));
  const FloatImage behind = gbuffer.read_back(GBufferChannel::normal);
  for (float v : behind.pixels) ASSERT_EQ(v, 0.0f);
}

TEST_F(GBufferTest, RejectsMismatchedAspectAndEmptyRequests) {
  GBuffer gbuffer(test::gpu(), {GBufferChannel::normal}, {kSize, kSize / 2});
  EXPECT_THROW(gbuffer.render(sphere(), camera()), Error);
  EXPECT_THROW(GBuffer(test::gpu(), GBufferChannels{}, {kSize, kSize}), Error);
}

TEST(GBufferChannels, ParsesManifestNames) {
  const GBufferChannels set = GBufferChannels::parse({"normal", "back_depth"});
  EXPECT_EQ(set.size(), 2u);
  EXPECT_TRUE(set.contains(GBufferChannel::normal));
  EXPECT_TRUE(set.contains(GBufferChannel::back_depth));
  EXPECT_FALSE(set.contains(GBufferChannel::depth));
  EXPECT_EQ(channel_format(GBufferChannel::position), VK_FORMAT_R32G32B32A32_SFLOAT);
  EXPECT_STREQ(channel_name(GBufferChannel::back_depth), "back_depth");
  try {
    GBufferChannels::parse({"normals"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"normals\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stylrun
