// --target spirv: the validated (with -O optimized) SPIR-V binary, little-endian words.
#include "backend/vulkan_binding.h"

namespace stylc {
namespace {

class SpirvTarget final : public Backend {
 public:
  std::string_view name() const override { return "spirv"; }
  std::string_view extension() const override { return ".spv"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string&) const override {
    file.assign(reinterpret_cast<const char*>(pass.spirv.data()), pass.spirv.size() * sizeof(uint32_t));
    return true;
  }
  BindingSlot slot(const Binding& b) const override { return vulkan_slot(b); }
};

}  // namespace

const Backend& spirv_target() {
  static const SpirvTarget target;
  return target;
}

}  // namespace stylc
