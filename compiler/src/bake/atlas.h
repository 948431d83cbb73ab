#pragma once
// The map atlas: every baked map used by a style is one row of a single RGBA texture, so an engine
// binds one texture whatever the number of maps. Values are quantized here, once: the shader, the
// CPU reference and constant folding all read the same quantized texels.
#include <cstdint>
#include <string>
#include <vector>

#include "bake/map_baker.h"
#include "resolve/style.h"

namespace stylc {

struct AtlasRow {
  int map = -1;  // index into Style::maps
  int row = 0;
  int resolution = 0;
  MapKind kind = MapKind::Value;
  MapFilter filter = MapFilter::Linear;
};

struct Atlas {
  int width = 0;
  int height = 0;
  Quality::AtlasFormat format = Quality::AtlasFormat::Unorm8;
  std::vector<AtlasRow> rows;
  std::vector<float> pixels;  // RGBA, row-major, already quantized to `format`

  // Quantized texels of one row (its first `resolution` texels), for CPU lookups.
  std::vector<Color> texels(int row) const;
  // Bytes as they go into the texture: uint8, uint16 or float32 per channel.
  std::vector<uint8_t> encoded() const;
};

// `maps` pairs a style map index with its baked table, in row order.
Atlas build_atlas(const std::vector<std::pair<int, const BakedMap*>>& maps, Quality::AtlasFormat format);

double quantize(double v, Quality::AtlasFormat format);
const char* atlas_extension(Quality::AtlasFormat format);  // ".png" or ".exr"
const char* atlas_format_name(Quality::AtlasFormat format);

// Writes PNG (8/16-bit) or EXR (float) with OpenImageIO; the format follows `format`, so `path`
// should end in atlas_extension(format). Returns false and sets `error` on failure.
bool write_atlas(const Atlas& atlas, const std::string& path, std::string& error);

}  // namespace stylc
