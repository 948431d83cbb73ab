#include "bake/atlas.h"

#include "stylc/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace stylc {

double quantize(double v, Quality::AtlasFormat format) {
  v = std::clamp(v, 0.0, 1.0);
  switch (format) {
    case Quality::AtlasFormat::Unorm8: return std::round(v * 255.0) / 255.0;
    case Quality::AtlasFormat::Unorm16: return std::round(v * 65535.0) / 65535.0;
    case Quality::AtlasFormat::Float32: return static_cast<double>(static_cast<float>(v));
  }
  return v;
}

const char* atlas_extension(Quality::AtlasFormat format) {
  return format == Quality::AtlasFormat::Float32 ? ".exr" : ".png";
}

const char* atlas_format_name(Quality::AtlasFormat format) {
  switch (format) {
    case Quality::AtlasFormat::Unorm8: return "unorm8";
    case Quality::AtlasFormat::Unorm16: return "unorm16";
    case Quality::AtlasFormat::Float32: return "float32";
  }
  return "?";
}

Atlas build_atlas(const std::vector<std::pair<int, const BakedMap*>>& maps, Quality::AtlasFormat format) {
  Atlas atlas;
  atlas.format = format;
  atlas.height = static_cast<int>(maps.size());
  for (const auto& [index, baked] : maps) atlas.width = std::max(atlas.width, baked->resolution());
  atlas.pixels.assign(static_cast<size_t>(atlas.width) * atlas.height * 4, 0.0f);
  for (int r = 0; r < atlas.height; ++r) {
    const BakedMap& baked = *maps[r].second;
    atlas.rows.push_back(AtlasRow{maps[r].first, r, baked.resolution(), baked.kind, baked.filter});
    for (int x = 0; x < atlas.width; ++x) {
      // Texels past a short row repeat its last value, so a stray sample is still plausible.
      const Color& c = baked.texels[std::min(x, baked.resolution() - 1)];
      float* p = &atlas.pixels[(static_cast<size_t>(r) * atlas.width + x) * 4];
      for (int ch = 0; ch < 4; ++ch) p[ch] = static_cast<float>(quantize(c[ch], format));
    }
  }
  return atlas;
}

std::vector<Color> Atlas::texels(int row) const {
  const AtlasRow& r = rows.at(row);
  std::vector<Color> out(r.resolution);
  for (int x = 0; x < r.resolution; ++x) {
    const float* p = &pixels[(static_cast<size_t>(row) * width + x) * 4];
    out[x] = Color{p[0], p[1], p[2], p[3]};
  }
  return out;
}

std::vector<uint8_t> Atlas::encoded() const {
  std::vector<uint8_t> out;
  switch (format) {
    case Quality::AtlasFormat::Unorm8:
      out.resize(pixels.size());
      for (size_t i = 0; i < pixels.size(); ++i) out[i] = static_cast<uint8_t>(std::lround(pixels[i] * 255.0));
      break;
    case Quality::AtlasFormat::Unorm16:
      out.resize(pixels.size() * 2);
      for (size_t i = 0; i < pixels.size(); ++i) {
        uint16_t v = static_cast<uint16_t>(std::lround(pixels[i] * 65535.0));
        std::memcpy(&out[i * 2], &v, 2);
      }
      break;
    case Quality::AtlasFormat::Float32:
      out.resize(pixels.size() * 4);
      std::memcpy(out.data(), pixels.data(), out.size());
      break;
  }
  return out;
}

bool write_atlas(const Atlas& atlas, const std::string& path, std::string& error) {
  // unorm8 and unorm16 are PNG, written in-process; float32 is EXR, through the image module.
  std::vector<uint8_t> data = atlas.encoded();
  const bool exr = atlas.format == Quality::AtlasFormat::Float32;
  const image::Type type = atlas.format == Quality::AtlasFormat::Unorm8    ? image::Type::U8
                           : atlas.format == Quality::AtlasFormat::Unorm16 ? image::Type::U16
                                                                           : image::Type::F32;
  return image::write(path, exr ? "openexr" : "png", atlas.width, atlas.height, 4, type, data.data(), error);
}

}  // namespace stylc
