#pragma once
// Turning rendered floats into the files stylrun writes: background compositing, contact
// sheets, and false-colour PNGs of G-buffer channels and debug values.
#include <array>
#include <optional>
#include <vector>

#include "stylrun/float_image.h"

namespace stylrun::cli {

// Straight RGBA over an opaque colour (alpha becomes 1); unchanged without one.
FloatImage over_background(const FloatImage& rgba, const std::optional<std::array<float, 3>>& background);
// Frames side by side in a grid (ceil(sqrt(count)) columns), each scaled down (box filter) to at
// most `cell` pixels a side. Filled frame by frame, so that a turntable keeps no frame: only the
// sheet.
class ContactSheet {
 public:
  ContactSheet(size_t count, uint32_t width, uint32_t height, uint32_t channels, uint32_t cell);
  void add(size_t index, const FloatImage& frame);  // frames of the size given above
  const FloatImage& image() const { return sheet_; }

 private:
  uint32_t cols_ = 1, step_ = 1, tw_ = 0, th_ = 0;
  FloatImage sheet_;
};
// One channel of an image remapped from [lo, hi] to [0, 1] as grey (for depth and friends).
FloatImage normalized_grey(const FloatImage& image, uint32_t channel, const FloatImage* coverage);
// Signed vectors in [-1, 1] as colours 0.5 + 0.5 v; alpha = coverage.
FloatImage signed_rgb(const FloatImage& image);
// A distance flood's image (each texel a seed pixel's (x, y, 1), or 0; half resolution when
// smaller than width x height) as the distance each pixel of width x height reads from it, in
// pixels at 1080 lines (stylc::seed_distance), as grey; alpha 0 where it holds no seed within
// `reach` (quality.distance_max, resolved).
FloatImage flood_distances(const FloatImage& flood, uint32_t width, uint32_t height, double reach);

}  // namespace stylrun::cli
