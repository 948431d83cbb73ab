// --target msl: Metal Shading Language 2.1, cross-compiled from the checked SPIR-V. Debian has no
// Metal compiler: the output is checked by golden files (compiler/tests/targets/), and
// docs/targets.md says so. Indices follow the Vulkan binding numbers: the block in
// [[buffer(N)]], each image in [[texture(N)]] with its sampler in [[sampler(N)]].
#include "backend/cross_compile.h"
#include "backend/target.h"

namespace stylc {
namespace {

class MslTarget final : public Backend {
 public:
  std::string_view name() const override { return "msl"; }
  std::string_view extension() const override { return ".metal"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string& error) const override {
    CrossTarget t;
    t.language = CrossTarget::Language::msl;
    t.msl_version = 20100;  // 2.1.0
    return cross_compile(pass, t, file, error);
  }
  // SPIRV-Cross renames main: it is reserved in Metal.
  std::string_view entry_point() const override { return "main0"; }
  // SPIRV-Cross gives a fragment input at location N the attribute [[user(locnN)]].
  std::vector<std::pair<std::string, std::string>> varying_slot(int location) const override {
    return {{"attribute", "user(locn" + std::to_string(location) + ")"}};
  }
  BindingSlot slot(const Binding& b) const override {
    if (b.type == Binding::Type::UniformBuffer) return {{"buffer", b.binding}};
    return {{"texture", b.binding}, {"sampler", b.binding}};
  }
};

}  // namespace

const Backend& msl_target() {
  static const MslTarget target;
  return target;
}

}  // namespace stylc
