#pragma once
// PNG through libpng (png_io.cpp); stylc/image_io.h dispatches to it for ".png" files.
#include <string>
#include <vector>

#include "stylc/image_io.h"

namespace stylc::image {

bool is_png_path(const std::string& path);
bool png_probe(const std::string& path, Info& out, std::string& error);
// `only_row` >= 0: that row alone; -1: the whole image. Refuses more than `max_bytes` of floats.
bool png_read(const std::string& path, int only_row, size_t max_bytes, Info& out, std::vector<float>& pixels,
              std::string& error);
// `data`: rows top to bottom, `channels` samples of `bit_depth` (8 or 16, native endianness).
bool png_write(const std::string& path, int width, int height, int channels, int bit_depth, const void* data,
               std::string& error);

}  // namespace stylc::image
