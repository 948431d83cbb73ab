#pragma once
// Maps computed from their definitions in docs/style-format.md ("Maps": stops, interpolation,
// image rows, paint ops, baking and lookup), in double precision, from the style file as written
// (yaml-cpp), for the checks in this folder. It shares no code with the compiler's resolver or
// map baker, and is written from the docs, not from them.
#include <yaml-cpp/yaml.h>

#include <OpenImageIO/imageio.h>
#include <array>
#include <filesystem>
#include <memory>
#include <vector>

namespace independent {

using Value = std::array<double, 4>;  // RGBA; a value map is (v, v, v, 1)

// "#rrggbb", "#rrggbbaa", [r, g, b], [r, g, b, a] or a number v as (v, v, v, 1).
Value parse_value(const YAML::Node& n);
// The file's values as stored: OpenImageIO premultiplies a PNG's colour by its alpha unless told.
std::unique_ptr<OIIO::ImageInput> open_as_stored(const std::filesystem::path& path);
// A map's N texels, texel i the map's value at i / (N - 1), then its paint ops in order.
std::vector<Value> exact_map(const YAML::Node& map, int n, const std::filesystem::path& style_dir);
// The map's texel count: its resolution, the image's width, or the quality default.
int map_resolution(const YAML::Node& map, int default_resolution, const std::filesystem::path& style_dir);
// The lookup of docs "Baking and lookup": u clamped to [0, 1], x = u (N - 1), linear between the
// texels around x, or the nearest texel for interpolation: constant.
Value lookup(const std::vector<Value>& texels, bool constant, double u);

}  // namespace independent
