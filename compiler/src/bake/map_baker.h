#pragma once
// Baking: a map (stops or an image row, then paint operations) to a table of texels
// (stylc/maps.h holds the baked form).
#include <optional>

#include "stylc/maps.h"

namespace stylc {

class Diagnostics;

// Bakes a map; an image row is read here. Reports located errors (unreadable image, blur too
// expensive) and returns nullopt.
std::optional<BakedMap> bake_map(const Map& map, Diagnostics& diags);
// A linear map whose stops all lie on y = x and that has no paint: map(a, M) == a.
bool is_identity_map(const Map& map);

// Upper bound on blur work (texels in range times kernel taps, summed over a map's blurs).
inline constexpr double kMaxBlurWork = 4e8;

}  // namespace stylc
