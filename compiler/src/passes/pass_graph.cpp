#include "passes/pass_graph.h"

#include "analysis/requirements.h"
#include "passes/forward_inputs.h"
#include "passes/resources.h"

namespace stylc {

namespace {

// What each pass needs when the style is deferred; forward mode starts from it.
PassRequirements deferred_requirements(const ir::Module& m) {
  PassRequirements r;
  r.style = analyze(m);
  if (!m.passes.has_lic()) {
    r.all = r.style;
    return r;
  }
  // The pre-pass evaluates the guides, and the smeared noises at the model-space position.
  std::vector<ir::NodeId> guides;
  for (const PrepassChannel& c : m.passes.channels)
    if (c.kind == PrepassChannel::Kind::Node) guides.push_back(c.node);
  r.prepass = analyze_nodes(m, guides);
  // Depth for the surface key.
  r.prepass.gbuffer.insert(GBuffer::Depth);
  for (const LicPass& l : m.passes.lics) {
    r.prepass.gbuffer.insert(GBuffer::Position);
    r.prepass.noises.push_back(l.noise);
  }
  // The field and LIC passes read coverage, the tangents for tangent fields, and depth (streaks
  // stop at jumps) from the pre-pass's surface key.
  for (const LicPass& l : m.passes.lics)
    if (m.noises[l.noise].lic->field == Lic::Field::Tangent) r.lic.gbuffer.insert(GBuffer::Tangent);
  r.all = merge(merge(r.style, r.prepass), r.lic);
  return r;
}

// Forward: the material samples only what lies at other pixels or behind the surface; the
// prepasses draw that and everything the LIC passes read, which becomes the style's G-buffer.
void plan_forward(const ir::Module& m, PassRequirements& r) {
  r.material = r.style;
  r.material.gbuffer = material_images(m, r.style);
  r.surface = r.material.gbuffer;
  if (m.passes.has_lic()) {
    r.surface.insert(GBuffer::Normal);  // coverage
    r.surface.insert(r.prepass.gbuffer.begin(), r.prepass.gbuffer.end());
    r.surface.insert(r.lic.gbuffer.begin(), r.lic.gbuffer.end());
  }
  r.back_surface = r.surface.erase(GBuffer::BackDepth) > 0;
  r.all.gbuffer = r.surface;
  if (r.back_surface) r.all.gbuffer.insert(GBuffer::BackDepth);
  // The derivative estimate of curvature is per pixel, and with no image to measure, the image
  // height comes as a uniform.
  if (r.style.ops.count(ir::Op::Curvature) && m.quality.curvature_estimator == Quality::CurvatureEstimator::Derivatives)
    r.all.viewport = r.style.viewport = r.material.viewport = true;
}

}  // namespace

PassRequirements pass_requirements(const ir::Module& m, ShadingMode mode) {
  PassRequirements r = deferred_requirements(m);
  if (mode == ShadingMode::Forward) plan_forward(m, r);
  return r;
}

std::vector<PassArtifact> plan_passes(const ir::Module& m, const PassRequirements& req, bool has_atlas, ShadingMode mode) {
  std::vector<PassArtifact> out;
  const PassLayout& layout = m.passes;
  const bool forward = mode == ShadingMode::Forward;
  auto surface = [&](const char* name, std::vector<GBuffer> channels, bool back) {
    PassArtifact s;
    s.kind = "surface";
    s.name = name;
    s.mesh = true;
    s.channels = std::move(channels);
    s.back_faces = back;
    for (GBuffer g : s.channels) s.outputs.push_back({gbuffer_name(g), gbuffer_format(g)});
    s.varyings = surface_varyings(s.channels);
    out.push_back(std::move(s));
  };
  if (forward && !req.surface.empty()) surface("surface", {req.surface.begin(), req.surface.end()}, false);
  if (forward && req.back_surface) surface("back", {GBuffer::BackDepth}, true);
  if (layout.has_lic()) {
    PassArtifact pre;
    pre.kind = "prepass";
    pre.name = "pre";
    pre.resources = plan_resources(m, req.all, req.prepass, has_atlas);
    for (int a = 0; a < layout.attachments(); ++a) pre.outputs.push_back({"pre" + std::to_string(a), "rgba32f"});
    out.push_back(std::move(pre));
    for (size_t i = 0; i < layout.fields.size(); ++i) {
      const FieldPass& f = layout.fields[i];
      PassArtifact field;
      field.kind = "field";
      field.name = "field" + std::to_string(i);
      field.index = static_cast<int>(i);
      field.resources = plan_field_resources(f.guide_channel >= 0 ? f.guide_channel / 4 : -1);
      field.outputs.push_back({field.name, "rgba32f"});
      field.half_resolution = true;
      out.push_back(std::move(field));
    }
    for (size_t i = 0; i < layout.lics.size(); ++i) {
      const LicPass& l = layout.lics[i];
      PassArtifact lic;
      lic.kind = "lic";
      lic.name = "lic" + std::to_string(i);
      lic.index = static_cast<int>(i);
      lic.resources = plan_lic_resources(l.noise_channel / 4, l.guide_channel >= 0 ? l.guide_channel / 4 : -1,
                                         m.noises[l.noise].lic->field == Lic::Field::Tangent, l.field);
      lic.outputs.push_back({lic.name, "rgba32f"});
      lic.half_resolution = m.quality.lic_resolution == Quality::LicResolution::Half;
      out.push_back(std::move(lic));
    }
  }
  PassArtifact style;
  style.kind = forward ? "material" : "style";
  style.name = style.kind;
  style.mesh = forward;
  style.resources = plan_resources(m, req.all, forward ? req.material : req.style, has_atlas, static_cast<int>(layout.lics.size()));
  if (forward) style.varyings = material_varyings(req.style);
  style.outputs.push_back({"color", "rgba8_unorm"});
  out.push_back(std::move(style));
  return out;
}

}  // namespace stylc
