// --target essl300: GLSL ES 3.00 for OpenGL ES 3.0 and WebGL2, cross-compiled from the checked
// SPIR-V with highp floats and ints by default (SPIRV-Cross's default is mediump), and checked
// again by glslang as an ES driver would read it.
#include "backend/cross_compile.h"
#include "backend/gl_binding.h"
#include "stylc/spirv.h"

namespace stylc {
namespace {

class Essl300Target final : public Backend {
 public:
  std::string_view name() const override { return "essl300"; }
  std::string_view extension() const override { return ".es.frag"; }
  bool emit(const PassArtifact& pass, const TargetOptions&, std::string& file, std::string& error) const override {
    CrossTarget t{CrossTarget::Language::glsl, 300, true};
    t.rows_down = -1;  // OpenGL: row 0 is the bottom, gl_FragCoord starts bottom-left
    if (!cross_compile(pass, t, file, error)) return false;
    error = check_gl_fragment(file, 300, true);
    return error.empty();
  }
  BindingSlot slot(const Binding& b) const override { return gl_slot(b); }
};

}  // namespace

const Backend& essl300_target() {
  static const Essl300Target target;
  return target;
}

}  // namespace stylc
