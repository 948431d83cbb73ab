#include "bake/atlas.h"
#include "transforms/transform.h"

namespace stylc {

MapTable::MapTable(const ir::Module& module, Diagnostics& diags)
    : maps_(module.maps),
      quality_(module.quality),
      diags_(diags),
      baked_(module.maps.size()),
      quantized_(module.maps.size()),
      tried_(module.maps.size()) {}

int MapTable::add(Map definition) {
  maps_.push_back(std::move(definition));
  baked_.emplace_back();
  quantized_.emplace_back();
  tried_.push_back(false);
  return static_cast<int>(maps_.size() - 1);
}

const BakedMap* MapTable::baked(int map) {
  if (!tried_[map]) {
    tried_[map] = true;
    baked_[map] = bake_map(maps_[map], diags_);
    if (baked_[map]) {
      // quality.map_filter overrides the baker's choice; everything downstream (folding, the
      // writer, the manifest, the reference) reads the filter from here.
      if (quality_.map_filter == Quality::MapFilter::Nearest) baked_[map]->filter = MapFilter::Nearest;
      if (quality_.map_filter == Quality::MapFilter::Linear) baked_[map]->filter = MapFilter::Linear;
      std::vector<Color> q = baked_[map]->texels;
      for (Color& c : q)
        for (double& ch : c) ch = quantize(ch, quality_.atlas_format);
      quantized_[map] = std::move(q);
    }
  }
  return baked_[map] ? &*baked_[map] : nullptr;
}

const std::vector<Color>* MapTable::quantized(int map) {
  return baked(map) ? &*quantized_[map] : nullptr;
}

}  // namespace stylc
