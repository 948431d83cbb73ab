#include "passes/lic_passes.h"

#include "analysis/requirements.h"
#include "emit/lic_writer.h"
#include "passes/partition.h"
#include "passes/pass_graph.h"
#include "passes/resources.h"

namespace stylc {

namespace {

void partition_lic(const ir::Module& m, const Requirements& style_pass, PassLayout& layout, Diagnostics& diags) {
  auto field = [&](int guide_channel) {
    for (size_t i = 0; i < layout.fields.size(); ++i)
      if (layout.fields[i].guide_channel == guide_channel) return static_cast<int>(i);
    layout.fields.push_back(FieldPass{guide_channel});
    return static_cast<int>(layout.fields.size() - 1);
  };
  for (ir::NodeId id : style_pass.lics) {
    const ir::Node& n = m.nodes[id];
    LicPass pass;
    pass.node = id;
    pass.noise = n.ref;
    pass.noise_channel = add_prepass_channel(layout, {PrepassChannel::Kind::Noise, n.ref, 0});
    if (!n.args.empty()) {
      if (!analyze_nodes(m, {n.args[0]}).lics.empty()) {
        auto& d = diags.error(n.span, "the expression smeared noise '" + m.noises[n.ref].name +
                                          "' follows contains a smeared noise itself");
        Diagnostics::note(d, n.span, "a lic field: gradient needs a guide without lic; use field: tangent or plain noise there");
        continue;
      }
      if (analyze_nodes(m, {n.args[0]}).needs & ir::kNeedDistance) {
        auto& d = diags.error(n.span, "the expression smeared noise '" + m.noises[n.ref].name +
                                          "' follows reads a distance to the contours, which the pre-pass runs before");
        Diagnostics::note(d, n.span, "perturb a behavior without contour, outside or sculpt, or use field: tangent");
        continue;
      }
      pass.guide_channel = add_prepass_channel(layout, {PrepassChannel::Kind::Node, -1, n.args[0]});
    }
    if (m.quality.lic_field == Quality::LicField::Half) pass.field = field(pass.guide_channel);
    layout.lics.push_back(pass);
  }
}

bool has_lic(const PassLayout& layout) { return layout.has_lic(); }

// The pre-pass evaluates the smeared noises at the model-space position; the field and LIC
// passes read coverage, the tangents for tangent fields, and depth (streaks stop at jumps) from
// the pre-pass's surface key.
void lic_requirements(const ir::Module& m, PassRequirements& r) {
  for (const LicPass& l : m.passes.lics) {
    r.prepass.gbuffer.insert(GBuffer::Position);
    r.prepass.noises.push_back(l.noise);
  }
  for (const LicPass& l : m.passes.lics)
    if (m.noises[l.noise].lic->field == Lic::Field::Tangent) r.screen.gbuffer.insert(GBuffer::Tangent);
}

int attachment(int channel) { return channel >= 0 ? channel / 4 : -1; }

// A LIC pass's inputs: the pre-pass images holding its noise and its guide, then the G-buffer.
// With a field pass it reads its directions from that instead (no guide, no tangents).
ResourcePlan lic_resources(const LicPass& l, bool tangent_field) {
  ResourcePlan plan;
  add_image(plan, "stylc_lic_noise", "pass:pre" + std::to_string(attachment(l.noise_channel)), "rgba32f");
  if (l.field >= 0) add_image(plan, "stylc_field", "pass:field" + std::to_string(l.field), "rgba32f");
  else if (l.guide_channel >= 0)
    add_image(plan, "stylc_lic_guide", "pass:pre" + std::to_string(attachment(l.guide_channel)), "rgba32f");
  add_image(plan, "g_normal", "gbuffer:normal", gbuffer_format(GBuffer::Normal));
  if (tangent_field && l.field < 0) add_image(plan, "g_tangent", "gbuffer:tangent", gbuffer_format(GBuffer::Tangent));
  return plan;
}

// A field pass's inputs: the pre-pass image holding its guide, coverage and depth; or coverage
// and the tangents.
ResourcePlan field_resources(const FieldPass& f) {
  ResourcePlan plan;
  if (f.guide_channel >= 0)
    add_image(plan, "stylc_lic_guide", "pass:pre" + std::to_string(attachment(f.guide_channel)), "rgba32f");
  add_image(plan, "g_normal", "gbuffer:normal", gbuffer_format(GBuffer::Normal));
  if (f.guide_channel < 0) add_image(plan, "g_tangent", "gbuffer:tangent", gbuffer_format(GBuffer::Tangent));
  return plan;
}

void plan_lic(const ir::Module& m, std::vector<PassArtifact>& out) {
  const PassLayout& layout = m.passes;
  for (size_t i = 0; i < layout.fields.size(); ++i) {
    PassArtifact field;
    field.kind = "field";
    field.name = "field" + std::to_string(i);
    field.index = static_cast<int>(i);
    field.resources = field_resources(layout.fields[i]);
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
    lic.resources = lic_resources(l, m.noises[l.noise].lic->field == Lic::Field::Tangent);
    lic.outputs.push_back({lic.name, "rgba32f"});
    lic.half_resolution = m.quality.lic_resolution == Quality::LicResolution::Half;
    out.push_back(std::move(lic));
  }
}

// The style pass's Lic nodes read g_lic0, g_lic1, ... (the op's template, lic_read).
std::vector<ScreenImage> lic_style_images(const ir::Module& m) {
  std::vector<ScreenImage> out;
  for (size_t i = 0; i < m.passes.lics.size(); ++i)
    out.push_back({"g_lic" + std::to_string(i), "pass:lic" + std::to_string(i), "rgba32f"});
  return out;
}

std::string write_lic_pass(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                           const TemplateLibrary& templates) {
  if (pass.kind == "field")
    return write_field_glsl(FieldInput{m, m.passes.fields[pass.index], pass.resources, source_name, templates});
  return write_lic_glsl(LicInput{m, m.passes.lics[pass.index], pass.resources, source_name, templates});
}

bool reads_lic(const Requirements& r) { return !r.lics.empty(); }

}  // namespace

ScreenPassKind lic_pass_kind() {
  return {"lic",
          {"field", "lic"},
          partition_lic,
          has_lic,
          lic_requirements,
          plan_lic,
          lic_style_images,
          write_lic_pass,
          reads_lic,
          "smears noise by line integral convolution, which runs in full-screen passes over a G-buffer: as a forward "
          "material it needs a G-buffer prepass",
          "runtime/reference/reference_evaluator.cpp",
          "tests/independent/lic_reference.h"};
}

}  // namespace stylc
