#pragma once
// Generated styles that hit a stylc bug already found and reported (each one has a minimized
// case in regressions/ marked `# known-bug:`). The fixed sample and the long run skip them and
// count them, so `make test` stays green until the bug is fixed; then the entry goes.
#include <optional>
#include <string>

#include "style_model.h"

namespace stylegen {

// The bug's one-line description when `style` hits a known bug.
std::optional<std::string> known_bug(const StyleModel& style);

}  // namespace stylegen
