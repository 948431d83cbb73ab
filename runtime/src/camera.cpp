#include "stylrun/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "stylrun/error.h"

namespace stylrun {

glm::vec4 Camera::view_uniform() const {
  const float t = std::tan(fov_y * 0.5f);
  return {t * aspect, t, 0.0f, 0.0f};
}

glm::vec3 Camera::to_view_direction(const glm::vec3& world_direction) const {
  return glm::normalize(glm::mat3(view) * world_direction);
}

Camera orbit_camera(const OrbitParams& params, const BoundingSphere& bounds, float aspect) {
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) throw Error("camera aspect ratio must be positive");
  if (!(params.fov_y_deg > 0.0f && params.fov_y_deg < 180.0f)) {
    throw Error("camera field of view must lie strictly between 0 and 180 degrees");
  }
  if (params.distance && !(*params.distance > 0.0f && std::isfinite(*params.distance))) {
    throw Error("camera distance must be positive");
  }
  // Float precision bounds what can be framed: beyond these, view-space positions, depths and
  // their differences (curvature, thickness) lose their digits, and a squared length overflows.
  constexpr float kMinRadius = 1e-9f, kMaxExtent = 1e12f;
  const float center = glm::length(bounds.center);
  if (!(bounds.radius <= kMaxExtent) || !(center <= kMaxExtent) || (params.distance && *params.distance > kMaxExtent)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "bounding sphere radius %g, centre %g units from the origin, camera distance %g",
                  bounds.radius, center, params.distance ? *params.distance : 0.0f);
    throw Error(std::string("the scene is too large to render in float precision: ") + buf +
                " (each at most 1e12); scale the mesh down");
  }
  if (bounds.radius < kMinRadius || bounds.radius < 1e-7f * center) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "bounding sphere radius %g, %g units from the origin", bounds.radius, center);
    throw Error(std::string("the mesh is too small to render in float precision: ") + buf +
                " (the radius must be at least 1e-9, and 1e-7 of its distance from the origin: a float has 24 bits); scale it up");
  }
  Camera cam;
  cam.aspect = aspect;
  cam.fov_y = glm::radians(params.fov_y_deg);
  cam.target = bounds.center;
  // A point-like mesh still needs a finite, positive framing radius.
  const float radius = std::max(bounds.radius, 1e-6f);

  if (params.distance) {
    cam.distance = *params.distance;
  } else {
    // The sphere fits when its angular radius equals the smaller half field of view.
    const float half_y = cam.fov_y * 0.5f;
    const float half_x = std::atan(std::tan(half_y) * aspect);
    cam.distance = params.framing_margin * radius / std::sin(std::min(half_x, half_y));
  }

  const float az = glm::radians(params.azimuth_deg), el = glm::radians(params.elevation_deg);
  const glm::vec3 toward_eye(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  // d(toward_eye)/d(elevation): always orthogonal to the view direction and never zero, so
  // looking straight down or up still has a well-defined "up" (continuous in elevation).
  const glm::vec3 up(-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az));
  cam.eye = cam.target + cam.distance * toward_eye;
  cam.view = glm::lookAtRH(cam.eye, cam.target, up);

  // Near sits halfway to the sphere (never at or behind the eye, even from inside it); far
  // lies beyond the sphere's back.
  cam.near_plane = std::max(0.5f * (cam.distance - radius), 1e-3f * radius);
  cam.far_plane = cam.distance + 2.0f * radius;
  cam.projection = glm::perspectiveRH_ZO(cam.fov_y, aspect, cam.near_plane, cam.far_plane);
  cam.projection[1][1] *= -1.0f;  // Vulkan's framebuffer Y points down; view +Y must be up
  return cam;
}

VkRect2D screen_bounds(const Camera& camera, const BoundingSphere& sphere, uint32_t width, uint32_t height) {
  const VkRect2D whole{{0, 0}, {width, height}};
  const glm::vec3 center = glm::vec3(camera.view * glm::vec4(sphere.center, 1.0f));
  const float r = sphere.radius;
  if (-(center.z + r) <= camera.near_plane) return whole;
  glm::vec2 lo(1.0f), hi(-1.0f);  // NDC bounds, y down as in the image
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = center + r * glm::vec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    const glm::vec4 clip = camera.projection * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  // NDC -> pixels; floor/ceil plus one pixel of slack so rasterisation rounding cannot clip.
  const auto to_pixel = [](float ndc, uint32_t size) { return (ndc + 1.0f) * 0.5f * static_cast<float>(size); };
  const auto x0 = static_cast<int64_t>(std::floor(to_pixel(lo.x, width))) - 1;
  const auto y0 = static_cast<int64_t>(std::floor(to_pixel(lo.y, height))) - 1;
  const auto x1 = static_cast<int64_t>(std::ceil(to_pixel(hi.x, width))) + 1;
  const auto y1 = static_cast<int64_t>(std::ceil(to_pixel(hi.y, height))) + 1;
  const int64_t cx0 = std::clamp<int64_t>(x0, 0, width), cy0 = std::clamp<int64_t>(y0, 0, height);
  const int64_t cx1 = std::clamp<int64_t>(x1, cx0, width), cy1 = std::clamp<int64_t>(y1, cy0, height);
  return {{static_cast<int32_t>(cx0), static_cast<int32_t>(cy0)},
          {static_cast<uint32_t>(cx1 - cx0), static_cast<uint32_t>(cy1 - cy0)}};
}

}  // namespace stylrun
