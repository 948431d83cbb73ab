#pragma once
// Packing baked maps into the atlas (stylc/maps.h) and writing it.
#include <string>
#include <utility>
#include <vector>

#include "stylc/maps.h"

namespace stylc {

// `maps` pairs a module map index with its baked table, in row order.
Atlas build_atlas(const std::vector<std::pair<int, const BakedMap*>>& maps, Quality::AtlasFormat format);
// Writes PNG (8/16-bit) or EXR (float) with OpenImageIO; the format follows `format`, so `path`
// should end in atlas_extension(format). Returns false and sets `error` on failure.
bool write_atlas(const Atlas& atlas, const std::string& path, std::string& error);

}  // namespace stylc
