#include "stylrun/style_renderer.h"

#include <cmath>
#include <cstring>

#include "stylrun/error.h"

namespace stylrun {

std::map<std::string, glm::vec3> world_lights(const StylePlan& plan, const ViewSettings& view) {
  std::map<std::string, glm::vec3> out;
  const float a = glm::radians(view.light_orbit_deg);
  for (const UniformMember& m : plan.uniforms) {
    if (m.semantic != "light") continue;
    auto it = view.light_overrides.find(m.light);
    glm::vec3 d = it != view.light_overrides.end() ? it->second : m.world_direction;
    // About +Y, turning +Z toward +X like an azimuth.
    d = {std::cos(a) * d.x + std::sin(a) * d.z, d.y, -std::sin(a) * d.x + std::cos(a) * d.z};
    out[m.light] = glm::normalize(d);
  }
  return out;
}

StyleRenderer::StyleRenderer(const Context& ctx, const StylePlan& plan, VkExtent2D extent)
    : ctx_(ctx), plan_(plan), gbuffer_(ctx, plan.gbuffer, extent), uniform_bytes_(plan.uniform_size) {
  if (plan.atlas_binding) atlas_.emplace(GpuImage::texture(ctx, plan.atlas, plan.atlas_format));
  FullscreenPassDesc desc;
  desc.name = "style '" + plan.name + "'";
  desc.fragment_spirv = plan.fragment_spirv;
  desc.bindings = bindings(uniform_bytes_);
  desc.outputs = {VK_FORMAT_R32G32B32A32_SFLOAT};
  desc.extent = extent;
  pass_ = std::make_unique<FullscreenPass>(ctx, desc);
}

StyleRenderer::~StyleRenderer() = default;

std::vector<PassBinding> StyleRenderer::bindings(const std::vector<std::byte>& uniforms) const {
  std::vector<PassBinding> out;
  if (plan_.uniform_binding) out.push_back(UniformBinding{*plan_.uniform_binding, uniforms});
  for (const auto& [binding, channel] : plan_.gbuffer_bindings) out.push_back(ImageBinding{binding, &gbuffer_.image(channel)});
  if (plan_.atlas_binding) out.push_back(ImageBinding{*plan_.atlas_binding, &*atlas_});
  return out;
}

FrameUniforms StyleRenderer::render(const GpuMesh& mesh, const BoundingSphere& bounds, const ViewSettings& view) {
  const VkExtent2D e = gbuffer_.extent();
  FrameUniforms u;
  u.camera = orbit_camera(view.orbit, bounds, static_cast<float>(e.width) / static_cast<float>(e.height));
  u.view = u.camera.view_uniform();
  const auto lights = world_lights(plan_, view);
  for (const UniformMember& m : plan_.uniforms) {
    float v[4] = {0, 0, 0, 0};
    if (m.semantic == "light") {
      const glm::vec3 d = u.camera.to_view_direction(lights.at(m.light));
      u.lights[m.light] = {d, m.intensity};
      std::memcpy(v, &u.lights[m.light], sizeof v);
    } else if (m.semantic == "view") {
      std::memcpy(v, &u.view, sizeof v);
    } else {
      u.params[m.param] = m.default_value;
      v[0] = m.default_value;
    }
    std::memcpy(uniform_bytes_.data() + m.offset, v, m.size);
  }
  if (plan_.uniform_binding) pass_->set_uniform(*plan_.uniform_binding, uniform_bytes_);
  gbuffer_ms_ = gbuffer_.render(mesh, u.camera);
  // lavapipe shades masked-off pixels at full cost: draw only where the object can be.
  scissor_ = screen_bounds(u.camera, bounds, e.width, e.height);
  style_ms_ = pass_->run(scissor_);
  return u;
}

std::optional<double> StyleRenderer::rerun_style() { return pass_->run(scissor_); }

FloatImage StyleRenderer::run_with(const std::vector<uint32_t>& spirv, const std::string& name) {
  FullscreenPassDesc desc;
  desc.name = name;
  desc.fragment_spirv = spirv;
  desc.bindings = bindings(uniform_bytes_);
  desc.outputs = {VK_FORMAT_R32G32B32A32_SFLOAT};
  desc.extent = gbuffer_.extent();
  FullscreenPass pass(ctx_, desc);
  pass.run(scissor_);
  return pass.read_back();
}

}  // namespace stylrun
