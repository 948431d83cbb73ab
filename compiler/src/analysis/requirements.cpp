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
    case GBuffer::MeanCurvature: return "mean_curvature";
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
  std::set<int> lights, shadows, maps, noises, params;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (!live[i]) continue;
    const ir::Node& n = m.nodes[i];
    const ir::OpInfo& info = ir::op_info(n.op);
    r.ops.insert(n.op);
    r.needs |= info.needs;
    // A Lic node's own needs are those of its passes (lic_pass_requirements); the style pass
    // reads its result as an image.
    if (n.op == Op::Lic) {
      r.lics.push_back(static_cast<ir::NodeId>(i));
      // A half-resolution LIC is upsampled against the pixel's own depth.
      if (m.quality.lic_resolution == Quality::LicResolution::Half) r.gbuffer.insert(GBuffer::Depth);
      continue;
    }
    switch (info.ref) {
      case ir::RefKind::Light: lights.insert(n.ref); break;
      case ir::RefKind::Map: maps.insert(n.ref); break;
      case ir::RefKind::Noise: noises.insert(n.ref); break;
      case ir::RefKind::None: break;
    }
    if (n.op == Op::Shadow) shadows.insert(n.ref);
    if (info.param)
      if (auto p = m.find_param(info.param)) params.insert(static_cast<int>(p->index));
  }
  if (r.needs & ir::kNeedViewVector) r.view_vector = true;
  if (r.needs & (ir::kNeedDepth | ir::kNeedViewVector)) r.gbuffer.insert(GBuffer::Depth);
  if (r.needs & ir::kNeedPosition) r.gbuffer.insert(GBuffer::Position);
  if (r.needs & ir::kNeedTangent) r.gbuffer.insert(GBuffer::Tangent);
  if (r.needs & ir::kNeedBackDepth) r.gbuffer.insert(GBuffer::BackDepth);
  if (r.view_vector) r.gbuffer.insert(GBuffer::Depth);
  // quality.curvature_estimator: mesh reads the mesh's own curvature and scales it to the image
  // by the depth and the view uniform; it needs no neighbour.
  if (r.ops.count(ir::Op::Curvature) && m.quality.curvature_estimator == Quality::CurvatureEstimator::Mesh) {
    r.gbuffer.insert(GBuffer::MeanCurvature);
    r.view_uniform = true;
  }
  r.lights.assign(lights.begin(), lights.end());
  r.shadows.assign(shadows.begin(), shadows.end());
  r.maps.assign(maps.begin(), maps.end());
  r.noises.assign(noises.begin(), noises.end());
  // space: screen picks its octaves by the view's height at the pixel's depth.
  for (int ni : r.noises)
    if (m.noises[ni].space == Noise::Space::Screen) {
      r.needs |= ir::kNeedDepth;  // a forward material's depth comes from the view-position varying
      r.gbuffer.insert(GBuffer::Depth);
      r.view_uniform = true;
    }
  r.params.assign(params.begin(), params.end());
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
  join(r.shadows, b.shadows);
  join(r.maps, b.maps);
  join(r.noises, b.noises);
  join(r.params, b.params);
  r.view_vector = a.view_vector || b.view_vector;
  r.viewport = a.viewport || b.viewport;
  r.view_uniform = a.view_uniform || b.view_uniform;
  r.needs = a.needs | b.needs;
  r.ops.insert(b.ops.begin(), b.ops.end());
  return r;
}

}  // namespace stylc
