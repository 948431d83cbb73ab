#include "known_bugs.h"

namespace stylegen {

std::optional<std::string> known_bug(const StyleModel&) {
  // None open. (A style with no visible layer hit an internal compiler error until bc66bad;
  // regressions/no-visible-layer.yaml keeps it fixed.)
  return std::nullopt;
}

}  // namespace stylegen
