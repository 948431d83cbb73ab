#pragma once
// GPU output against the CPU reference: max and mean absolute error, PSNR and non-finite pixels
// over the covered pixels, the numbers `stylrun --validate` prints and tests assert on.
#include <cstdint>
#include <string>
#include <vector>

#include "gbuffer_images.h"

namespace stylrun {

struct ErrorStats {
  double max_abs = 0;
  double mean_abs = 0;
  double psnr = 0;             // dB over covered pixels and channels; infinity when identical
  size_t covered = 0;
  size_t non_finite = 0;       // GPU values that are NaN or Inf
  size_t over_tolerance = 0;   // covered pixels whose worst channel exceeds the tolerance
  size_t step_pixels = 0;      // pixels that match only the reference evaluated at +-map_bias
  int worst_x = -1, worst_y = -1;

  bool passes(double tolerance) const { return non_finite == 0 && max_abs <= tolerance; }
  std::string summary() const;
};

// `gpu` has `channels` floats per pixel; each reference image has the same layout. A pixel's
// error is against the plain reference (the first); when that misses the tolerance, against the
// range all references span per channel (references evaluated with biased map lookups), and
// step_pixels counts those pixels. The pixels compared are the covered ones, or with `drawn`
// (ReferenceImage::drawn, when not empty) those it marks: a layer drawn beyond the silhouette
// counts there too.
ErrorStats compare_images(const std::vector<float>& gpu, const std::vector<const std::vector<double>*>& references,
                          int channels, const GBufferImages& coverage, double tolerance,
                          const std::vector<uint8_t>* drawn = nullptr);

}  // namespace stylrun
