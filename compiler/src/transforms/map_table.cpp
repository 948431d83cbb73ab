#include "bake/atlas.h"
#include "transforms/transform.h"

namespace stylc {

MapTable::MapTable(const Style& style, Diagnostics& diags)
    : style_(style), diags_(diags), baked_(style.maps.size()), quantized_(style.maps.size()), tried_(style.maps.size()) {}

const BakedMap* MapTable::baked(int map) {
  if (!tried_[map]) {
    tried_[map] = true;
    baked_[map] = bake_map(style_.maps[map], diags_);
    if (baked_[map]) {
      // quality.map_filter overrides the baker's choice; everything downstream (folding, the
      // writer, the manifest, the reference) reads the filter from here.
      if (style_.quality.map_filter == Quality::MapFilter::Nearest) baked_[map]->filter = MapFilter::Nearest;
      if (style_.quality.map_filter == Quality::MapFilter::Linear) baked_[map]->filter = MapFilter::Linear;
      std::vector<Color> q = baked_[map]->texels;
      for (Color& c : q)
        for (double& ch : c) ch = quantize(ch, style_.quality.atlas_format);
      quantized_[map] = std::move(q);
    }
  }
  return baked_[map] ? &*baked_[map] : nullptr;
}

const std::vector<Color>* MapTable::quantized(int map) {
  return baked(map) ? &*quantized_[map] : nullptr;
}

}  // namespace stylc
