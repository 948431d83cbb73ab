#pragma once
// Host-side image of float channels: the common currency of read-back G-buffers, pass
// outputs, textures to upload and files to write.
#include <cstdint>
#include <vector>

namespace stylrun {

struct FloatImage {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;  // 1..4; read-back RGBA images have 4, r32f G-buffers 1
  // Row-major with row 0 the top row of the picture, channels interleaved.
  std::vector<float> pixels;

  FloatImage() = default;
  FloatImage(uint32_t w, uint32_t h, uint32_t c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(size_t{w} * h * c, fill) {}

  float& at(uint32_t x, uint32_t y, uint32_t c = 0) { return pixels[index(x, y, c)]; }
  float at(uint32_t x, uint32_t y, uint32_t c = 0) const { return pixels[index(x, y, c)]; }
  const float* pixel(uint32_t x, uint32_t y) const { return &pixels[index(x, y, 0)]; }

 private:
  size_t index(uint32_t x, uint32_t y, uint32_t c) const {
    return (size_t{y} * width + x) * channels + c;
  }
};

}  // namespace stylrun
