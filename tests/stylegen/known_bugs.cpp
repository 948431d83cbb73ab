#include "known_bugs.h"

namespace stylegen {

std::optional<std::string> known_bug(const StyleModel& style) {
  // The compiler drops disabled layers and layers at opacity 0; with none left it emits GLSL
  // that does not compile.
  bool any_visible = false;
  for (const Layer& l : style.layers) any_visible = any_visible || (l.enabled.value_or(true) && l.opacity.value_or(1) > 0);
  if (!any_visible)
    return "no layer enabled with opacity > 0: internal compiler error (regressions/no-visible-layer.yaml)";
  return std::nullopt;
}

}  // namespace stylegen
