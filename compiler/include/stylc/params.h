#pragma once
// The style parameters (`params:`), one row each. Every stage that reads, writes or packs a param
// walks this table instead of naming params itself: the resolver, lowering (so the IR, the
// uniform block and the manifest), the uniform packers, stylfit, the style generator; the
// independent reference and the JSON schema keep their own lists, which tests compare with it
// (docs/compiler.md, "Adding a param"). A param becomes one float member of the uniform block
// named after it (`u.<name>` in the templates, the manifest member's `name` and `param`).
#include <cstddef>
#include <iterator>
#include <optional>
#include <string_view>

namespace stylc {

struct ParamInfo {
  const char* name;  // the key under `params:`, the uniform member, the manifest's "param"
  double default_value;
  double lo, hi;     // the accepted values: [lo, hi], or (lo, hi] when lo_open
  bool lo_open;
  const char* doc;   // one line: what the value does (docs/style-format.md, the schema's description)
};

// In the order of the IR's `param` lines and of the uniform block's param members: append only,
// or every style's IR and manifest change.
inline constexpr ParamInfo kParamTable[] = {
    {"curvature_scale", 1, 0, 1e9, true,
     "s in curvature = 0.5 (1 + tanh(s kappa)): larger values make small curvatures count more"},
    {"thickness_range", 1, 0, 1e9, true,
     "view-space distance that maps to thickness = 1, in scene units (about the depth of the object's thick parts)"},
    {"contour_width", 8, 0, 256, true, "distance from a contour, in pixels at 1080 lines, that maps to contour = 1"},
};
inline constexpr size_t kParamCount = std::size(kParamTable);

constexpr std::optional<size_t> find_param_index(std::string_view name) {
  for (size_t i = 0; i < kParamCount; ++i)
    if (name == kParamTable[i].name) return i;
  return std::nullopt;
}

// For code that implements one param's meaning (an evaluator's formula): an unknown name does not
// compile.
consteval size_t param_index(std::string_view name) { return find_param_index(name).value(); }

}  // namespace stylc
