#include "flood_error.h"

#include <algorithm>
#include <cmath>

namespace bench {

stylc::FloodImage flood_from(const stylrun::FloatImage& image, int stride) {
  return stylc::flood_from_texels(image.pixels.data(), static_cast<int>(image.width), static_cast<int>(image.height),
                                  static_cast<int>(image.channels), stride);
}

std::vector<uint8_t> seed_mask(const stylrun::FloatImage& seeds, int width, int height) {
  std::vector<uint8_t> mask(static_cast<size_t>(width) * height, 0);
  const int stride = static_cast<int>(seeds.width) < width || static_cast<int>(seeds.height) < height ? 2 : 1;
  const stylc::FloodImage f = flood_from(seeds, stride);
  auto mark = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < width && y < height) mask[static_cast<size_t>(y) * width + x] = 1;
  };
  for (size_t t = 0; t < f.x.size(); ++t) {
    mark(f.x[t], f.y[t]);
    if (stride == 2) mark(f.x2[t], f.y2[t]);
  }
  return mask;
}

FloodError flood_error(const stylc::FloodImage& flood, int width, const std::vector<independent::NearestSite>& exact,
                       const std::vector<uint8_t>& counted, double reach_px) {
  FloodError e;
  double sum = 0;
  size_t off = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    if (!counted[i] || !exact[i].found() || exact[i].distance > reach_px) continue;
    const int x = static_cast<int>(i % static_cast<size_t>(width)), y = static_cast<int>(i / static_cast<size_t>(width));
    // The seed the style pass reads for the pixel; one the flood found none for is off by the
    // whole reach.
    int sx, sy;
    const double d = stylc::flood_seed(flood, x, y, sx, sy) ? std::hypot(sx - x, sy - y) : reach_px;
    const double err = std::abs(d - exact[i].distance);
    ++e.pixels;
    sum += err;
    e.max = std::max(e.max, err);
    off += err > 0.5;
  }
  if (e.pixels) {
    e.mean = sum / static_cast<double>(e.pixels);
    e.share_off = static_cast<double>(off) / static_cast<double>(e.pixels);
  }
  return e;
}

}  // namespace bench
