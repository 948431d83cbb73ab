#include "images.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stylrun::cli {

FloatImage over_background(const FloatImage& in, const std::optional<std::array<float, 3>>& bg) {
  if (!bg) return in;
  FloatImage out = in;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const float a = std::clamp(in.at(x, y, 3), 0.0f, 1.0f);
      for (uint32_t c = 0; c < 3; ++c) out.at(x, y, c) = in.at(x, y, c) * a + (*bg)[c] * (1 - a);
      out.at(x, y, 3) = 1;
    }
  return out;
}

FloatImage contact_sheet(const std::vector<FloatImage>& frames, uint32_t cell) {
  if (frames.empty()) return {};
  const uint32_t cols = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(frames.size()))));
  const uint32_t rows = static_cast<uint32_t>((frames.size() + cols - 1) / cols);
  const FloatImage& f0 = frames[0];
  const uint32_t step = std::max<uint32_t>(1, (std::max(f0.width, f0.height) + cell - 1) / cell);
  const uint32_t tw = f0.width / step, th = f0.height / step;
  FloatImage sheet(cols * tw, rows * th, f0.channels, 0.0f);
  for (size_t i = 0; i < frames.size(); ++i) {
    const uint32_t ox = static_cast<uint32_t>(i % cols) * tw, oy = static_cast<uint32_t>(i / cols) * th;
    for (uint32_t y = 0; y < th; ++y)
      for (uint32_t x = 0; x < tw; ++x)
        for (uint32_t c = 0; c < f0.channels; ++c) {
          float sum = 0;
          for (uint32_t dy = 0; dy < step; ++dy)
            for (uint32_t dx = 0; dx < step; ++dx) sum += frames[i].at(x * step + dx, y * step + dy, c);
          sheet.at(ox + x, oy + y, c) = sum / static_cast<float>(step * step);
        }
  }
  return sheet;
}

FloatImage normalized_grey(const FloatImage& in, uint32_t channel, const FloatImage* coverage) {
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  auto covered = [&](uint32_t x, uint32_t y) { return !coverage || coverage->at(x, y, coverage->channels - 1) > 0.5f; };
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x)
      if (covered(x, y) && std::isfinite(in.at(x, y, channel))) {
        lo = std::min(lo, in.at(x, y, channel));
        hi = std::max(hi, in.at(x, y, channel));
      }
  FloatImage out(in.width, in.height, 2, 0.0f);
  const float range = hi > lo ? hi - lo : 1.0f;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      if (!covered(x, y)) continue;
      out.at(x, y, 0) = (in.at(x, y, channel) - lo) / range;
      out.at(x, y, 1) = 1;
    }
  return out;
}

FloatImage signed_rgb(const FloatImage& in) {
  FloatImage out(in.width, in.height, 4, 0.0f);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const float a = in.channels == 4 ? in.at(x, y, 3) : 1.0f;
      for (uint32_t c = 0; c < 3 && c < in.channels; ++c) out.at(x, y, c) = a > 0.5f ? 0.5f + 0.5f * in.at(x, y, c) : 0;
      out.at(x, y, 3) = a;
    }
  return out;
}

}  // namespace stylrun::cli
