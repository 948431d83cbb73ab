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

namespace {

Requirements analyze_live(const ir::Module& m, std::vector<bool> live) {
  using ir::Op;
  Requirements r;
  r.gbuffer.insert(GBuffer::Normal);
  for (size_t i = m.nodes.size(); i-- > 0;)
    if (live[i] && m.nodes[i].op != Op::Lic)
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
      case Op::Lic: r.lics.push_back(static_cast<ir::NodeId>(i)); break;
      default: break;
    }
  }
  if (r.view_vector) r.gbuffer.insert(GBuffer::Depth);
  r.lights.assign(lights.begin(), lights.end());
  r.maps.assign(maps.begin(), maps.end());
  r.noises.assign(noises.begin(), noises.end());
  return r;
}

}  // namespace

Requirements analyze(const ir::Module& m) {
  std::vector<bool> live(m.nodes.size(), false);
  for (const auto& l : m.layers) live[l.behavior] = true;
  Requirements r = analyze_live(m, std::move(live));
  std::set<int> maps(r.maps.begin(), r.maps.end());
  for (size_t i = 0; i < m.layers.size(); ++i) {
    if (m.layers[i].color_map >= 0) maps.insert(m.layers[i].color_map);
    if (i > 0) r.blends.insert(m.layers[i].blend);
  }
  r.maps.assign(maps.begin(), maps.end());
  return r;
}

Requirements analyze_nodes(const ir::Module& m, const std::vector<ir::NodeId>& roots) {
  std::vector<bool> live(m.nodes.size(), false);
  for (auto id : roots) live[id] = true;
  return analyze_live(m, std::move(live));
}

Requirements merge(const Requirements& a, const Requirements& b) {
  Requirements r = a;
  r.gbuffer.insert(b.gbuffer.begin(), b.gbuffer.end());
  auto join = [](std::vector<int>& into, const std::vector<int>& from) {
    std::set<int> s(into.begin(), into.end());
    s.insert(from.begin(), from.end());
    into.assign(s.begin(), s.end());
  };
  join(r.lights, b.lights);
  join(r.maps, b.maps);
  join(r.noises, b.noises);
  r.view_vector = a.view_vector || b.view_vector;
  r.curvature_scale = a.curvature_scale || b.curvature_scale;
  r.thickness_range = a.thickness_range || b.thickness_range;
  r.ops.insert(b.ops.begin(), b.ops.end());
  return r;
}

}  // namespace stylc
