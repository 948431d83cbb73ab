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

namespace {

// One loop per format, the format's case chosen once outside it: the live server encodes and
// decodes a million values a frame, and a branch per value cost it milliseconds.
template <class T, class Encode>
void encode_as(std::span<const float> values, std::byte* dst, Encode encode) {
  for (size_t i = 0; i < values.size(); ++i) {
    const T t = encode(values[i]);
    std::memcpy(dst + i * sizeof(T), &t, sizeof(T));
  }
}

template <class T, class Decode>
void decode_as(const std::byte* src, std::span<float> out, Decode decode) {
  for (size_t i = 0; i < out.size(); ++i) {
    T t;
    std::memcpy(&t, src + i * sizeof(T), sizeof(T));
    out[i] = decode(t);
  }
}

// lround's result without its cost: a float times 255 or 65535 has at most 40 significant bits,
// so wherever the sum can reach the next integer (the product at least 2^-14) adding 0.5 in
// double is exact, and truncating it rounds half away from zero as lround does.
template <class T>
T unorm(float v) {
  constexpr double max = sizeof(T) == 1 ? 255.0 : 65535.0;
  const double clamped = std::isnan(v) ? 0.0 : std::clamp(static_cast<double>(v), 0.0, 1.0);
  return static_cast<T>(static_cast<uint32_t>(clamped * max + 0.5));
}

}  // namespace

void encode_texels(const PixelFormatInfo& format, std::span<const float> values, std::span<std::byte> out) {
  if (out.size() != values.size() * format.bytes_per_channel) {
    throw Error(std::string("encode_texels: size mismatch for ") + format.name);
  }
  std::byte* dst = out.data();
  if (format.kind == Kind::unorm && format.bytes_per_channel == 1) encode_as<uint8_t>(values, dst, unorm<uint8_t>);
  else if (format.kind == Kind::unorm) encode_as<uint16_t>(values, dst, unorm<uint16_t>);
  else if (format.bytes_per_channel == 2) encode_as<uint16_t>(values, dst, [](float v) { return static_cast<uint16_t>(glm::packHalf1x16(v)); });
  else if (!values.empty()) std::memcpy(dst, values.data(), values.size_bytes());
}

void decode_texels(const PixelFormatInfo& format, std::span<const std::byte> bytes, std::span<float> out) {
  if (bytes.size() != out.size() * format.bytes_per_channel) {
    throw Error(std::string("decode_texels: size mismatch for ") + format.name);
  }
  const std::byte* src = bytes.data();
  if (format.kind == Kind::unorm && format.bytes_per_channel == 1)
    decode_as<uint8_t>(src, out, [](uint8_t b) { return static_cast<float>(b) / 255.0f; });
  else if (format.kind == Kind::unorm)
    decode_as<uint16_t>(src, out, [](uint16_t s) { return static_cast<float>(s) / 65535.0f; });
  else if (format.bytes_per_channel == 2)
    decode_as<uint16_t>(src, out, [](uint16_t h) { return glm::unpackHalf1x16(h); });
  else if (!out.empty())
    std::memcpy(out.data(), src, out.size_bytes());
}

}  // namespace stylrun
