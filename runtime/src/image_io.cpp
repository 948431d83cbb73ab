#include "stylrun/image_io.h"

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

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

void write_atomically(const std::filesystem::path& path, const FloatImage& image, const char* format,
                      OIIO::TypeDesc file_type) {
  const std::string what = "cannot write " + path.string();
  if (image.width == 0 || image.height == 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != size_t{image.width} * image.height * image.channels) {
    throw Error(what + ": the image is empty or inconsistent");
  }
  // The plug-in is chosen by format name, since the temporary name has no useful extension.
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
  if (!out) throw Error(what + ": OpenImageIO has no " + format + " writer (" + OIIO::geterror() + ")");
  const std::filesystem::path tmp = temporary_path(path);
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height),
                       static_cast<int>(image.channels), file_type);
  if (image.channels == 2 || image.channels == 4) spec.alpha_channel = static_cast<int>(image.channels) - 1;
  if (image.channels == 2) spec.channelnames = {"Y", "A"};
  // Pass colours carry straight alpha (docs/manifest.md). Without this OIIO takes the data as
  // premultiplied and divides by alpha before writing a PNG, which changes the stored values.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  // 8-bit data is quantised here, exactly like an rgba8_unorm texture upload (clamp, round to
  // nearest, NaN to 0), rather than by OIIO's conversion, whose rounding is its own.
  std::vector<std::byte> quantised;
  const void* data = image.pixels.data();
  OIIO::TypeDesc data_type = OIIO::TypeDesc::FLOAT;
  if (file_type == OIIO::TypeDesc::UINT8) {
    quantised.resize(image.pixels.size());
    encode_texels(pixel_format_info(VK_FORMAT_R8_UNORM), image.pixels, quantised);
    data = quantised.data();
    data_type = OIIO::TypeDesc::UINT8;
  }
  bool ok = out->open(tmp.string(), spec) && out->write_image(data_type, data);
  ok = out->close() && ok;
  if (!ok) {
    const std::string reason = out->geterror();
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
  write_atomically(path, image, "png", OIIO::TypeDesc::UINT8);
}

void write_exr(const std::filesystem::path& path, const FloatImage& image) {
  write_atomically(path, image, "openexr", OIIO::TypeDesc::FLOAT);
}

FloatImage read_image(const std::filesystem::path& path) {
  const std::string what = "cannot read image " + path.string();
  // Keep straight alpha as stored (PNG's convention); OIIO would premultiply by default.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw Error(what + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels < 1 || spec.nchannels > 4) {
    throw Error(what + ": unsupported size or channel count");
  }
  FloatImage image(static_cast<uint32_t>(spec.width), static_cast<uint32_t>(spec.height),
                   static_cast<uint32_t>(spec.nchannels));
  const bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  if (!ok) {
    const std::string reason = in->geterror();
    throw Error(what + ": " + (reason.empty() ? std::string("read failed") : reason));
  }
  in->close();
  return image;
}

}  // namespace stylrun
