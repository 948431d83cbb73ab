#include "stylfit/layers.h"

#include <algorithm>

namespace stylfit {

const char* blend_name(Blend b) {
  switch (b) {
    case Blend::base: return "normal";
    case Blend::normal: return "normal";
    case Blend::screen: return "screen";
    case Blend::multiply: return "multiply";
    case Blend::add: return "add";
    case Blend::overlay: return "overlay";
  }
  return "normal";
}

std::array<double, 4> layer_color(const FittedLayer& layer, double t) {
  const std::vector<double> u = layer.map.at(t);
  const auto clamp = [](double v) { return std::clamp(v, 0.0, 1.0); };
  switch (layer.blend) {
    case Blend::base:
    case Blend::screen:
    case Blend::add:
    case Blend::overlay: return {clamp(u[0]), clamp(u[1]), clamp(u[2]), 1};
    case Blend::multiply: return {clamp(1 - u[0]), clamp(1 - u[1]), clamp(1 - u[2]), 1};
    case Blend::normal: {
      const double a = clamp(u[0]);
      // Where the layer is (nearly) transparent its colour is unidentified: a c / a would blow up.
      if (a < 1e-3) return {0, 0, 0, a};
      return {clamp(u[1] / a), clamp(u[2] / a), clamp(u[3] / a), a};
    }
  }
  return {0, 0, 0, 1};
}

void blend_affine(Blend blend, const std::array<double, 4>& k, int c, double cb, double& A, double& B) {
  switch (blend) {
    case Blend::base: A = 0, B = k[c]; return;
    case Blend::normal: A = 1 - k[3], B = k[3] * k[c]; return;
    case Blend::screen: A = 1 - k[c], B = k[c]; return;
    case Blend::multiply: A = k[c], B = 0; return;
    case Blend::add:
      if (cb + k[c] < 1) A = 1, B = k[c];
      else A = 0, B = 1;
      return;
    case Blend::overlay:
      if (cb <= 0.5) A = 2 * k[c], B = 0;
      else A = 2 * (1 - k[c]), B = 2 * k[c] - 1;
      return;
  }
}

std::vector<float> composite(const std::vector<FittedLayer>& layers, const Observations& obs) {
  std::vector<float> out(obs.size() * 3, 0.0f);
  for (const FittedLayer& l : layers) {
    const std::vector<float>& t = obs.values[l.candidate];
    for (size_t k = 0; k < obs.size(); ++k) {
      const auto col = layer_color(l, t[k]);
      for (int c = 0; c < 3; ++c) {
        double A = 1, B = 0;
        blend_affine(l.blend, col, c, out[k * 3 + c], A, B);
        out[k * 3 + c] = static_cast<float>(A * out[k * 3 + c] + B);
      }
    }
  }
  return out;
}

MapData layer_data(const Observations& obs, size_t candidate, Blend blend, const std::vector<float>& below,
                   const std::vector<float>& above_a, const std::vector<float>& above_b) {
  MapData d;
  d.m = blend == Blend::normal ? 4 : 3;
  d.diagonal = blend != Blend::normal;  // (overlay's row is diagonal too: one unknown per channel)
  d.folds = obs.folds;
  d.t = obs.values[candidate];
  d.fold = obs.fold;
  d.y.resize(obs.size() * 3);
  d.r.assign(obs.size() * 3 * d.m, 0.0f);
  for (size_t k = 0; k < obs.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const size_t i = k * 3 + c;
      const double A = above_a.empty() ? 1.0 : above_a[i], B = above_b.empty() ? 0.0 : above_b[i];
      const double cb = blend == Blend::base ? 0.0 : below[i];
      float* r = &d.r[i * d.m];
      // y = P - B - A (the part of out that does not depend on u); r = A d(out)/du.
      d.y[i] = static_cast<float>(obs.paint[i] - B - A * cb);
      switch (blend) {
        case Blend::base: r[c] = static_cast<float>(A); break;
        case Blend::normal:
          r[0] = static_cast<float>(-A * cb);
          r[1 + c] = static_cast<float>(A);
          break;
        case Blend::screen: r[c] = static_cast<float>(A * (1 - cb)); break;
        case Blend::multiply: r[c] = static_cast<float>(-A * cb); break;
        case Blend::add: r[c] = static_cast<float>(A); break;
        case Blend::overlay:
          // out = 2 Cb c, or (2 Cb - 1) + 2 (1 - Cb) c: its constant part, not Cb, is in the target.
          d.y[i] = static_cast<float>(obs.paint[i] - B - A * (cb <= 0.5 ? 0.0 : 2 * cb - 1));
          r[c] = static_cast<float>(A * 2 * (cb <= 0.5 ? cb : 1 - cb));
          break;
      }
    }
  return d;
}

Observations subset(const Observations& obs, const std::vector<size_t>& idx) {
  Observations s;
  s.folds = obs.folds;
  for (size_t k : idx) {
    s.fold.push_back(obs.fold[k]);
    if (!obs.block.empty()) s.block.push_back(obs.block[k]);
    s.sample.push_back(obs.sample[k]);
    s.pixel.push_back(obs.pixel[k]);
    for (int c = 0; c < 3; ++c) s.paint.push_back(obs.paint[k * 3 + c]);
  }
  s.usable = obs.usable;
  s.values.resize(obs.values.size());
  for (size_t c = 0; c < obs.values.size(); ++c)
    for (size_t k : idx) s.values[c].push_back(obs.values[c][k]);
  return s;
}

}  // namespace stylfit
