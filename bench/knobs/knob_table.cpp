#include "knob_table.h"

namespace bench {
namespace {

Knob values(const std::string& name, const std::string& trades, const std::vector<std::string>& vs) {
  Knob k{name, trades, {}};
  for (const auto& v : vs) k.settings.push_back({v, {name + "=" + v}});
  return k;
}

std::vector<Knob> make_table() {
  std::vector<Knob> t;
  Knob acos{"acos", "exact (the degree-7 fit, float32-accurate) against the driver's clamped acos and minimax sqrt(1-x) P_d(x) of degree d",
            {{"exact", {"acos=exact"}}, {"builtin", {"acos=builtin"}}}};
  for (int d = 1; d <= 7; ++d)
    acos.settings.push_back({"approx d=" + std::to_string(d), {"acos=approx", "acos_degree=" + std::to_string(d)}});
  t.push_back(acos);
  t.push_back(values("map_resolution", "texels per baked 1D map", {"16", "64", "256", "1024", "4096"}));
  t.push_back(values("atlas_format", "bits per atlas texel", {"unorm8", "unorm16", "float32"}));
  t.push_back(values("map_filter", "nearest or linear map lookups (auto: nearest for stepped maps)",
                     {"auto", "nearest", "linear"}));
  t.push_back(values("precision", "fp16 arithmetic where safe (positions, depth, noise stay 32-bit)", {"high", "medium"}));
  t.push_back(values("curvature_mapping", "exact logistic 0.5(1+tanh y) against a rational tanh", {"exact", "rational"}));
  t.push_back(values("curvature_stencil", "5-tap cross against 3x3 box of normal differences", {"cross", "box"}));
  t.push_back(values("curvature_estimator",
                     "the stencil of neighbouring normals, the 2x2 quad's screen-space derivatives (no neighbour image) "
                     "or the mesh's per-vertex mean curvature",
                     {"stencil", "derivatives", "mesh"}));
  t.push_back(values("curvature_width", "pixels between the centre and the differenced neighbours", {"1", "2"}));
  t.push_back(values("noise_octaves_max", "cap on fractal noise octaves", {"1", "2", "4", "8"}));
  t.push_back(values("noise_subpixel", "drop octaves finer than the pixel footprint", {"keep", "drop"}));
  t.push_back(values("lic_steps_scale", "LIC samples along each streamline (its length stays)", {"0.25", "0.5", "1", "2"}));
  t.push_back(values("lic_field", "LIC directions computed at every pixel or in a half-resolution field pass", {"full", "half"}));
  t.push_back(values("lic_resolution", "LIC filtered at every pixel or at a quarter of them, upsampled edge-aware", {"full", "half"}));
  return t;
}

}  // namespace

const std::vector<Knob>& knob_table() {
  static const std::vector<Knob> table = make_table();
  return table;
}

}  // namespace bench
