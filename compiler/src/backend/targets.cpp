// The target registry: adding a target is its file and one line here.
#include "backend/target.h"

namespace stylc {

const Backend& glsl_target();
const Backend& spirv_target();

const std::vector<const Backend*>& backends() {
  static const std::vector<const Backend*> all = {&glsl_target(), &spirv_target()};
  return all;
}

const Backend* find_backend(std::string_view name) {
  for (const Backend* b : backends())
    if (b->name() == name) return b;
  return nullptr;
}

}  // namespace stylc
