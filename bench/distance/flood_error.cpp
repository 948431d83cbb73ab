#include "flood_error.h"

#include <algorithm>
#include <cmath>

namespace bench {

stylc::FloodImage flood_from(const stylrun::FloatImage& image, int stride) {
  stylc::FloodImage f;
  f.width = static_cast<int>(image.width);
  f.height = static_cast<int>(image.height);
  f.stride = stride;
  f.x.assign(static_cast<size_t>(f.width) * f.height, -1);
  f.y = f.x;
  for (size_t i = 0; i < f.x.size(); ++i) {
    const float* t = &image.pixels[i * image.channels];
    if (!(t[2] > 0.5f)) continue;
    f.x[i] = static_cast<int32_t>(t[0]);
    f.y[i] = static_cast<int32_t>(t[1]);
  }
  return f;
}

std::vector<uint8_t> seed_mask(const stylrun::FloatImage& seeds, int width, int height) {
  std::vector<uint8_t> mask(static_cast<size_t>(width) * height, 0);
  for (size_t i = 0; i < static_cast<size_t>(seeds.width) * seeds.height; ++i) {
    const float* t = &seeds.pixels[i * seeds.channels];
    if (!(t[2] > 0.5f)) continue;
    const int x = static_cast<int>(t[0]), y = static_cast<int>(t[1]);
    if (x >= 0 && y >= 0 && x < width && y < height) mask[static_cast<size_t>(y) * width + x] = 1;
  }
  return mask;
}

FloodError flood_error(const stylc::FloodImage& flood, const std::vector<independent::NearestSite>& exact,
                       const std::vector<uint8_t>& counted, double reach_px) {
  FloodError e;
  const int width = flood.width * flood.stride;
  double sum = 0;
  size_t off = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    if (!counted[i] || !exact[i].found() || exact[i].distance > reach_px) continue;
    const int x = static_cast<int>(i % static_cast<size_t>(width)), y = static_cast<int>(i / static_cast<size_t>(width));
    const size_t t = static_cast<size_t>(y / flood.stride) * flood.width + x / flood.stride;
    // A pixel the flood found no seed for is off by the whole reach.
    const double d = flood.x[t] >= 0 ? std::hypot(flood.x[t] - x, flood.y[t] - y) : reach_px;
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
