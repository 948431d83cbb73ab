// --target glsl330: GLSL 330 core for OpenGL 3.3, cross-compiled from the checked SPIR-V and
// checked again by glslang as an OpenGL driver would read it.
#include "backend/cross_compile.h"
#include "backend/gl_binding.h"
#include "stylc/spirv.h"

namespace stylc {
namespace {

class Glsl330Target final : public Backend {
 public:
  std::string_view name() const override { return "glsl330"; }
  std::string_view extension() const override { return ".frag"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string& error) const override {
    CrossTarget t{CrossTarget::Language::glsl, 330, false};
    t.rows_down = -1;  // OpenGL: row 0 is the bottom, gl_FragCoord starts bottom-left
    if (!cross_compile(pass, t, file, error)) return false;
    error = check_gl_fragment(file, 330, false);
    return error.empty();
  }
  BindingSlot slot(const Binding& b) const override { return gl_slot(b); }
};

}  // namespace

const Backend& glsl330_target() {
  static const Glsl330Target target;
  return target;
}

}  // namespace stylc
