#pragma once
// Image files read by a style: the resolver opens headers (an image map's kind comes from its
// channel count), baking reads one row (RR-9225 lets artists paint maps in any tool).
// Values are taken as stored (no colour-space conversion), normalized to [0, 1].
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "stylc/image_io.h"

namespace stylc {

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
};

// Opens the header only. On failure returns nullopt and sets `error` to a lower-case reason.
std::optional<ImageInfo> probe_image(const std::string& path, std::string& error);
// Row `row` as RGBA (a single channel is replicated to RGB with alpha 1; 2 channels are grey+alpha).
std::optional<std::vector<std::array<double, 4>>> read_image_row(const std::string& path, int row, std::string& error);

inline constexpr int kMaxImageWidth = image::kMaxWidth;
inline constexpr int kMaxImageHeight = image::kMaxHeight;

}  // namespace stylc
