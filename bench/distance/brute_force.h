#pragma once
// The baseline the default's time is reported against (bench/distance): the jump passes of a flood
// replaced by one pass that searches every pixel within the radius for the nearest seed.
#include <string>

#include "stylrun/style_plan.h"

namespace bench {

// `plan` with the passes of flood `flood` ("contour" or "centre") replaced by one brute-force
// pass of `radius` pixels, named as the flood's last jump pass so the passes after it read it.
stylrun::StylePlan with_brute_force(stylrun::StylePlan plan, const std::string& flood, int radius);

}  // namespace bench
