#include "passes/resources.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

namespace stylc {

const char* gbuffer_format(GBuffer g) {
  switch (g) {
    case GBuffer::Normal: return "rgba16f";
    case GBuffer::Depth: return "r32f";
    case GBuffer::Position: return "rgba32f";
    case GBuffer::Tangent: return "rgba16f";
    case GBuffer::BackDepth: return "r32f";
    case GBuffer::MeanCurvature: return "r32f";
  }
  return "?";
}

namespace {

// Style names may hold '-' and runs of '_'; GLSL identifiers may not hold '-', and reserve "__".
std::string identifier(const std::string& prefix, const std::string& name, std::set<std::string>& taken) {
  std::string id = prefix;
  for (char c : name) {
    char k = (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
    if (k == '_' && !id.empty() && id.back() == '_') continue;
    id += k;
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  std::string unique = id;
  for (int n = 2; taken.count(unique); ++n) unique = id + "_" + std::to_string(n);
  taken.insert(unique);
  return unique;
}

}  // namespace

ResourcePlan plan_resources(const ir::Module& module, const Requirements& req, const Requirements& pass, bool has_atlas,
                            const std::vector<ScreenImage>& screen_images) {
  ResourcePlan plan;
  plan.light_uniform.resize(module.lights.size());
  plan.shadow_uniform.resize(module.lights.size());
  std::vector<BlockMember> members;
  std::vector<UniformSemantic> semantics;
  std::set<std::string> taken;
  for (int li : req.lights) {
    const Light& l = module.lights[li];
    std::string name = identifier("light_", l.name, taken);
    members.push_back(BlockMember{name, GlslType::Vec4});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::Light;
    s.light = li;
    // With no camera yet, view space is world space: the default is the world direction.
    s.default_value = {l.direction[0], l.direction[1], l.direction[2], l.intensity};
    semantics.push_back(s);
    plan.light_uniform[li] = "u." + name;
  }
  for (int li : req.shadows) {
    std::string name = identifier("shadow_", module.lights[li].name, taken);
    members.push_back(BlockMember{name, GlslType::Mat4});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::ShadowMatrix;
    s.light = li;
    semantics.push_back(s);
    plan.shadow_uniform[li] = "u." + name;
  }
  if (req.view_vector || req.view_uniform) {
    members.push_back(BlockMember{"view", GlslType::Vec4});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::View;
    const double t = std::tan(30.0 * std::numbers::pi / 360.0);  // a 30 degree, square perspective camera
    s.default_value = {t, t, 0, 0};
    semantics.push_back(s);
  }
  if (req.viewport) {
    members.push_back(BlockMember{"viewport", GlslType::Vec4});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::Viewport;
    s.default_value = {512, 512, 0, 0};
    semantics.push_back(s);
  }
  bool object_space = false;
  for (int ni : req.noises) object_space = object_space || module.noises[ni].space != Noise::Space::Model;
  if (object_space) {
    members.push_back(BlockMember{"object", GlslType::Vec4});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::Object;
    s.default_value = {0, 0, 0, 1};  // the unit sphere: object space is model space
    semantics.push_back(s);
  }
  for (int pi : req.params) {
    const ir::Param& p = module.params[pi];
    members.push_back(BlockMember{p.name, GlslType::Float});
    UniformSemantic s;
    s.kind = UniformSemantic::Kind::Param;
    s.param = p.name;
    s.default_value = {p.value, 0, 0, 0};
    semantics.push_back(s);
  }

  int binding = 0;
  if (!members.empty()) {
    UniformBlock block;
    block.layout = layout_std140(std::move(members));
    block.semantics = std::move(semantics);
    block.binding = binding++;
    plan.bindings.push_back(Binding{0, block.binding, Binding::Type::UniformBuffer, "u", "uniforms", ""});
    plan.uniforms = std::move(block);
  }
  for (GBuffer g : pass.gbuffer) {
    plan.bindings.push_back(Binding{0, binding++, Binding::Type::CombinedImageSampler, std::string("g_") + gbuffer_name(g),
                                    std::string("gbuffer:") + gbuffer_name(g), gbuffer_format(g)});
  }
  if (has_atlas && !pass.maps.empty())
    plan.bindings.push_back(Binding{0, binding++, Binding::Type::CombinedImageSampler, "stylc_atlas", "atlas", ""});
  for (const ScreenImage& image : screen_images)
    plan.bindings.push_back(
        Binding{0, binding++, Binding::Type::CombinedImageSampler, image.glsl_name, image.resource, image.format});
  return plan;
}

void add_image(ResourcePlan& plan, const std::string& name, const std::string& resource, const std::string& format) {
  plan.bindings.push_back(Binding{0, static_cast<int>(plan.bindings.size()), Binding::Type::CombinedImageSampler, name,
                                  resource, format});
}

}  // namespace stylc
