#pragma once
// The baseline of case E: a MatCap (lit sphere), the colour as a function of the view-space
// normal's x and y, fitted by the same regularized least squares as stylfit's maps: bilinear on
// an N x N grid over [-1, 1]^2, a second-difference penalty along both axes, its weight chosen by
// cross-validation over the same folds (held-out samples or spatial blocks).
#include <array>
#include <cstdint>
#include <vector>

namespace benchfit {

struct MatcapPixel {
  float nx, ny;
  std::array<float, 3> rgb;
  uint8_t fold;
};

struct Matcap {
  int n = 0;
  std::vector<double> rgb;  // n * n * 3, row y, column x
  double lambda = 0;
  std::array<double, 3> at(double nx, double ny) const;
};

Matcap fit_matcap(const std::vector<MatcapPixel>& pixels, int folds, int n = 24);

}  // namespace benchfit
