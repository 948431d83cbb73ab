#include "image/exr_header.h"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "stylc/image_io.h"

namespace stylc::image {
namespace {

constexpr uint64_t kMaxTilePixels = uint64_t{1} << 22;  // 2048 x 2048

// A NUL-terminated name of at most `limit` characters (31, or 255 with long names).
bool read_name(std::istream& in, size_t limit, std::string& name) {
  name.clear();
  for (char c; in.get(c);) {
    if (c == '\0') return true;
    if (name.size() >= limit) return false;
    name += c;
  }
  return false;
}

}  // namespace

std::string exr_header_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, "\x76\x2f\x31\x01", 4) != 0) return {};
  in.seekg(0, std::ios::end);
  const auto size = static_cast<int64_t>(in.tellg());
  in.seekg(8);
  const uint32_t flags = head[4] | head[5] << 8 | head[6] << 16 | static_cast<uint32_t>(head[7]) << 24;
  const size_t name_limit = flags & 0x400 ? 255 : 31;  // long names
  const bool multipart = flags & 0x1000;
  std::string name, type;
  // Headers (one, or a list ending with an empty one), each a list of attributes ending with an
  // empty name.
  for (int header = 0;; ++header) {
    bool empty_header = true;
    for (;;) {
      if (!read_name(in, name_limit, name)) return "an attribute name is cut off or longer than " + std::to_string(name_limit);
      if (name.empty()) break;
      empty_header = false;
      if (!read_name(in, name_limit, type)) return "attribute '" + name + "' has no type name";
      unsigned char s[4];
      if (!in.read(reinterpret_cast<char*>(s), 4)) return "attribute '" + name + "' is cut off";
      const int32_t bytes = static_cast<int32_t>(s[0] | s[1] << 8 | s[2] << 16 | static_cast<uint32_t>(s[3]) << 24);
      const int64_t left = size - static_cast<int64_t>(in.tellg());
      if (bytes < 0 || bytes > left)
        return "attribute '" + name + "' claims " + std::to_string(bytes) + " bytes; " + std::to_string(left) + " are left";
      if (name == "dataWindow" && type == "box2i" && bytes == 16) {
        // OpenEXR sizes its line buffers and compressors from the data window when the file is
        // opened: a 908-byte file claiming a line 8,454,145 pixels wide took minutes (the image
        // fuzzer). Larger than read_row() and read() decode is refused here, before it opens.
        int32_t box[4];
        if (!in.read(reinterpret_cast<char*>(box), 16)) return "attribute 'dataWindow' is cut off";
        const int64_t width = int64_t{box[2]} - box[0] + 1, height = int64_t{box[3]} - box[1] + 1;
        if (width < 1 || height < 1 || width > kMaxWidth || height > kMaxHeight)
          return "its data window is " + std::to_string(width) + "x" + std::to_string(height) + " (at most " +
                 std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight) + ")";
        continue;
      }
      if (name == "tiles" && type == "tiledesc" && bytes == 9) {
        // Tile buffers are allocated (and cleared) at the tile size when the file is opened: tiles
        // of 16 x 1,048,577 took 46 s (the image fuzzer). Real files use 32 to 1024 a side.
        uint32_t size[2];
        if (!in.read(reinterpret_cast<char*>(size), 8)) return "attribute 'tiles' is cut off";
        in.seekg(1, std::ios::cur);
        if (size[0] < 1 || size[1] < 1 || uint64_t{size[0]} * size[1] > kMaxTilePixels)
          return "its tiles are " + std::to_string(size[0]) + "x" + std::to_string(size[1]) + " (at most " +
                 std::to_string(kMaxTilePixels) + " pixels)";
        continue;
      }
      in.seekg(bytes, std::ios::cur);
    }
    if (!multipart || (empty_header && header > 0)) return {};
    if (empty_header) return "an empty first header";
  }
}

}  // namespace stylc::image
