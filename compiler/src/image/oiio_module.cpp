// The image module, libstylc_image.so: every format but PNG, through OpenImageIO. It is a
// separate shared object so that OpenImageIO and the ~250 libraries it links are loaded only
// by a process that reads or writes such a file (image_io.cpp loads it with dlopen). Its
// interface is C, so the loader needs nothing from OpenImageIO's headers.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

// OpenImageIO's messages start upper-case and may end with a newline; diagnostics do neither.
int fail(std::string e, char* err, int errlen) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  if (e.empty()) e = "cannot read the image";
  e[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(e[0])));
  if (errlen > 0) std::snprintf(err, static_cast<size_t>(errlen), "%s", e.c_str());
  return 0;
}

std::unique_ptr<OIIO::ImageInput> open_input(const char* path, std::string& error) {
  // A map's alpha is data, not coverage: the file's values, without premultiplication.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // Only the reader the file's extension names: given a broken file, ImageInput::open() tries
  // every other format's reader in turn (loading their plugins), 1 to 2 s per read (the image
  // fuzzer's slow units).
  auto in = OIIO::ImageInput::create(path, /*do_open=*/false);
  if (!in) {
    error = OIIO::geterror();
    return nullptr;
  }
  OIIO::ImageSpec spec;
  if (!in->open(path, spec, config)) {
    error = in->geterror();
    return nullptr;
  }
  return in;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int stylc_image_module_abi() { return 1; }

__attribute__((visibility("default"))) int stylc_image_probe(const char* path, int* width, int* height, int* channels,
                                                             char* err, int errlen) {
  std::string error;
  auto in = open_input(path, error);
  if (!in) return fail(error, err, errlen);
  const OIIO::ImageSpec& spec = in->spec();
  *width = spec.width;
  *height = spec.height;
  *channels = spec.nchannels;
  in->close();
  return 1;
}

// Rows [y0, y1) of the first subimage as floats, every channel.
__attribute__((visibility("default"))) int stylc_image_read_rows(const char* path, int y0, int y1, float* out,
                                                                 char* err, int errlen) {
  std::string error;
  auto in = open_input(path, error);
  if (!in) return fail(error, err, errlen);
  const OIIO::ImageSpec& spec = in->spec();
  if (y0 < 0 || y1 > spec.height || y0 >= y1) return fail("rows outside the image", err, errlen);
  if (spec.depth > 1) return fail("a volume image (depth " + std::to_string(spec.depth) + ") is not a 2D image", err, errlen);
  bool ok = false;
  if (y0 == 0 && y1 == spec.height) {
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out);
  } else if (spec.tile_width > 0 && spec.tile_height > 0) {
    // A tiled file has no scanlines to read (read_scanlines divides by zero on one): read the
    // band of whole tiles that holds the rows, then copy the rows out. Tiles are aligned to the
    // data window's origin; the band's last row may be the image's.
    const int t0 = y0 / spec.tile_height * spec.tile_height;
    const int t1 = std::min(spec.height, (y1 + spec.tile_height - 1) / spec.tile_height * spec.tile_height);
    const size_t row = static_cast<size_t>(spec.width) * spec.nchannels;
    std::vector<float> band(row * static_cast<size_t>(t1 - t0));
    ok = in->read_tiles(0, 0, spec.x, spec.x + spec.width, spec.y + t0, spec.y + t1, spec.z, spec.z + 1, 0, spec.nchannels,
                        OIIO::TypeDesc::FLOAT, band.data());
    if (ok) std::copy(band.begin() + row * (y0 - t0), band.begin() + row * (y1 - t0), out);
  } else {
    ok = in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out);
  }
  if (!ok) return fail(in->geterror(), err, errlen);
  in->close();
  return 1;
}

// `format` is an OpenImageIO format name or extension ("openexr", "exr", "tif").
// type: 0 uint8, 1 uint16, 2 float.
__attribute__((visibility("default"))) int stylc_image_write(const char* format, const char* path, int width,
                                                             int height, int channels, int type, const void* data,
                                                             char* err, int errlen) {
  const OIIO::TypeDesc t = type == 0 ? OIIO::TypeDesc::UINT8 : type == 1 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT;
  auto out = OIIO::ImageOutput::create(format);
  if (!out) return fail(OIIO::geterror(), err, errlen);
  OIIO::ImageSpec spec(width, height, channels, t);
  if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
  if (channels == 2) spec.channelnames = {"Y", "A"};
  // Colour and alpha are independent data: OpenImageIO must not un-premultiply on write.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  bool ok = out->open(path, spec) && out->write_image(t, data);
  ok = out->close() && ok;
  if (!ok) {
    const std::string e = out->geterror();
    return fail(e.empty() ? "cannot write the image" : e, err, errlen);
  }
  return 1;
}

}  // extern "C"
