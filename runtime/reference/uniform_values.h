#pragma once
// The values of a style's uniform block for one view, and their std140 bytes. The GPU upload and
// the CPU reference both start from one UniformValues, so they see the same numbers.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "stylc/params.h"
#include "stylc/resources.h"

namespace stylrun {

struct UniformValues {
  std::vector<std::array<float, 4>> lights;  // per Style::lights index: view-space direction, intensity
  std::array<float, 4> view{0, 0, 0, 0};     // docs/manifest.md: (tan(fov/2) * aspect, tan(fov/2), ortho, 0)
  std::array<float, 4> viewport{0, 0, 0, 0};  // forward styles only: the image's width, height
  std::array<float, 4> object{0, 0, 0, 1};    // the bounding sphere: centre, 1 / radius
  // Per Style::lights index: its shadow_matrix, column-major (stylc/shadow.h); zero where unused.
  std::vector<std::array<float, 16>> shadow_matrices;
  std::array<float, stylc::kParamCount> params = table_defaults();  // by stylc::kParamTable index

  // The value of the param of that name; std::invalid_argument naming it for a name the table
  // does not have, so a packer never gives a param another one's value.
  float& param(std::string_view name) { return params[param_slot(name)]; }
  float param(std::string_view name) const { return params[param_slot(name)]; }

 private:
  static size_t param_slot(std::string_view name);
  static std::array<float, stylc::kParamCount> table_defaults() {
    std::array<float, stylc::kParamCount> p{};
    for (size_t i = 0; i < p.size(); ++i) p[i] = static_cast<float>(stylc::kParamTable[i].default_value);
    return p;
  }
};

// Defaults from the style, with light directions taken to view space by `world_to_view`
// (a row-major 3x3 rotation), and the view vector of a perspective camera.
UniformValues default_uniforms(const stylc::Style& style, const std::array<float, 9>& world_to_view,
                               float tan_half_fov_y, float aspect);

// The block's bytes in std140, as the manifest lays it out. Empty when the style has no block;
// std::invalid_argument naming the param for a param member the table does not know.
std::vector<uint8_t> pack_uniforms(const stylc::ResourcePlan& plan, const UniformValues& values);

}  // namespace stylrun
