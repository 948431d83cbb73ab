#include <algorithm>

#include "passes/distance_passes.h"
#include "passes/lic_passes.h"
#include "passes/screen_pass_kind.h"

namespace stylc {

// The one list of screen pass kinds, in the order their passes run.
const std::vector<ScreenPassKind>& screen_pass_kinds() {
  static const std::vector<ScreenPassKind> kinds{lic_pass_kind(), distance_pass_kind()};
  return kinds;
}

std::vector<std::string> screen_pass_kind_names() {
  std::vector<std::string> out;
  for (const ScreenPassKind& k : screen_pass_kinds()) out.push_back(k.name);
  return out;
}

const ScreenPassKind* screen_pass_kind_of_role(const std::string& role) {
  for (const ScreenPassKind& k : screen_pass_kinds())
    if (std::find(k.roles.begin(), k.roles.end(), role) != k.roles.end()) return &k;
  return nullptr;
}

bool has_screen_passes(const PassLayout& layout) {
  for (const ScreenPassKind& k : screen_pass_kinds())
    if (k.has_work(layout)) return true;
  return false;
}

}  // namespace stylc
