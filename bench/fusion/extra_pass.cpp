#include "extra_pass.h"

#include <cstring>

#include "stylrun/error.h"

namespace stylbench {

using namespace stylrun;

ExtraPass::ExtraPass(const Context& ctx, const StylePlan& plan, const StyleRenderer& renderer,
                     std::vector<uint32_t> spirv, std::vector<ImageBinding> extra)
    : plan_(plan), uniform_bytes_(plan.uniform_size) {
  if (plan.passes.size() != 1) throw Error("style '" + plan.name + "': extra passes are for one-pass styles");
  const PassPlan& p = plan.passes.back();
  if (plan.atlas.width > 0) atlas_.emplace(GpuImage::texture(ctx, plan.atlas, plan.atlas_format));
  FullscreenPassDesc desc;
  desc.name = "bench pass of style '" + plan.name + "'";
  desc.fragment_spirv = spirv.empty() ? p.fragment_spirv : std::move(spirv);
  desc.extent = renderer.gbuffer().extent();
  for (const auto& [binding, resource] : p.inputs) {
    if (resource == "uniforms") {
      desc.bindings.push_back(UniformBinding{binding, uniform_bytes_});
      uniform_binding_ = binding;
    } else if (resource == "atlas") {
      desc.bindings.push_back(ImageBinding{binding, &*atlas_});
    } else if (resource.rfind("gbuffer:", 0) == 0) {
      desc.bindings.push_back(ImageBinding{binding, &renderer.gbuffer().image(parse_channel(resource.substr(8)))});
    } else {
      throw Error("style '" + plan.name + "': unsupported resource \"" + resource + "\"");
    }
  }
  for (const ImageBinding& b : extra) desc.bindings.push_back(b);
  pass_ = std::make_unique<FullscreenPass>(ctx, desc);
}

void ExtraPass::set_frame(const FrameUniforms& frame) {
  for (const UniformMember& m : plan_.uniforms) {
    float v[4] = {0, 0, 0, 0};
    if (m.semantic == "light") std::memcpy(v, &frame.lights.at(m.light), sizeof v);
    else if (m.semantic == "view") std::memcpy(v, &frame.view, sizeof v);
    else v[0] = m.default_value;
    std::memcpy(uniform_bytes_.data() + m.offset, v, m.size);
  }
  if (uniform_binding_) pass_->set_uniform(*uniform_binding_, uniform_bytes_);
}

}  // namespace stylbench
