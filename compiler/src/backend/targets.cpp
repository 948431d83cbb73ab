// The target registry: adding a target is its file and one line here.
#include "backend/target.h"

namespace stylc {

const Backend& glsl_target();
const Backend& spirv_target();
const Backend& glsl330_target();
const Backend& essl300_target();
const Backend& hlsl_target();
const Backend& msl_target();
const Backend& godot_target();

const std::vector<const Backend*>& backends() {
  static const std::vector<const Backend*> all = {&glsl_target(),    &spirv_target(), &glsl330_target(),
                                                  &essl300_target(), &hlsl_target(),  &msl_target(), &godot_target()};
  return all;
}

const Backend* find_backend(std::string_view name) {
  for (const Backend* b : backends())
    if (b->name() == name) return b;
  return nullptr;
}

}  // namespace stylc
