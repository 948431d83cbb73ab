#include "passes/pass_graph.h"

#include "analysis/requirements.h"
#include "passes/forward_inputs.h"
#include "passes/resources.h"
#include "passes/screen_pass_kind.h"
#include "passes/shadow_passes.h"

namespace stylc {

namespace {

// What each pass needs when the style is deferred; forward mode starts from it.
PassRequirements deferred_requirements(const ir::Module& m) {
  PassRequirements r;
  r.style = analyze(m);
  if (!has_screen_passes(m.passes)) {
    r.all = r.style;
    return r;
  }
  // The pre-pass evaluates the guides, and depth for the surface key; each kind adds its own.
  if (!m.passes.channels.empty()) {
    std::vector<ir::NodeId> guides;
    for (const PrepassChannel& c : m.passes.channels)
      if (c.kind == PrepassChannel::Kind::Node) guides.push_back(c.node);
    r.prepass = analyze_nodes(m, guides);
    r.prepass.gbuffer.insert(GBuffer::Depth);
  }
  for (const ScreenPassKind& kind : screen_pass_kinds())
    if (kind.has_work(m.passes)) kind.requirements(m, r);
  r.all = merge(merge(r.style, r.prepass), r.screen);
  return r;
}

// Forward: the material samples only what lies at other pixels or behind the surface; the
// prepasses draw that and everything the pre-pass and the screen passes read, which becomes the
// style's G-buffer.
void plan_forward(const ir::Module& m, PassRequirements& r) {
  r.material = r.style;
  r.material.gbuffer = material_images(m, r.style);
  r.surface = r.material.gbuffer;
  if (has_screen_passes(m.passes)) {
    r.surface.insert(GBuffer::Normal);  // coverage
    r.surface.insert(r.prepass.gbuffer.begin(), r.prepass.gbuffer.end());
    r.surface.insert(r.screen.gbuffer.begin(), r.screen.gbuffer.end());
  }
  r.back_surface = r.surface.erase(GBuffer::BackDepth) > 0;
  r.all.gbuffer = r.surface;
  if (r.back_surface) r.all.gbuffer.insert(GBuffer::BackDepth);
  // The derivative estimate of curvature is per pixel, and with no image to measure, the image
  // height comes as a uniform.
  if (r.style.ops.count(ir::Op::Curvature) && m.quality.curvature_estimator == Quality::CurvatureEstimator::Derivatives)
    r.all.viewport = r.style.viewport = r.material.viewport = true;
  // A half-resolution LIC image pairs rows from the top: the material reads the height too.
  if (!m.passes.lics.empty() && m.quality.lic_resolution == Quality::LicResolution::Half)
    r.all.viewport = r.style.viewport = r.material.viewport = true;
  // Distances are in pixels at 1080 lines: the material reads the image height from a uniform.
  if (m.passes.distance.contour) r.all.viewport = r.style.viewport = r.material.viewport = true;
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
  plan_shadow_passes(m, req.all, out);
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
  if (!layout.channels.empty()) {
    PassArtifact pre;
    pre.kind = "prepass";
    pre.name = "pre";
    pre.resources = plan_resources(m, req.all, req.prepass, has_atlas, shadow_images(req.prepass));
    for (int a = 0; a < layout.attachments(); ++a) pre.outputs.push_back({"pre" + std::to_string(a), "rgba32f"});
    out.push_back(std::move(pre));
  }
  std::vector<ScreenImage> screen_images;
  for (const ScreenPassKind& kind : screen_pass_kinds()) {
    if (!kind.has_work(layout)) continue;
    kind.plan(m, out);
    for (ScreenImage& image : kind.style_images(m)) screen_images.push_back(std::move(image));
  }
  for (ScreenImage& image : shadow_images(req.style)) screen_images.push_back(std::move(image));
  PassArtifact style;
  style.kind = forward ? "material" : "style";
  style.name = style.kind;
  style.mesh = forward;
  style.resources = plan_resources(m, req.all, forward ? req.material : req.style, has_atlas, screen_images);
  if (forward) style.varyings = material_varyings(req.style);
  style.outputs.push_back({"color", "rgba8_unorm"});
  out.push_back(std::move(style));
  return out;
}

}  // namespace stylc
