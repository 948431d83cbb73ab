#pragma once
// The build-time compiled G-buffer shader variants (see runtime/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <span>

namespace stylrun {

struct GBufferShaders {
  std::span<const uint32_t> vertex;
  std::span<const uint32_t> fragment;
};

// `front_mask`: bits of GBufferChannel::normal..mean_curvature, non-zero. Throws otherwise.
GBufferShaders gbuffer_shaders(uint32_t front_mask);

}  // namespace stylrun
