#pragma once
// The colour formats the runtime can upload, render to and read back, and their names as the
// manifest spells them ("rgba16f", "r32f", "rgba8_unorm").
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace stylrun {

struct PixelFormatInfo {
  enum class Kind { unorm, sfloat };
  VkFormat format;
  uint32_t channels;           // 1, 2 or 4
  uint32_t bytes_per_channel;  // 1, 2 or 4
  Kind kind;
  const char* name;            // manifest spelling

  uint32_t bytes_per_pixel() const { return channels * bytes_per_channel; }
};

// Throws stylrun::Error for a format outside the supported table.
const PixelFormatInfo& pixel_format_info(VkFormat format);
// Accepts the manifest names (r8_unorm .. rgba8_unorm, r16_unorm .. rgba16_unorm, r16f ..
// rgba16f, r32f .. rgba32f) and GLSL's rgba8/rgba16 spellings; throws for anything else.
VkFormat parse_pixel_format(std::string_view name);

// Converts between packed texels of `format` and floats, `count` channels-values at a time.
// unorm encodes clamp(v, 0, 1) rounded to nearest (NaN as 0); 16-bit floats use GLM's half
// conversion. Sizes must match exactly (bytes = values * bytes_per_channel).
void encode_texels(const PixelFormatInfo& format, std::span<const float> values, std::span<std::byte> out);
void decode_texels(const PixelFormatInfo& format, std::span<const std::byte> bytes, std::span<float> out);

}  // namespace stylrun
