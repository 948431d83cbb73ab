#include "analysis/requirements.h"

#include <algorithm>

namespace stylc {

const char* gbuffer_name(GBuffer g) {
  switch (g) {
    case GBuffer::Normal: return "normal";
    case GBuffer::Depth: return "depth";
    case GBuffer::Position: return "position";
    case GBuffer::Tangent: return "tangent";
    case GBuffer::BackDepth: return "back_depth";
  }
  return "?";
}

Requirements analyze(const ir::Module& m) {
  using ir::Op;
  Requirements r;
  r.gbuffer.insert(GBuffer::Normal);
  std::vector<bool> live(m.nodes.size(), false);
  for (const auto& l : m.layers) live[l.behavior] = true;
  for (size_t i = m.nodes.size(); i-- > 0;)
    if (live[i])
      for (auto a : m.nodes[i].args) live[a] = true;
  std::set<int> lights, maps, noises;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (!live[i]) continue;
    const ir::Node& n = m.nodes[i];
    r.ops.insert(n.op);
    switch (n.op) {
      case Op::Diffuse: lights.insert(n.ref); break;
      case Op::Specular:
        lights.insert(n.ref);
        r.view_vector = true;
        break;
      case Op::Silhouette: r.view_vector = true; break;
      case Op::Curvature:
        r.gbuffer.insert(GBuffer::Depth);  // no differences across depth discontinuities
        r.curvature_scale = true;
        break;
      case Op::Thickness:
        r.gbuffer.insert(GBuffer::Depth);
        r.gbuffer.insert(GBuffer::BackDepth);
        r.thickness_range = true;
        break;
      case Op::Noise:
        r.gbuffer.insert(GBuffer::Position);
        noises.insert(n.ref);
        break;
      case Op::Map: maps.insert(n.ref); break;
      default: break;
    }
  }
  if (r.view_vector) r.gbuffer.insert(GBuffer::Depth);
  for (size_t i = 0; i < m.layers.size(); ++i) {
    if (m.layers[i].color_map >= 0) maps.insert(m.layers[i].color_map);
    if (i > 0) r.blends.insert(m.layers[i].blend);
  }
  r.lights.assign(lights.begin(), lights.end());
  r.maps.assign(maps.begin(), maps.end());
  r.noises.assign(noises.begin(), noises.end());
  return r;
}

}  // namespace stylc
