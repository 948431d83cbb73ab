// --target hlsl: HLSL for Direct3D 12, shader model 6.0 (5.1 with --shader-model 5.1), cross-compiled from the checked SPIR-V
// and compiled back to SPIR-V by glslang's HLSL front end, then validated (there is no dxc or fxc
// on Debian). Registers follow the Vulkan binding numbers: the block in b<N>, each image in
// t<N> with its sampler in s<N>, all in space 0.
#include "backend/cross_compile.h"
#include "backend/target.h"
#include "stylc/spirv.h"

namespace stylc {
namespace {

class HlslTarget final : public Backend {
 public:
  std::string_view name() const override { return "hlsl"; }
  std::string_view extension() const override { return ".hlsl"; }
  bool emit(const PassArtifact& pass, const TargetOptions& options, std::string& file, std::string& error) const override {
    CrossTarget t;
    t.language = CrossTarget::Language::hlsl;
    t.hlsl_shader_model = options.hlsl_shader_model;
    if (!cross_compile(pass, t, file, error)) return false;
    error = check_hlsl_fragment(file);
    return error.empty();
  }
  std::string profile(const TargetOptions& o) const override {
    return "ps_" + std::to_string(o.hlsl_shader_model / 10) + "_" + std::to_string(o.hlsl_shader_model % 10);
  }
  // SPIRV-Cross names a fragment input at location N TEXCOORDN.
  std::vector<std::pair<std::string, std::string>> varying_slot(int location) const override {
    return {{"semantic", "TEXCOORD" + std::to_string(location)}};
  }
  BindingSlot slot(const Binding& b) const override {
    if (b.type == Binding::Type::UniformBuffer) return {{"register_b", b.binding}, {"space", 0}};
    return {{"register_t", b.binding}, {"register_s", b.binding}, {"space", 0}};
  }
};

}  // namespace

const Backend& hlsl_target() {
  static const HlslTarget target;
  return target;
}

}  // namespace stylc
