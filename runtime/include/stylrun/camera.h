#pragma once
// The orbit camera and its matrices.
//
// Conventions (docs/manifest.md): world and view space are right-handed with +Y up; the camera
// looks down -Z in view space. The projection maps view depth to Vulkan's 0..1 (near..far) and
// flips Y, so +Y in view space is towards image row 0, the top row. With that flip a triangle
// that is counter-clockwise in view space is also counter-clockwise in the image, so the
// G-buffer pass keeps VK_FRONT_FACE_COUNTER_CLOCKWISE.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "stylrun/mesh.h"

namespace stylrun {

struct OrbitParams {
  float azimuth_deg = 0.0f;    // about +Y, from +Z towards +X
  float elevation_deg = 0.0f;  // above the XZ plane; +-90 looks straight down/up
  // Eye-to-target distance; when absent the bounding sphere is framed (see framing_margin).
  std::optional<float> distance;
  float fov_y_deg = 30.0f;
  // Auto-framing leaves this much room: the sphere of radius margin * r just fits the narrower
  // field of view, so silhouettes do not touch the image border (edge detectors would see a
  // clipped outline there).
  float framing_margin = 1.1f;
};

struct Camera {
  glm::mat4 view{1.0f};        // world -> view
  glm::mat4 projection{1.0f};  // view -> Vulkan clip space (Y flipped, depth 0..1)
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f};
  float distance = 0.0f;  // |eye - target|
  float fov_y = 0.0f;     // radians
  float aspect = 1.0f;    // width / height
  float near_plane = 0.0f;
  float far_plane = 0.0f;

  // The manifest's `view` uniform: (tan(fov_y/2) * aspect, tan(fov_y/2), 0, 0).
  glm::vec4 view_uniform() const;
  // A non-zero world-space direction (e.g. towards a light) in view space, normalised.
  glm::vec3 to_view_direction(const glm::vec3& world_direction) const;
};

// Looks at `bounds.center` from the given azimuth and elevation. Near and far enclose the
// bounding sphere with room to spare; they only order the depth test, since the G-buffer's
// depth is linear view depth computed in the shader, not the depth buffer's value.
// Throws stylrun::Error on a non-positive aspect, distance or field of view.
Camera orbit_camera(const OrbitParams& params, const BoundingSphere& bounds, float aspect);

// A pixel rectangle of a width x height image that contains every pixel the sphere can cover
// (conservative: the projection of the sphere's view-aligned bounding box), for the scissor of
// a style pass. The whole image when the sphere reaches behind the near plane.
VkRect2D screen_bounds(const Camera& camera, const BoundingSphere& sphere, uint32_t width, uint32_t height);

}  // namespace stylrun
