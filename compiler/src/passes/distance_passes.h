#pragma once
// The distances to the contours as a screen pass kind (passes/screen_pass_kind.h): a seed pass
// and a jump flood for the nearest contour pixel, and for sculpt the same for the centre lines
// (docs/style-format.md, "Distance to contours"; stylc/distance.h is their CPU twin).
#include "passes/screen_pass_kind.h"

namespace stylc {

ScreenPassKind distance_pass_kind();

}  // namespace stylc
