#pragma once
// Baked maps and the map atlas. Texel i of a map with resolution N holds the map's value at
// parameter i / (N - 1), so the two ends of [0, 1] are exact texels and a lookup needs no
// half-texel offset. Every baked map used by a style is one row of a single RGBA texture, so an
// engine binds one texture whatever the number of maps. Values are quantized once, in the atlas:
// the shader, the CPU reference and constant folding all read the same quantized texels.
#include <cstdint>
#include <string>
#include <vector>

#include "stylc/style.h"

namespace stylc {

enum class MapFilter { Linear, Nearest };

struct BakedMap {
  MapKind kind = MapKind::Value;
  MapFilter filter = MapFilter::Linear;
  std::vector<Color> texels;  // full precision, before the atlas quantizes them
  int resolution() const { return static_cast<int>(texels.size()); }
};

// The map's value at parameter x, from its definition (not from texels): the reference baking
// and accuracy measurements compare against.
Color evaluate_stops(const std::vector<MapStop>& stops, Interpolation interp, double x);
// Lookup exactly as the generated shader does it (texel centres, clamp, linear or nearest).
Color lookup(const std::vector<Color>& texels, MapFilter filter, double x);

struct AtlasRow {
  int map = -1;  // index into Module::maps (the same as the style's)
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

double quantize(double v, Quality::AtlasFormat format);
const char* atlas_extension(Quality::AtlasFormat format);  // ".png" or ".exr"
const char* atlas_format_name(Quality::AtlasFormat format);

}  // namespace stylc
