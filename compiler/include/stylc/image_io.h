#pragma once
// Image files, paid for only when used. PNG is read and written in-process with libpng, which
// every style's atlas needs. Other formats (EXR, TIFF, and whatever else OpenImageIO reads) go
// through the image module, libstylc_image.so, which links OpenImageIO and is loaded on first
// use. That keeps OpenImageIO's ~250 shared libraries (OpenCV, FFmpeg, GDAL, ...) out of every
// stylc and stylrun process that does not touch such a file.
//
// Values are taken as stored: no colour-space conversion, alpha straight (unassociated).
// Every function returns false (or nullopt) with a lower-case reason in `error`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stylc::image {

struct Info {
  int width = 0;
  int height = 0;
  int channels = 0;
};

// Decoded pixels: width * height * channels floats, row 0 at the top; 8- and 16-bit data is
// normalized by 255 and 65535, so an unorm8 texture re-encodes bit-exactly.
struct Pixels {
  Info info;
  std::vector<float> data;
};

// The largest image read_row() and read() decode, checked from the header first: a map is at most
// 16384 texels wide, and reading a row decodes the rows above it. probe() reports any size.
inline constexpr int kMaxWidth = 16384;
inline constexpr int kMaxHeight = 65536;
inline constexpr int kMaxChannels = 64;

// The header only.
std::optional<Info> probe(const std::string& path, std::string& error);
// One row (width * channels floats): only that row is kept in memory.
std::optional<std::vector<float>> read_row(const std::string& path, int row, std::string& error);
// The whole image, refused above `max_bytes` of decoded floats (checked from the header).
std::optional<Pixels> read(const std::string& path, size_t max_bytes, std::string& error);

enum class Type { U8, U16, F32 };
// `format` "png" (U8 or U16, native endianness) is written in-process; any other is an
// OpenImageIO format name or extension ("openexr", "exr", "tif") for the module. The format is
// explicit because callers write to temporary names.
bool write(const std::string& path, const std::string& format, int width, int height, int channels, Type type,
           const void* data, std::string& error);

// Whether the image module has been loaded by this process (for tests and benchmarks).
bool module_loaded();

}  // namespace stylc::image
