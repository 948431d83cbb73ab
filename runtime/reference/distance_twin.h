#pragma once
// The distance passes' twin for the CPU reference: the floods the GPU's seed and jump passes
// leave (stylc/distance.h runs them), drawn only inside the region the renderer draws them in,
// and what the style pass reads from them at a pixel (templates/nodes.glsl's input_contour,
// input_centre and input_extend).
#include "gbuffer_images.h"
#include "stylc/compiler.h"
#include "stylc/distance.h"

namespace stylrun {

// A rectangle of full-resolution pixels (the renderer's scissor); width < 0: the whole image.
struct ScreenRect {
  int x = 0, y = 0, width = -1, height = -1;
};

// Full-size flood images, without a seed outside the region, as the GPU's images hold them
// (each pass clears its whole image and draws inside the scissor only).
struct DistanceFloods {
  bool contour = false, centre = false;  // which floods the module has
  stylc::FloodImage contour_flood, centre_flood;
  double reach = 0;          // quality.distance_max, resolved: farther seeds read as none
  double widest_extend = 0;  // the widest extend of the module's layers, 0: none extends
};

DistanceFloods compute_distance_floods(const stylc::CompileResult& c, const GBufferImages& g, const ScreenRect& region);

// What the style pass makes of pixel (x, y): where it reads the G-buffer (x, y itself, or its
// nearest contour pixel beyond the silhouette), and the distances its nodes read.
struct DistanceSite {
  int x = 0, y = 0;
  float contour_d = stylc::kFar, centre_d = stylc::kFar;
  float outside_d = 0;  // > 0: drawn beyond the silhouette, within the widest extend
};
DistanceSite distance_site(const DistanceFloods& f, const GBufferImages& g, int x, int y);

// Whether pixel (x, y) is inside `r`: the renderer draws no pass outside it.
bool in_region(const ScreenRect& r, int x, int y);

}  // namespace stylrun
