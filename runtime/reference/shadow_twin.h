#pragma once
// shadow(L) in the CPU reference, on the GPU's shadow map (read back, as the G-buffer is): the
// rule of templates/lib/shadow.glsl stated again in double precision (docs/style-format.md,
// "Cast shadows"), and the interval the GPU's float arithmetic can make of it.
#include <array>

#include "gbuffer_images.h"
#include "stylc/style.h"

namespace stylrun {

struct ShadowValue {
  double value = 0;
  double lo = 0, hi = 0;  // over texel choices and comparisons within float rounding of their edges
};

// `n` and `l` unit, in view space; `position` model space; `m` the light's shadow_matrix.
ShadowValue shadow_value(const ShadowMapImage& map, const std::array<float, 16>& m, const float* position,
                         const std::array<double, 3>& n, const std::array<double, 3>& l, const stylc::Quality& q);

}  // namespace stylrun
