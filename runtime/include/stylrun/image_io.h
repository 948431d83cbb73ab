#pragma once
// Image files through stylc/image_io.h (PNG in-process, EXR through the image module that links
// OpenImageIO, loaded only when needed). Writes are atomic: the image goes to a temporary file in
// the target's directory, which is renamed over the target only once complete, so a reader
// never sees a half-written file and a failed write leaves nothing behind.
#include <filesystem>

#include "stylrun/float_image.h"

namespace stylrun {

// 8-bit PNG, each value clamp(v, 0, 1) * 255 rounded; the channel count is kept (1 grey,
// 2 grey + alpha, 3 RGB, 4 RGBA). Alpha stays straight, as the passes write it.
void write_png(const std::filesystem::path& path, const FloatImage& image);
// 32-bit float OpenEXR, values unchanged (for validation against the CPU reference); alpha
// stays straight too, although EXR readers conventionally expect premultiplied colour.
void write_exr(const std::filesystem::path& path, const FloatImage& image);
// PNG, or any format OpenImageIO reads (e.g. the compiler's atlas), as floats with alpha left as
// stored: 8-bit data maps to v / 255, so an unorm8 texture re-encodes bit-exactly.
FloatImage read_image(const std::filesystem::path& path);

}  // namespace stylrun
