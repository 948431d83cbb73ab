#pragma once
// Baking: a map (stops or an image row, then paint operations) to a table of texels.
// Texel i of a map with resolution N holds the map's value at parameter i / (N - 1), so the two
// ends of [0, 1] are exact texels and a lookup needs no half-texel offset.
#include <optional>
#include <string>
#include <vector>

#include "resolve/style.h"

namespace stylc {

class Diagnostics;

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

// Bakes a map; an image row is read here. Reports located errors (unreadable image, blur too
// expensive) and returns nullopt.
std::optional<BakedMap> bake_map(const Map& map, Diagnostics& diags);

// Lookup exactly as the generated shader does it (texel centres, clamp, linear or nearest).
Color lookup(const std::vector<Color>& texels, MapFilter filter, double x);

// A linear map whose stops all lie on y = x and that has no paint: map(a, M) == a.
bool is_identity_map(const Map& map);

// Upper bound on blur work (texels in range times kernel taps, summed over a map's blurs).
inline constexpr double kMaxBlurWork = 4e8;

}  // namespace stylc
