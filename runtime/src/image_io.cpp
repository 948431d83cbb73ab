#include "stylrun/image_io.h"

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "stylc/image_io.h"

#include "stylrun/error.h"
#include "stylrun/pixel_format.h"

namespace stylrun {
namespace {

// Same directory as the target, so the final rename never crosses file systems. The pid and
// a counter keep concurrent writers (processes or threads) apart; the ".tmp." infix matches
// the repository's .gitignore.
std::filesystem::path temporary_path(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return tmp;
}

void write_atomically(const std::filesystem::path& path, const FloatImage& image, const char* format, bool eight_bit) {
  const std::string what = "cannot write " + path.string();
  if (image.width == 0 || image.height == 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != size_t{image.width} * image.height * image.channels) {
    throw Error(what + ": the image is empty or inconsistent");
  }
  const std::filesystem::path tmp = temporary_path(path);
  // 8-bit data is quantised here, exactly like an rgba8_unorm texture upload (clamp, round to
  // nearest, NaN to 0). Alpha stays straight (docs/manifest.md): the writers store it as given.
  std::vector<std::byte> quantised;
  const void* data = image.pixels.data();
  if (eight_bit) {
    quantised.resize(image.pixels.size());
    encode_texels(pixel_format_info(VK_FORMAT_R8_UNORM), image.pixels, quantised);
    data = quantised.data();
  }
  // The format is named, since the temporary name has no useful extension. PNG is written
  // in-process; EXR loads the image module (stylc/image_io.h).
  std::string reason;
  if (!stylc::image::write(tmp.string(), format, static_cast<int>(image.width), static_cast<int>(image.height),
                           static_cast<int>(image.channels), eight_bit ? stylc::image::Type::U8 : stylc::image::Type::F32,
                           data, reason)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error(what + ": " + (reason.empty() ? std::string("write failed") : reason));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(what + ": " + ec.message());
  }
}

}  // namespace

void write_png(const std::filesystem::path& path, const FloatImage& image) {
  write_atomically(path, image, "png", true);
}

void write_exr(const std::filesystem::path& path, const FloatImage& image) {
  write_atomically(path, image, "openexr", false);
}

FloatImage read_image(const std::filesystem::path& path) {
  const std::string what = "cannot read image " + path.string();
  std::string reason;
  // 1 GiB of decoded floats, checked from the header before anything is allocated.
  auto pixels = stylc::image::read(path.string(), size_t{1} << 30, reason);
  if (!pixels) throw Error(what + ": " + reason);
  const stylc::image::Info& info = pixels->info;
  if (info.width <= 0 || info.height <= 0 || info.channels < 1 || info.channels > 4) {
    throw Error(what + ": unsupported size or channel count");
  }
  FloatImage image(static_cast<uint32_t>(info.width), static_cast<uint32_t>(info.height),
                   static_cast<uint32_t>(info.channels));
  image.pixels = std::move(pixels->data);
  return image;
}

}  // namespace stylrun
