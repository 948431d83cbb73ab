#include "images.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stylc/distance.h"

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

ContactSheet::ContactSheet(size_t count, uint32_t width, uint32_t height, uint32_t channels, uint32_t cell) {
  cols_ = std::max<uint32_t>(1, static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(count)))));
  const auto rows = static_cast<uint32_t>((count + cols_ - 1) / cols_);
  step_ = std::max<uint32_t>(1, (std::max(width, height) + cell - 1) / cell);
  tw_ = width / step_;
  th_ = height / step_;
  sheet_ = FloatImage(cols_ * tw_, rows * th_, channels, 0.0f);
}

void ContactSheet::add(size_t i, const FloatImage& frame) {
  const uint32_t ox = static_cast<uint32_t>(i % cols_) * tw_, oy = static_cast<uint32_t>(i / cols_) * th_;
  for (uint32_t y = 0; y < th_; ++y)
    for (uint32_t x = 0; x < tw_; ++x)
      for (uint32_t c = 0; c < sheet_.channels; ++c) {
        float sum = 0;
        for (uint32_t dy = 0; dy < step_; ++dy)
          for (uint32_t dx = 0; dx < step_; ++dx) sum += frame.at(x * step_ + dx, y * step_ + dy, c);
        sheet_.at(ox + x, oy + y, c) = sum / static_cast<float>(step_ * step_);
      }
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

FloatImage flood_distances(const FloatImage& flood, uint32_t width, uint32_t height, double reach) {
  const int stride = flood.width < width || flood.height < height ? 2 : 1;
  const stylc::FloodImage f = stylc::flood_from_texels(flood.pixels.data(), static_cast<int>(flood.width),
                                                       static_cast<int>(flood.height), static_cast<int>(flood.channels), stride);
  FloatImage out(width, height, 4, 0.0f);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const int px = static_cast<int>(x), py = static_cast<int>(y);
      const float d = stylc::seed_distance(f, px, py, static_cast<int>(height), reach);
      if (d == stylc::kFar) continue;
      for (uint32_t c = 0; c < 3; ++c) out.at(x, y, c) = d;
      out.at(x, y, 3) = 1;
    }
  return out;
}

}  // namespace stylrun::cli
