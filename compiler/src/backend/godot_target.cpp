// --target godot: a Godot 3 spatial shader (GLES3), the forward material drawn as a Godot
// material. Godot 3 draws one shader per material and pass, with no G-buffer and no prepass of
// ours, so the style must need none (the driver refuses stencil curvature, thickness and LIC
// with a located error, passes/forward_inputs.cpp). The checked SPIR-V is flattened (one
// function, no structs, constants frozen), cross-compiled to GLSL ES 3.00, checked by glslang,
// then rewritten in Godot's dialect (godot_dialect.cpp).
#include "backend/cross_compile.h"
#include "backend/godot_dialect.h"
#include "backend/target.h"
#include "passes/varyings.h"
#include "stylc/spirv.h"

namespace stylc {
namespace {

class GodotTarget final : public Backend {
 public:
  std::string_view name() const override { return "godot"; }
  std::string_view extension() const override { return ".shader"; }
  bool material_only() const override { return true; }
  // Godot calls fragment(); the style is stylc_fragment(), which it calls.
  std::string_view entry_point() const override { return "fragment"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string& error) const override {
    // FRAGCOORD is gl_FragCoord in Godot 3's GLES3 renderer: rows start at the bottom, as in OpenGL.
    std::string log;
    auto flat = flatten_spirv(pass.spirv, {{0u, "-1"}}, log);
    if (!flat) {
      error = "cannot flatten the SPIR-V: " + log;
      return false;
    }
    PassArtifact flattened = pass;
    flattened.spirv = std::move(*flat);
    std::string essl;
    if (!cross_compile(flattened, CrossTarget{CrossTarget::Language::glsl, 300, true}, essl, error)) return false;
    if (error = check_gl_fragment(essl, 300, true); !error.empty()) return false;
    GodotShaderInput in{essl, pass.resources.uniforms ? &pass.resources.uniforms->layout : nullptr};
    file = to_godot_shader(in, error);
    return !file.empty();
  }
  // Godot binds every uniform and sampler by its name (ShaderMaterial.set_shader_param): the
  // manifest's names are the whole table.
  BindingSlot slot(const Binding&) const override { return {}; }
  std::vector<std::pair<std::string, std::string>> varying_slot(int location) const override {
    for (VaryingId id : {VaryingId::Normal, VaryingId::Tangent, VaryingId::ModelPosition, VaryingId::ViewPosition,
                         VaryingId::MeanCurvature})
      if (varying(id).location == location) return {{"godot", godot_varying_source(varying(id).name)}};
    return {};
  }
};

}  // namespace

const Backend& godot_target() {
  static const GodotTarget target;
  return target;
}

}  // namespace stylc
