#pragma once
// The parametrizations that read more than the pixel's own normal and position, from their
// definitions in docs/style-format.md: curvature's kappa (the cross stencil over neighbouring
// normals) and the two depths of thickness.
#include "harness.h"

namespace independent {

// The G-buffer stylrun's --debug-views writes; an image the style does not need is empty.
struct GBufferImages {
  Image normal, depth, back_depth, position;
};

// kappa at (x, y) by the cross stencil with neighbours `width` pixels away, per image height.
double mean_curvature(const GBufferImages& g, int x, int y, int width);

}  // namespace independent
