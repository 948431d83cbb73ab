#include "stylrun/pixel_format.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "stylrun/error.h"

namespace stylrun {
namespace {

using Kind = PixelFormatInfo::Kind;

constexpr PixelFormatInfo kFormats[] = {
    {VK_FORMAT_R8_UNORM, 1, 1, Kind::unorm, "r8_unorm"},
    {VK_FORMAT_R8G8_UNORM, 2, 1, Kind::unorm, "rg8_unorm"},
    {VK_FORMAT_R8G8B8A8_UNORM, 4, 1, Kind::unorm, "rgba8_unorm"},
    {VK_FORMAT_R16_UNORM, 1, 2, Kind::unorm, "r16_unorm"},
    {VK_FORMAT_R16G16_UNORM, 2, 2, Kind::unorm, "rg16_unorm"},
    {VK_FORMAT_R16G16B16A16_UNORM, 4, 2, Kind::unorm, "rgba16_unorm"},
    {VK_FORMAT_R16_SFLOAT, 1, 2, Kind::sfloat, "r16f"},
    {VK_FORMAT_R16G16_SFLOAT, 2, 2, Kind::sfloat, "rg16f"},
    {VK_FORMAT_R16G16B16A16_SFLOAT, 4, 2, Kind::sfloat, "rgba16f"},
    {VK_FORMAT_R32_SFLOAT, 1, 4, Kind::sfloat, "r32f"},
    {VK_FORMAT_R32G32_SFLOAT, 2, 4, Kind::sfloat, "rg32f"},
    {VK_FORMAT_R32G32B32A32_SFLOAT, 4, 4, Kind::sfloat, "rgba32f"},
};

}  // namespace

const PixelFormatInfo& pixel_format_info(VkFormat format) {
  for (const PixelFormatInfo& info : kFormats)
    if (info.format == format) return info;
  throw Error("unsupported pixel format (VkFormat " + std::to_string(static_cast<int>(format)) + ")");
}

VkFormat parse_pixel_format(std::string_view name) {
  if (name == "rgba8") return VK_FORMAT_R8G8B8A8_UNORM;
  if (name == "rgba16") return VK_FORMAT_R16G16B16A16_UNORM;
  std::string known;
  for (const PixelFormatInfo& info : kFormats) {
    if (name == info.name) return info.format;
    known += known.empty() ? "" : ", ";
    known += info.name;
  }
  throw Error("unknown pixel format \"" + std::string(name) + "\" (known: " + known + ")");
}

void encode_texels(const PixelFormatInfo& format, std::span<const float> values, std::span<std::byte> out) {
  if (out.size() != values.size() * format.bytes_per_channel) {
    throw Error(std::string("encode_texels: size mismatch for ") + format.name);
  }
  std::byte* dst = out.data();
  for (float v : values) {
    if (format.kind == Kind::unorm) {
      const double max = format.bytes_per_channel == 1 ? 255.0 : 65535.0;
      const double clamped = std::isnan(v) ? 0.0 : std::clamp(static_cast<double>(v), 0.0, 1.0);
      // lround's result without its cost (the live server encodes a million values a frame): a
      // float times 255 or 65535 has at most 40 significant bits, so wherever the sum can reach
      // the next integer (the product at least 2^-14) adding 0.5 in double is exact, and
      // truncating it rounds half away from zero as lround does.
      const auto q = static_cast<uint32_t>(clamped * max + 0.5);
      if (format.bytes_per_channel == 1) {
        const auto b = static_cast<uint8_t>(q);
        std::memcpy(dst, &b, 1);
      } else {
        const auto s = static_cast<uint16_t>(q);
        std::memcpy(dst, &s, 2);
      }
    } else if (format.bytes_per_channel == 2) {
      const uint16_t h = glm::packHalf1x16(v);
      std::memcpy(dst, &h, 2);
    } else {
      std::memcpy(dst, &v, 4);
    }
    dst += format.bytes_per_channel;
  }
}

void decode_texels(const PixelFormatInfo& format, std::span<const std::byte> bytes, std::span<float> out) {
  if (bytes.size() != out.size() * format.bytes_per_channel) {
    throw Error(std::string("decode_texels: size mismatch for ") + format.name);
  }
  const std::byte* src = bytes.data();
  for (float& v : out) {
    if (format.kind == Kind::unorm && format.bytes_per_channel == 1) {
      uint8_t b;
      std::memcpy(&b, src, 1);
      v = static_cast<float>(b) / 255.0f;
    } else if (format.kind == Kind::unorm) {
      uint16_t s;
      std::memcpy(&s, src, 2);
      v = static_cast<float>(s) / 65535.0f;
    } else if (format.bytes_per_channel == 2) {
      uint16_t h;
      std::memcpy(&h, src, 2);
      v = glm::unpackHalf1x16(h);
    } else {
      std::memcpy(&v, src, 4);
    }
    src += format.bytes_per_channel;
  }
}

}  // namespace stylrun
