// The fitted stack as a style file. Nothing from the inputs reaches the YAML but light names,
// which sample.cpp has checked against the format's identifier rule, and numbers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "stylfit/fit.h"

namespace stylfit {
namespace {

std::string num(double v) {
  if (std::abs(v) < 5e-7) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Banded maps are looked up at the nearest texel: 4096 texels put each band edge within 1/8190
// of where it was fitted (the default 256 would move it by up to 1/510). Between bands of very
// different colours that matters: at 1024 texels, the half-texel shift of an edge alone cost
// 2 dB on the teapot.
constexpr int kBandedResolution = 4096;

}  // namespace

std::string style_text(const FitResult& fit, const std::vector<Sample>& samples, const std::string& name) {
  std::ostringstream y;
  y << "# Inferred by stylfit from " << samples.size() << " painted sample" << (samples.size() > 1 ? "s" : "") << ".\n";
  y << "stylc: 1\n";
  std::string safe;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') safe += c;
  y << "name: \"" << (safe.empty() ? "stylfit" : safe) << "\"\n";
  y << "description: \"inferred by stylfit from painted samples (RR-9225 sec. 10.4)\"\n";
  const SampleView& v = samples[0].view;
  if (!v.lights.empty()) {
    y << "lights:\n";
    for (const SampleLight& l : v.lights) {
      const glm::vec3 d = world_direction(v, l.view_direction);
      y << "  " << l.name << ": { direction: [" << num(d.x) << ", " << num(d.y) << ", " << num(d.z)
        << "], intensity: " << num(l.intensity) << " }\n";
    }
  }
  const Selection& s = fit.selection;
  if (s.params != kNoParams) {
    y << "params:\n";
    for (size_t p = 0; p < s.params.size(); ++p)
      if (s.params[p] >= 0)
        y << "  " << stylc::kParamTable[p].name << ": " << num(fit.candidates.param_values[p][s.params[p]]) << "\n";
  }
  y << "maps:\n";
  for (size_t j = 0; j < s.layers.size(); ++j) {
    const FittedLayer& l = s.layers[j];
    std::vector<std::array<double, 4>> colors;
    for (size_t k = 0; k < l.map.positions.size(); ++k) {
      // A band's colour is read inside it (its start may sit on the previous band's edge).
      const double t = l.map.banded && k + 1 < l.map.positions.size()
                           ? 0.5 * (l.map.positions[k] + l.map.positions[k + 1])
                           : l.map.banded ? 1.0 : l.map.positions[k];
      colors.push_back(layer_color(l, t));
    }
    // A transparent stop takes the colour of the nearest visible one: maps interpolate straight
    // colour, and black under alpha 0 would darken the ramp toward it.
    for (size_t k = 0; k < colors.size(); ++k) {
      if (colors[k][3] >= 1e-3) continue;
      for (size_t d = 1; d < colors.size(); ++d) {
        const size_t a = k >= d ? k - d : colors.size(), b = k + d;
        const size_t from = a < colors.size() && colors[a][3] >= 1e-3 ? a : b < colors.size() && colors[b][3] >= 1e-3 ? b : colors.size();
        if (from < colors.size()) {
          for (int c = 0; c < 3; ++c) colors[k][c] = colors[from][c];
          break;
        }
      }
    }
    y << "  layer" << j + 1 << "_colors:\n    stops:\n";
    double last = 0;
    for (size_t k = 0; k < colors.size(); ++k) {
      const double p = std::clamp(std::max(last, k == 0 ? 0.0 : l.map.positions[k]), 0.0, 1.0);
      last = p;
      y << "      - [" << num(p) << ", [" << num(colors[k][0]) << ", " << num(colors[k][1]) << ", " << num(colors[k][2])
        << ", " << num(colors[k][3]) << "]]\n";
    }
    y << "    interpolation: " << (l.map.banded ? "constant" : "linear") << "\n";
    if (l.map.banded) y << "    resolution: " << kBandedResolution << "\n";
  }
  std::set<std::string> masks;
  for (const FittedLayer& l : s.layers) masks.insert(fit.candidates.list[l.candidate].maps.begin(), fit.candidates.list[l.candidate].maps.end());
  for (const MaskMap& m : mask_maps())
    if (masks.count(m.name)) y << "  " << m.name << ": " << m.yaml << "\n";
  y << "layers:\n";
  for (size_t j = 0; j < s.layers.size(); ++j) {
    const FittedLayer& l = s.layers[j];
    y << "  - name: layer" << j + 1 << "\n";
    y << "    behavior: \"" << fit.candidates.list[l.candidate].behavior << "\"\n";
    y << "    color_map: layer" << j + 1 << "_colors\n";
    if (j > 0) y << "    blend: " << blend_name(l.blend) << "\n";
  }
  return y.str();
}

}  // namespace stylfit
