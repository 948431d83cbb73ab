#pragma once
// How far one variant's image is from another's (the fused one): the largest channel
// difference and how many pixels differ by more than a tolerance.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stylrun/float_image.h"

namespace stylbench {

struct ImageDiff {
  double max_abs = 0;
  size_t pixels_over = 0;  // pixels with some channel off by more than the tolerance
  size_t pixels = 0;
};

inline ImageDiff image_diff(const stylrun::FloatImage& a, const stylrun::FloatImage& b, double tolerance) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) throw std::runtime_error("image sizes differ");
  ImageDiff d;
  d.pixels = size_t{a.width} * a.height;
  for (size_t p = 0; p < d.pixels; ++p) {
    double worst = 0;
    for (uint32_t c = 0; c < a.channels; ++c) {
      const double x = a.pixels[p * a.channels + c], y = b.pixels[p * a.channels + c];
      worst = std::max(worst, std::isfinite(x) && std::isfinite(y) ? std::abs(x - y) : INFINITY);
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > tolerance) ++d.pixels_over;
  }
  return d;
}

}  // namespace stylbench
