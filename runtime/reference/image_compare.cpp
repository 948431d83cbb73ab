#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stylrun {

std::string ErrorStats::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "max %.6f (%.2f/255) mean %.6f psnr %.1f dB, non-finite %zu, over tolerance %zu, step %zu, covered %zu",
                max_abs, max_abs * 255, mean_abs, psnr, non_finite, over_tolerance, step_pixels, covered);
  std::string out = buf;
  // Where to look first: the pixel (x right, y down) of the largest error.
  if (max_abs > 0) out += ", worst at " + std::to_string(worst_x) + "," + std::to_string(worst_y);
  return out;
}

ErrorStats compare_images(const std::vector<float>& gpu, const std::vector<const std::vector<double>*>& refs,
                          int channels, const GBufferImages& g, double tolerance, const std::vector<uint8_t>* drawn) {
  const bool masked = drawn && !drawn->empty();
  ErrorStats s;
  double sum = 0, sum_sq = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t p = g.pixel(x, y);
      bool finite = true;
      for (int c = 0; c < channels; ++c) finite = finite && std::isfinite(gpu[p * channels + c]);
      if (!finite) {
        ++s.non_finite;
        continue;
      }
      if (masked ? !(*drawn)[p] : !g.covered(x, y)) continue;
      ++s.covered;
      // The plain reference decides, unless the GPU value misses it but lies within the range
      // the references span: the colours a parameter within +-map_bias would give, which is
      // how far GPU arithmetic may move a parameter across a hard step.
      double plain = 0, spanned = 0;
      std::vector<double> err(channels);
      for (int c = 0; c < channels; ++c) {
        const double v = gpu[p * channels + c];
        double lo = (*refs[0])[p * channels + c], hi = lo;
        for (const auto* r : refs) {
          lo = std::min(lo, (*r)[p * channels + c]);
          hi = std::max(hi, (*r)[p * channels + c]);
        }
        const double e0 = std::abs(v - (*refs[0])[p * channels + c]);
        plain = std::max(plain, e0);
        err[c] = e0;
        spanned = std::max({spanned, lo - v, v - hi});
      }
      const bool step = plain > tolerance && spanned <= tolerance;
      const double best = step ? spanned : plain;
      if (step) {
        ++s.step_pixels;
        for (int c = 0; c < channels; ++c) err[c] = std::min(err[c], spanned);
      }
      if (best > s.max_abs) {
        s.max_abs = best;
        s.worst_x = x;
        s.worst_y = y;
      }
      if (best > tolerance) ++s.over_tolerance;
      for (double e : err) {
        sum += e;
        sum_sq += e * e;
      }
    }
  }
  const double n = static_cast<double>(s.covered) * channels;
  s.mean_abs = n > 0 ? sum / n : 0;
  const double mse = n > 0 ? sum_sq / n : 0;
  s.psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  if (s.non_finite) s.max_abs = std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace stylrun
