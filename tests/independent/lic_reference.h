#pragma once
// Line integral convolution from its definition in docs/noise.md ("Line integral convolution"):
// the direction at the pixel from the guide's differences (or the projected tangent), the
// straight streamline p + d t, t = k L / S, bilinear samples of the on-surface texels only, each
// side's weight carried and faded as the line leaves the surface, Hann weights by cos itself.
// Written from the text in double, as a loop over the samples; not from lic.glsl.
#include <vector>

#include "gbuffer_reference.h"

namespace independent {

struct LicDef {
  bool tangent = false;   // field: tangent (else the guide's gradient)
  bool rotate90 = false;
  double length = 8;      // half length in pixels at 1080 lines
  int steps = 8;          // samples each way, after quality.lic_steps_scale
};

// The smeared noise at covered pixel (x, y). `noise` and `guide` hold one value per pixel (row
// 0 at the top), 0 where not covered; `guide` is unused for a tangent field.
double lic_at(const LicDef& lic, const std::vector<double>& noise, const std::vector<double>& guide,
              const GBufferImages& g, int x, int y);

}  // namespace independent
