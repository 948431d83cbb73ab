#pragma once
// The parametrizations that read more than the pixel's own normal and position, from their
// definitions in docs/style-format.md: curvature's kappa (the cross stencil over neighbouring
// normals) and the two depths of thickness.
#include <cmath>

#include "harness.h"

namespace independent {

// The G-buffer stylrun's --debug-views writes; an image the style does not need is empty.
struct GBufferImages {
  Image normal, depth, back_depth, tangent;
  Image view_position;  // view_position.exr: the view vector's origin
  Image position;       // model space (gbuffer_position.exr): where solid noise is evaluated
  bool covered(int x, int y) const { return normal.at(x, y)[3] > 0.5f; }
  // Covered and on the surface of depth d: within 5 % of it (curvature's and LIC's test).
  bool same_surface(int x, int y, double d) const {
    return x >= 0 && y >= 0 && x < normal.width && y < normal.height && covered(x, y) &&
           std::abs(depth.at(x, y)[0] - d) <= 0.05 * d;
  }
};

// kappa at (x, y) by the cross stencil with neighbours `width` pixels away, per image height.
double mean_curvature(const GBufferImages& g, int x, int y, int width);

}  // namespace independent
