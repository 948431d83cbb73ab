// Per-pixel held-out residuals of a map: what a layer predicts where it was not fitted, for
// judging it on the region it explains (select.cpp) rather than only on its summed error.
#include "stylfit/map_fit.h"

namespace stylfit {

std::vector<float> held_out_residuals(const MapData& d, const std::vector<uint8_t>& inner, int inner_folds,
                                      const MapFitOptions& options) {
  std::vector<float> res(d.size() * 3, 0.0f);
  for (int f = 0; f < d.folds; ++f) {
    MapData train;
    train.m = d.m;
    train.diagonal = d.diagonal;
    train.folds = inner_folds;
    train.reserve(d.size());
    std::vector<size_t> held;
    for (size_t k = 0; k < d.size(); ++k) {
      if (d.fold[k] == f) {
        held.push_back(k);
        continue;
      }
      train.t.push_back(d.t[k]);
      train.fold.push_back(inner[k]);
      for (int c = 0; c < 3; ++c) train.y.push_back(d.y[k * 3 + c]);
      train.r.insert(train.r.end(), d.r.begin() + static_cast<long>(k * 3 * d.m), d.r.begin() + static_cast<long>((k + 1) * 3 * d.m));
    }
    if (held.empty()) continue;
    // No training pixel: the fold is predicted by the map's zero (nothing drawn), as a band no
    // training pixel reaches is in fit_banded's cross-validation.
    const MapModel model = train.size() ? fit_map(train, options).model : MapModel{};
    for (size_t k : held) {
      const std::vector<double> u = model.positions.empty() ? std::vector<double>(d.m, 0.0) : model.at(d.t[k]);
      for (int c = 0; c < 3; ++c) {
        double v = d.y[k * 3 + c];
        for (int q = 0; q < d.m; ++q) v -= d.r[(k * 3 + c) * d.m + q] * u[q];
        res[k * 3 + c] = static_cast<float>(v);
      }
    }
  }
  return res;
}

}  // namespace stylfit
