#include <cmath>

#include <gtest/gtest.h>

#include <glm/gtc/type_ptr.hpp>

#include "stylrun/camera.h"
#include "stylrun/error.h"

namespace stylrun {
namespace {

const BoundingSphere kUnit{glm::vec3(0.0f), 1.0f};

OrbitParams at(float azimuth, float elevation, std::optional<float> distance = 5.0f) {
  OrbitParams p;
  p.azimuth_deg = azimuth;
  p.elevation_deg = elevation;
  p.distance = distance;
  return p;
}

glm::vec3 ndc(const Camera& cam, const glm::vec3& world) {
  const glm::vec4 clip = cam.projection * cam.view * glm::vec4(world, 1.0f);
  return glm::vec3(clip) / clip.w;
}

TEST(Camera, AzimuthAndElevationPlaceTheEye) {
  EXPECT_LT(glm::distance(orbit_camera(at(0, 0), kUnit, 1).eye, glm::vec3(0, 0, 5)), 1e-5f);
  EXPECT_LT(glm::distance(orbit_camera(at(90, 0), kUnit, 1).eye, glm::vec3(5, 0, 0)), 1e-5f);
  EXPECT_LT(glm::distance(orbit_camera(at(0, 90), kUnit, 1).eye, glm::vec3(0, 5, 0)), 1e-5f);
  const BoundingSphere offset{glm::vec3(1, 2, 3), 0.5f};
  const Camera cam = orbit_camera(at(180, 0), offset, 1);
  EXPECT_LT(glm::distance(cam.eye, glm::vec3(1, 2, -2)), 1e-5f);
  EXPECT_LT(glm::distance(glm::vec3(cam.view * glm::vec4(offset.center, 1)), glm::vec3(0, 0, -5)), 1e-5f);
}

TEST(Camera, LookingStraightDownIsWellDefined) {
  const Camera cam = orbit_camera(at(0, 90), kUnit, 1);
  for (int i = 0; i < 16; ++i) ASSERT_TRUE(std::isfinite(glm::value_ptr(cam.view)[i]));
  // Seen from above at azimuth 0, world -Z (away from the default eye) is up in the image.
  EXPECT_LT(ndc(cam, glm::vec3(0, 0, -0.5f)).y, 0.0f);
}

TEST(Camera, ProjectionFlipsYAndMapsDepthToZeroOne) {
  const Camera cam = orbit_camera(at(0, 0), kUnit, 1);
  EXPECT_LT(ndc(cam, glm::vec3(0, 0.5f, 0)).y, 0.0f) << "world +Y must land towards row 0";
  EXPECT_GT(ndc(cam, glm::vec3(0.5f, 0, 0)).x, 0.0f);
  const glm::vec3 near_point = cam.eye + glm::vec3(0, 0, -cam.near_plane);
  const glm::vec3 far_point = cam.eye + glm::vec3(0, 0, -cam.far_plane);
  EXPECT_NEAR(ndc(cam, near_point).z, 0.0f, 1e-6f);
  EXPECT_NEAR(ndc(cam, far_point).z, 1.0f, 1e-5f);
  // The whole bounding sphere lies between near and far.
  EXPECT_LT(cam.near_plane, cam.distance - 1.0f);
  EXPECT_GT(cam.far_plane, cam.distance + 1.0f);
}

TEST(Camera, ViewUniformReconstructsViewPositionsAsTheManifestSays) {
  const uint32_t w = 200, h = 100;
  const Camera cam = orbit_camera(at(30, 20), kUnit, static_cast<float>(w) / h);
  const glm::vec4 view = cam.view_uniform();
  EXPECT_FLOAT_EQ(view.y, std::tan(glm::radians(15.0f)));
  EXPECT_FLOAT_EQ(view.x, view.y * 2.0f);
  EXPECT_EQ(view.z, 0.0f);
  EXPECT_EQ(view.w, 0.0f);
  const glm::vec3 world(0.3f, -0.4f, 0.2f);
  const glm::vec3 v = glm::vec3(cam.view * glm::vec4(world, 1.0f));
  const glm::vec3 n = ndc(cam, world);
  // Continuous pixel coordinates with row 0 at the top, then the manifest's formula.
  const float x = (n.x + 1.0f) * 0.5f * w - 0.5f, y = (n.y + 1.0f) * 0.5f * h - 0.5f;
  const float ndc_x = (x + 0.5f) / w * 2.0f - 1.0f, ndc_y = 1.0f - (y + 0.5f) / h * 2.0f;
  const float d = -v.z;
  EXPECT_LT(glm::distance(glm::vec3(ndc_x * view.x * d, ndc_y * view.y * d, -d), v), 1e-5f);
}

TEST(Camera, AutoFramingFitsTheBoundingSphere) {
  OrbitParams p = at(0, 0, std::nullopt);
  p.framing_margin = 1.0f;
  const Camera square = orbit_camera(p, kUnit, 1.0f);
  EXPECT_NEAR(square.distance, 1.0f / std::sin(glm::radians(15.0f)), 1e-4f);
  // Wide images are limited by the vertical field of view, tall ones by the horizontal.
  EXPECT_NEAR(orbit_camera(p, kUnit, 2.0f).distance, square.distance, 1e-4f);
  const Camera tall = orbit_camera(p, kUnit, 0.5f);
  EXPECT_NEAR(tall.distance, 1.0f / std::sin(std::atan(0.5f * std::tan(glm::radians(15.0f)))), 1e-3f);
  // The silhouette's tangent point lands exactly on the image edge.
  const float alpha = std::asin(1.0f / square.distance);
  const glm::vec3 tangent_point(0.0f, std::cos(alpha), std::sin(alpha));
  EXPECT_NEAR(ndc(square, tangent_point).y, -1.0f, 1e-4f);
  // The default margin leaves a border.
  EXPECT_NEAR(orbit_camera(at(0, 0, std::nullopt), kUnit, 1.0f).distance, 1.1f * square.distance, 1e-4f);
}

TEST(Camera, LightDirectionsGoToViewSpace) {
  const Camera cam = orbit_camera(at(90, 0), kUnit, 1);
  // From +X, world +X points back at the camera: view +Z.
  EXPECT_LT(glm::distance(cam.to_view_direction(glm::vec3(2, 0, 0)), glm::vec3(0, 0, 1)), 1e-5f);
}

TEST(Camera, ScreenBoundsAreConservativeAndClipped) {
  const Camera cam = orbit_camera(at(0, 0, 10.0f), kUnit, 1.0f);
  const VkRect2D rect = screen_bounds(cam, kUnit, 100, 100);
  // The silhouette spans tan(asin(0.1)) / tan(15 deg) of the half-width around the centre.
  const float half = 50.0f * std::tan(std::asin(0.1f)) / std::tan(glm::radians(15.0f));
  EXPECT_LE(rect.offset.x, 50.0f - half);
  EXPECT_GE(rect.offset.x + rect.extent.width, 50.0f + half);
  EXPECT_LT(rect.extent.width, 2.0f * half + 12.0f) << "conservative, but not wildly so";
  // A sphere reaching behind the near plane gets the whole image.
  const VkRect2D all = screen_bounds(orbit_camera(at(0, 0, 0.5f), kUnit, 1.0f), kUnit, 100, 80);
  EXPECT_EQ(all.offset.x, 0);
  EXPECT_EQ(all.extent.width, 100u);
  EXPECT_EQ(all.extent.height, 80u);
}

TEST(Camera, RejectsInvalidParameters) {
  EXPECT_THROW(orbit_camera(at(0, 0), kUnit, 0.0f), Error);
  EXPECT_THROW(orbit_camera(at(0, 0, -1.0f), kUnit, 1.0f), Error);
  OrbitParams p;
  p.fov_y_deg = 180.0f;
  EXPECT_THROW(orbit_camera(p, kUnit, 1.0f), Error);
}

}  // namespace
}  // namespace stylrun
