#include "image/image_file.h"

#include <OpenImageIO/imageio.h>

#include <cctype>
#include <cmath>
#include <filesystem>

namespace stylc {

namespace {

// OpenImageIO's messages start upper-case and may end with a newline; diagnostics do neither.
std::string oiio_error(std::string e) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  if (e.empty()) return "cannot read the image";
  e[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(e[0])));
  return e;
}

}  // namespace

std::optional<ImageInfo> probe_image(const std::string& path, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return std::nullopt;
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    error = oiio_error(OIIO::geterror());
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = in->spec();
  ImageInfo info{spec.width, spec.height, spec.nchannels};
  in->close();
  return info;
}

std::optional<std::vector<std::array<double, 4>>> read_image_row(const std::string& path, int row, std::string& error) {
  // A map's alpha is data, not coverage: ask for the file's values without premultiplication.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    error = oiio_error(OIIO::geterror());
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (row < 0 || row >= spec.height) {
    error = "row " + std::to_string(row) + " is outside the image (height " + std::to_string(spec.height) + ")";
    return std::nullopt;
  }
  if (spec.width < 1 || spec.width > kMaxImageWidth || spec.nchannels < 1 || spec.nchannels > 64) {
    error = "unsupported image size";
    return std::nullopt;
  }
  const int nc = spec.nchannels;
  std::vector<float> pixels(static_cast<size_t>(spec.width) * nc);
  // Only the one row is decoded (read_scanlines), so a huge image costs one row of memory.
  if (!in->read_scanlines(0, 0, spec.y + row, spec.y + row + 1, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
    error = oiio_error(in->geterror());
    return std::nullopt;
  }
  in->close();
  std::vector<std::array<double, 4>> out(spec.width);
  for (int x = 0; x < spec.width; ++x) {
    const float* p = &pixels[static_cast<size_t>(x) * nc];
    auto clean = [](float v) { return std::isfinite(v) ? std::clamp(static_cast<double>(v), 0.0, 1.0) : 0.0; };
    if (nc == 1) out[x] = {clean(p[0]), clean(p[0]), clean(p[0]), 1};
    else if (nc == 2) out[x] = {clean(p[0]), clean(p[0]), clean(p[0]), clean(p[1])};
    else out[x] = {clean(p[0]), clean(p[1]), clean(p[2]), nc >= 4 ? clean(p[3]) : 1.0};
  }
  return out;
}

}  // namespace stylc
