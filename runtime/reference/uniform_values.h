#pragma once
// The values of a style's uniform block for one view, and their std140 bytes. The GPU upload and
// the CPU reference both start from one UniformValues, so they see the same numbers.
#include <array>
#include <cstdint>
#include <vector>

#include "stylc/resources.h"

namespace stylrun {

struct UniformValues {
  std::vector<std::array<float, 4>> lights;  // per Style::lights index: view-space direction, intensity
  std::array<float, 4> view{0, 0, 0, 0};     // docs/manifest.md: (tan(fov/2) * aspect, tan(fov/2), ortho, 0)
  std::array<float, 4> viewport{0, 0, 0, 0};  // forward styles only: the image's width, height
  std::array<float, 4> object{0, 0, 0, 1};    // the bounding sphere: centre, 1 / radius
  float curvature_scale = 1;
  float thickness_range = 1;
};

// Defaults from the style, with light directions taken to view space by `world_to_view`
// (a row-major 3x3 rotation), and the view vector of a perspective camera.
UniformValues default_uniforms(const stylc::Style& style, const std::array<float, 9>& world_to_view,
                               float tan_half_fov_y, float aspect);

// The block's bytes in std140, as the manifest lays it out. Empty when the style has no block.
std::vector<uint8_t> pack_uniforms(const stylc::ResourcePlan& plan, const UniformValues& values);

}  // namespace stylrun
