#pragma once
// What the fitted stack leaves over: a painted region it does not reproduce, larger than stray
// edge pixels, is something no candidate behavior can express (a cast shadow, a painted detail).
#include <vector>

#include "stylfit/fit.h"

namespace stylfit {

// Fills result.noise, result.threshold and result.flags from result.samples[i].fitted.
void find_flags(const std::vector<Sample>& samples, FitResult& result);

}  // namespace stylfit
