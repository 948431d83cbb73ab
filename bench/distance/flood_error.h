#pragma once
// How far a flood's nearest seeds are from the exact ones (bench/distance): the GPU image read
// back, against independent::exact_nearest_sites of the same seeds.
#include <cstdint>
#include <vector>

#include "independent/distance_reference.h"
#include "stylc/distance.h"
#include "stylrun/float_image.h"

namespace bench {

// A flood image as the GPU wrote it (stylc::flood_from_texels), for the CPU kernel's functions;
// `stride` 2 for a half-resolution flood.
stylc::FloodImage flood_from(const stylrun::FloatImage& image, int stride);
// The seed pixels of a seed pass's image (full resolution, the seeds' own coordinates).
std::vector<uint8_t> seed_mask(const stylrun::FloatImage& seeds, int width, int height);

struct FloodError {
  size_t pixels = 0;      // counted: the exact distance within the reach (and `counted` set)
  double mean = 0, max = 0;  // |flood distance - exact distance|, in pixels of the image
  double share_off = 0;   // of the counted pixels, more than 0.5 pixels off
};

// The distance to the seed the style pass reads from the flood (stylc::flood_seed) at each
// counted pixel of an image `width` wide against the exact one; `reach_px` in pixels.
FloodError flood_error(const stylc::FloodImage& flood, int width, const std::vector<independent::NearestSite>& exact,
                       const std::vector<uint8_t>& counted, double reach_px);

}  // namespace bench
