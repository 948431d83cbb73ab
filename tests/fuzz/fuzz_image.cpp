// libFuzzer target on image reading: the input bytes are an image file, named .png, .exr or
// .tif by their magic number (else .png), read as an image map is (the header, one row, the
// whole image under a byte limit). PNG is decoded in-process with libpng; EXR and TIFF through
// the image module (OpenImageIO, not instrumented: it runs, but does not guide the fuzzer).
// Every call must return a value or an error message.
#include <cstring>

#include "fuzz_file_input.h"
#include "stylc/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto starts = [&](const char* magic, size_t n) { return size >= n && std::memcmp(data, magic, n) == 0; };
  const char* name = starts("\x76\x2f\x31\x01", 4)                      ? "unit.exr"
                     : starts("II*\0", 4) || starts("MM\0*", 4) ? "unit.tif"
                                                                        : "unit.png";
  const std::string path = stylc::fuzz::write_unit(data, size, name).string();
  try {
    std::string error;
    const auto info = stylc::image::probe(path, error);
    if (!info && error.empty()) stylc::fuzz::broken("probe", "failed without a message");
    if (!info) return 0;
    for (int row : {0, info->height / 2, info->height - 1}) {
      error.clear();
      const auto pixels = stylc::image::read_row(path, row, error);
      if (!pixels && error.empty()) stylc::fuzz::broken("read_row", "failed without a message");
      if (pixels && pixels->size() != static_cast<size_t>(info->width) * info->channels)
        stylc::fuzz::broken("read_row", "returned a row of the wrong size");
    }
    error.clear();
    const auto whole = stylc::image::read(path, size_t{64} << 20, error);
    if (!whole && error.empty()) stylc::fuzz::broken("read", "failed without a message");
  } catch (const std::exception& e) {
    stylc::fuzz::broken("an exception escaped the image reader", e.what());
  }
  return 0;
}
