// --target glsl: the GLSL 450 source itself (Vulkan), as glslang checked it.
#include "backend/vulkan_binding.h"

namespace stylc {
namespace {

class GlslTarget final : public Backend {
 public:
  std::string_view name() const override { return "glsl"; }
  std::string_view extension() const override { return ".glsl"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string&) const override {
    file = pass.glsl;
    return true;
  }
  BindingSlot slot(const Binding& b) const override { return vulkan_slot(b); }
};

}  // namespace

const Backend& glsl_target() {
  static const GlslTarget target;
  return target;
}

}  // namespace stylc
