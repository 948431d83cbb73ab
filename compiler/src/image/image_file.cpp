#include "image/image_file.h"

#include <algorithm>
#include <cmath>

#include "stylc/image_io.h"

namespace stylc {

std::optional<ImageInfo> probe_image(const std::string& path, std::string& error) {
  auto info = image::probe(path, error);
  if (!info) return std::nullopt;
  return ImageInfo{info->width, info->height, info->channels};
}

std::optional<std::vector<std::array<double, 4>>> read_image_row(const std::string& path, int row, std::string& error) {
  auto info = image::probe(path, error);
  if (!info) return std::nullopt;
  if (row < 0 || row >= info->height) {
    error = "row " + std::to_string(row) + " is outside the image (height " + std::to_string(info->height) + ")";
    return std::nullopt;
  }
  // Reading a row decodes every row above it: the height is bounded too.
  if (info->width < 1 || info->width > kMaxImageWidth || info->height > kMaxImageHeight || info->channels < 1 ||
      info->channels > 64) {
    error = "unsupported image size " + std::to_string(info->width) + "x" + std::to_string(info->height) + " (at most " +
            std::to_string(kMaxImageWidth) + "x" + std::to_string(kMaxImageHeight) + ")";
    return std::nullopt;
  }
  const int nc = info->channels;
  // Only the one row is decoded, so a huge image costs one row of memory.
  auto pixels = image::read_row(path, row, error);
  if (!pixels) return std::nullopt;
  std::vector<std::array<double, 4>> out(info->width);
  for (int x = 0; x < info->width; ++x) {
    const float* p = &(*pixels)[static_cast<size_t>(x) * nc];
    auto clean = [](float v) { return std::isfinite(v) ? std::clamp(static_cast<double>(v), 0.0, 1.0) : 0.0; };
    if (nc == 1) out[x] = {clean(p[0]), clean(p[0]), clean(p[0]), 1};
    else if (nc == 2) out[x] = {clean(p[0]), clean(p[0]), clean(p[0]), clean(p[1])};
    else out[x] = {clean(p[0]), clean(p[1]), clean(p[2]), nc >= 4 ? clean(p[3]) : 1.0};
  }
  return out;
}

}  // namespace stylc
