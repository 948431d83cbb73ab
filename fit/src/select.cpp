// Greedy layer selection, models chosen by held-out error (folds of samples or spatial blocks).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "stylfit/layers.h"

namespace stylfit {
namespace {

constexpr size_t kScreenPixels = 12000;

std::vector<size_t> stride_indices(size_t n, size_t at_most) {
  std::vector<size_t> idx;
  const size_t step = std::max<size_t>(1, (n + at_most - 1) / at_most);
  for (size_t k = 0; k < n; k += step) idx.push_back(k);
  return idx;
}

std::vector<float> pick(const std::vector<float>& v, const std::vector<size_t>& idx) {
  std::vector<float> out;
  if (v.empty()) return out;
  for (size_t k : idx)
    for (int c = 0; c < 3; ++c) out.push_back(v[k * 3 + c]);
  return out;
}

// The affine effect (A, B per pixel and channel) of layers[from..] on their backdrop.
void above(const std::vector<FittedLayer>& layers, size_t from, const Observations& obs, std::vector<float>& A,
           std::vector<float>& B) {
  A.assign(obs.size() * 3, 1.0f);
  B.assign(obs.size() * 3, 0.0f);
  for (size_t j = from; j < layers.size(); ++j) {
    const std::vector<float>& t = obs.values[layers[j].candidate];
    for (size_t k = 0; k < obs.size(); ++k) {
      const auto col = layer_color(layers[j], t[k]);
      for (int c = 0; c < 3; ++c) {
        double a = 1, b = 0;
        switch (layers[j].blend) {
          case Blend::base: a = 0, b = col[c]; break;
          case Blend::normal: a = 1 - col[3], b = col[3] * col[c]; break;
          case Blend::screen: a = 1 - col[c], b = col[c]; break;
          case Blend::multiply: a = col[c], b = 0; break;
        }
        const size_t i = k * 3 + c;
        A[i] = static_cast<float>(a * A[i]);
        B[i] = static_cast<float>(a * B[i] + b);
      }
    }
  }
}

bool compatible(const Candidate& c, const ParamChoice& chosen) {
  for (size_t p = 0; p < chosen.size(); ++p)
    if (c.params[p] >= 0 && chosen[p] >= 0 && c.params[p] != chosen[p]) return false;
  return true;
}

void take_params(const Candidate& c, ParamChoice& chosen) {
  for (size_t p = 0; p < chosen.size(); ++p)
    if (c.params[p] >= 0) chosen[p] = c.params[p];
}

// Each layer refitted with the others fixed, bottom to top, twice round; the top layer's
// held-out MSE after the last round.
double backfit(std::vector<FittedLayer>& layers, const Observations& obs) {
  double top = std::numeric_limits<double>::infinity();
  for (int sweep = 0; sweep < 2; ++sweep)
    for (size_t j = 0; j < layers.size(); ++j) {
      std::vector<FittedLayer> lower(layers.begin(), layers.begin() + static_cast<long>(j));
      const std::vector<float> cb = j == 0 ? std::vector<float>{} : composite(lower, obs);
      std::vector<float> A, B;
      above(layers, j + 1, obs, A, B);
      const MapData d = layer_data(obs, layers[j].candidate, layers[j].blend, cb, A, B);
      // Both families again: with the layers over it fitted, a base that looked banded (the
      // rim's error was its own) may now be smooth, or the other way round.
      const MapFit f = fit_map(d);
      layers[j].map = f.model;
      if (j + 1 == layers.size()) top = f.cv_mse();
    }
  return top;
}

struct Trial {
  size_t candidate;
  Blend blend;
  double score;
  MapFit fit;
};

}  // namespace

Selection select_layers(const CandidateSet& set, const Observations& obs, const SelectOptions& o) {
  Selection sel;
  const std::vector<size_t> screen_idx = stride_indices(obs.size(), kScreenPixels);
  const Observations small = subset(obs, screen_idx);
  double current_mse = std::numeric_limits<double>::infinity(), current_train = current_mse;
  for (int step = 0; step < o.max_layers; ++step) {
    const std::vector<float> below = step == 0 ? std::vector<float>{} : composite(sel.layers, obs);
    const std::vector<float> below_small = pick(below, screen_idx);
    const std::vector<Blend> blends =
        step == 0 ? std::vector<Blend>{Blend::base} : std::vector<Blend>{Blend::normal, Blend::screen, Blend::multiply};
    // Screening: every candidate and blend by the training error of an 8-band map on few pixels.
    std::vector<Trial> trials;
    for (size_t c = 0; c < set.list.size(); ++c) {
      if (!compatible(set.list[c], sel.params)) continue;
      if (!obs.usable.empty() && !obs.usable[c]) continue;
      // A behavior already in the stack would only refine its map: the map fit does that.
      bool used = false;
      for (const FittedLayer& l : sel.layers) used = used || l.candidate == c;
      if (used) continue;
      for (Blend b : blends) {
        const MapData d = layer_data(small, c, b, below_small, {}, {});
        trials.push_back({c, b, screen_error(d, 64, 8), {}});
      }
    }
    std::sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.score < b.score; });
    if (trials.size() > static_cast<size_t>(o.shortlist)) trials.resize(o.shortlist);
    // The shortlist by cross-validation on every pixel.
    for (Trial& t : trials) {
      const MapData d = layer_data(obs, t.candidate, t.blend, below, {}, {});
      t.fit = fit_map(d);
      // A product must beat a single parametrization by 10 %: over the few views of a fit a
      // product can match a base parametrization closely and then part from it elsewhere.
      t.score = t.fit.cv_mse() * (1 + 0.1 * (set.list[t.candidate].factors - 1));
    }
    std::sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.score < b.score; });
    if (trials.empty()) break;
    const Trial& best = trials[0];
    const double mse = best.fit.cv_mse();
    // A layer must pay on held-out paint and on the paint itself: its held-out error is measured
    // with the layers below fixed (fitted on every pixel), so where they already reproduce the
    // paint exactly any new layer would look perfect there.
    const double train = best.fit.samples ? best.fit.train_sse / best.fit.samples : 0;
    if (step > 0 && !(mse < o.min_gain * current_mse && train < o.min_gain * current_train)) break;
    FittedLayer layer;
    layer.candidate = best.candidate;
    layer.blend = best.blend;
    layer.map = best.fit.model;
    layer.cv_rmse = std::sqrt(mse);
    std::vector<NearTie> ties;
    for (size_t k = 1; k < trials.size(); ++k)
      if (std::sqrt(trials[k].fit.cv_mse()) <= o.tie_ratio * layer.cv_rmse && trials[k].candidate != best.candidate)
        ties.push_back({trials[k].candidate, trials[k].blend, std::sqrt(trials[k].fit.cv_mse())});
    sel.layers.push_back(layer);
    sel.ties.push_back(ties);
    take_params(set.list[best.candidate], sel.params);
    current_mse = mse;
    current_train = train;
    // Backfitting: each layer below refitted with the new ones fixed over it, twice round.
    if (sel.layers.size() > 1) {
      current_mse = std::min(current_mse, backfit(sel.layers, obs));
      sel.layers.back().cv_rmse = std::sqrt(current_mse);
    }
    if (sel.layers.size() > 1) {
      // The stack's training error after backfitting.
      const std::vector<float> now = composite(sel.layers, obs);
      double sse = 0;
      for (size_t i = 0; i < now.size(); ++i) sse += (now[i] - obs.paint[i]) * double(now[i] - obs.paint[i]);
      current_train = now.empty() ? 0 : sse / now.size();
    }
    if (std::sqrt(std::min(current_mse, current_train)) < o.good_enough) break;
  }
  // Greedy choice fits the base before the layers over it exist, so the base may have taken a
  // product that imitates them (diffuse times silhouette for a diffuse ramp under a rim). Each
  // layer's behavior is tried against every base parametrization once the stack is there, the
  // stack backfitted, and a swap kept when it lowers the held-out error by 5 %.
  if (sel.layers.size() > 1) {
    double best = sel.layers.back().cv_rmse * sel.layers.back().cv_rmse;
    for (size_t j = 0; j < sel.layers.size(); ++j)
      for (size_t c = 0; c < set.list.size(); ++c) {
        const Candidate& cand = set.list[c];
        if (cand.factors != 1 || (!obs.usable.empty() && !obs.usable[c])) continue;
        if (!compatible(cand, sel.params)) continue;
        bool used = false;
        for (const FittedLayer& l : sel.layers) used = used || l.candidate == c;
        if (used) continue;
        std::vector<FittedLayer> trial = sel.layers;
        trial[j].candidate = c;
        const double cv = backfit(trial, obs);
        if (cv < 0.95 * best) {
          best = cv;
          trial.back().cv_rmse = std::sqrt(cv);
          sel.layers = trial;
          take_params(cand, sel.params);
        }
      }
    // The base and the layer over it in the other order, with each blend for the new upper
    // one: a rim screened over a ramp and a ramp over a rim can agree on the painted views.
    for (Blend blend : {Blend::normal, Blend::screen, Blend::multiply}) {
      std::vector<FittedLayer> trial = sel.layers;
      std::swap(trial[0].candidate, trial[1].candidate);
      trial[1].blend = blend;
      // The upper layer starts from nothing (all unknowns 0 is transparent, black screened or
      // white multiplied: no change), with as many unknowns as its blend has.
      trial[1].map = MapModel{};
      trial[1].map.m = blend == Blend::normal ? 4 : 3;
      trial[1].map.positions = {0.0};
      trial[1].map.values.assign(trial[1].map.m, 0.0);
      const double cv = backfit(trial, obs);
      if (cv < 0.95 * best) {
        best = cv;
        trial.back().cv_rmse = std::sqrt(cv);
        sel.layers = trial;
      }
    }
  }
  return sel;
}

}  // namespace stylfit
