#pragma once
// What the checks in this folder share besides the maps: running stylc and stylrun, the styles
// they run over, and reading a float image as stored.
#include <filesystem>
#include <string>
#include <vector>

namespace independent {

// "" when the command exits 0, else its output (standard error included).
std::string run_ok(const std::string& command);
// Every example style, the good golden inputs and the generator's regression styles, sorted.
std::vector<std::filesystem::path> style_corpus();

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // row 0 at the top
  const float* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * channels]; }
};
// Empty (width 0) when the file cannot be read.
Image read_image(const std::filesystem::path& path);

}  // namespace independent
