// One entry per row of the op table. A new operation goes here first: the checklist test then
// names each file that does not know it yet (docs/compiler.md, "Adding an op").
#include "op_spellings.h"

namespace ops_checklist {
namespace {

constexpr const char* kLight = "lights: { key: { direction: [0.3, 0.5, 0.8] } }\n";
constexpr const char* kMap = "maps: { m: { stops: [[0, 0], [0.5, 0.2], [1, 1]] } }\n";
constexpr const char* kNoise = "noise: { n: { type: gradient, frequency: 3 } }\n";
constexpr const char* kLicNoise =
    "noise: { s: { type: gradient, frequency: 12, lic: { field: gradient, length: 6 } } }\n";
constexpr const char* kBehavior = "/definitions/layer/properties/behavior/description";

}  // namespace

const std::vector<OpSpelling>& op_spellings() {
  static const std::vector<OpSpelling> spellings = {
      // op, defs, behavior, docs term, schema pointer, schema term, fuzz token[, layer keys]
      {"const", "", "0.25", "A number is a constant behavior", "/definitions/layer/properties/behavior/oneOf/1",
       nullptr, "-0"},
      {"diffuse", kLight, "diffuse(key)", "`diffuse(L)`", kBehavior, "diffuse(L)", "diffuse("},
      {"specular", kLight, "specular(key)", "`specular(L)`", kBehavior, "specular(L)", "specular("},
      {"silhouette", "", "silhouette", "`silhouette`", kBehavior, "silhouette", "silhouette("},
      {"curvature", "", "curvature", "`curvature`", kBehavior, "curvature", "curvature("},
      {"thickness", "", "thickness", "`thickness`", kBehavior, "thickness", "thickness("},
      {"noise", kNoise, "texture(silhouette, n)", "`texture(a, N)`", kBehavior, "texture(a, N)", "texture("},
      {"multiply", "", "silhouette * thickness", "`multiply(a, b, ...)`, `a * b`", kBehavior,
       "multiply(a, ...) or a * b", "multiply("},
      {"screen", "", "screen(silhouette, thickness)", "`screen(a, b, ...)`", kBehavior, "screen(a, ...)", "screen("},
      {"invert", "", "invert(silhouette)", "`invert(a)`", kBehavior, "invert(a)", "invert("},
      {"map", kMap, "map(silhouette, m)", "`map(a, M)`", kBehavior, "map(a, M)", "map("},
      {"offset", kNoise, "offset(silhouette, n, 0.5)", "`offset(a, N, scale)`", kBehavior, "offset(a, N, scale",
       "offset("},
      {"lic", kLicNoise, "texture(silhouette, s)", "| `lic` |", "/definitions/noise/properties/lic", nullptr, "lic:"},
      // At 1080 lines, 100 pixels are about 4 of the checks' 40-line sphere (the default 8, a third
      // of one, would make contour 1 everywhere but on the contour pixels); 128 about 5.
      {"contour", "params: { contour_width: 100 }\n", "contour", "| `contour` |", kBehavior, "contour", "contour("},
      {"outside", "", "outside", "| `outside` |", kBehavior, "outside (only in a layer with extend)", "outside(",
       "extend: 128"},
      {"sculpt", "", "sculpt", "| `sculpt` |", kBehavior, "sculpt", "sculpt("},
      {"shadow", kLight, "shadow(key)", "`shadow(L)`", kBehavior, "shadow(L)", "shadow("},
  };
  return spellings;
}

}  // namespace ops_checklist
