#pragma once
// Hard cases of the distance passes (issue #27 item 4), shared by the reference's own test and
// the GPU's: G-buffers with no object, an object filling the frame, a one-pixel object,
// contours on the image border, odd sizes, NaN and infinite depths, two objects touching.
#include <string>
#include <vector>

#include "gbuffer_images.h"

namespace stylrun {

struct NamedGBuffer {
  std::string name;
  GBufferImages g;  // normal and depth
};
std::vector<NamedGBuffer> distance_hard_gbuffers();

// A style reading every distance parametrization: contour, sculpt, and outside in two layers
// extending by different widths, with a reach that covers these small images.
extern const char* const kDistanceStyle;
// The same with quality.distance_resolution: half.
std::string distance_style_half();

}  // namespace stylrun
