// Greedy layer selection, models chosen by held-out error (folds of samples or spatial blocks).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "stylfit/layers.h"

namespace stylfit {
namespace {

constexpr size_t kScreenPixels = 12000;
// The mean squared error of rounding to 8 bits, (1/255)^2 / 12: a PNG painting's floor.
constexpr double kRoundingMse = 1.0 / (255.0 * 255.0 * 12.0);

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

// The affine effect (A, B per pixel and channel) of layers[from..] on their backdrop, each
// linearized at the backdrop it has now (add and overlay are affine piecewise).
void above(const std::vector<FittedLayer>& layers, size_t from, const Observations& obs, std::vector<float>& A,
           std::vector<float>& B) {
  A.assign(obs.size() * 3, 1.0f);
  B.assign(obs.size() * 3, 0.0f);
  if (from >= layers.size()) return;
  std::vector<float> cb = composite(std::vector<FittedLayer>(layers.begin(), layers.begin() + static_cast<long>(from)), obs);
  for (size_t j = from; j < layers.size(); ++j) {
    const std::vector<float>& t = obs.values[layers[j].candidate];
    for (size_t k = 0; k < obs.size(); ++k) {
      const auto col = layer_color(layers[j], t[k]);
      for (int c = 0; c < 3; ++c) {
        const size_t i = k * 3 + c;
        double a = 1, b = 0;
        blend_affine(layers[j].blend, col, c, cb[i], a, b);
        cb[i] = static_cast<float>(a * cb[i] + b);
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

FittedLayer layer_of(const Trial& t) {
  FittedLayer layer;
  layer.candidate = t.candidate;
  layer.blend = t.blend;
  layer.map = t.fit.model;
  return layer;
}

// A pixel is in the region a layer explains where the layer moves its backdrop by more than
// this (a tenth of the range, the flags' floor too: residuals.cpp).
constexpr double kRegionChange = 0.1;
// ... and the region is more than stray pixels at band edges: at least this many pixels,
constexpr size_t kMinRegionPixels = 30;
// ... where the backdrop was visibly wrong (RMSE over the region),
constexpr double kRegionVisible = 0.05;
// ... and the layer, held out, makes at most this fraction of the region visibly wrong.
constexpr double kRegionWorse = 0.1;

// Whether the layer of `t` explains a concentrated residual (a highlight, a rim, an accent):
// over the region it changes, its held-out error (each fold predicted by the map fitted on the
// other folds) is at most `gain` times the backdrop's there. A highlight or rim covers few
// pixels, so halving the whole object's error is too much to ask of it; a cast shadow or a
// painted detail is not predicted where it was not fitted, and fails here.
bool explains_region(const Trial& t, const std::vector<float>& below, const Observations& obs, double gain) {
  if (obs.block.size() != obs.size()) return false;
  const FittedLayer layer = layer_of(t);
  const std::vector<float>& v = obs.values[t.candidate];
  std::vector<size_t> region;
  for (size_t k = 0; k < obs.size(); ++k) {
    const auto col = layer_color(layer, v[k]);
    double change = 0;
    for (int c = 0; c < 3; ++c) {
      double A = 1, B = 0;
      blend_affine(layer.blend, col, c, below[k * 3 + c], A, B);
      change = std::max(change, std::abs(A * below[k * 3 + c] + B - below[k * 3 + c]));
    }
    if (change > kRegionChange) region.push_back(k);
  }
  if (region.size() < kMinRegionPixels) return false;
  double before = 0;
  for (size_t k : region)
    for (int c = 0; c < 3; ++c) before += (below[k * 3 + c] - obs.paint[k * 3 + c]) * double(below[k * 3 + c] - obs.paint[k * 3 + c]);
  if (std::sqrt(before / (3.0 * region.size())) < kRegionVisible) return false;
  const std::vector<float> res =
      held_out_residuals(layer_data(obs, t.candidate, t.blend, below, {}, {}), obs.block, kBlockFolds);
  double after = 0;
  size_t worse = 0;
  for (size_t k : region) {
    double e_before = 0, e_after = 0;
    for (int c = 0; c < 3; ++c) {
      after += res[k * 3 + c] * double(res[k * 3 + c]);
      e_before = std::max(e_before, std::abs(double(below[k * 3 + c]) - obs.paint[k * 3 + c]));
      e_after = std::max(e_after, std::abs(double(res[k * 3 + c])));
    }
    worse += e_after > kRegionChange && e_after > e_before;
  }
  // A behavior that draws the region explains it everywhere its values go: one that only
  // overlaps it (a cast shadow taken for a product of parametrizations, predicted from the
  // neighbouring blocks of one view) also changes pixels that were right, and makes them wrong.
  return after < gain * before && static_cast<double>(worse) <= kRegionWorse * static_cast<double>(region.size());
}

// The number of trials after the best one checked for a region they explain.
constexpr size_t kRegionTrials = 3;

constexpr size_t kNone = std::numeric_limits<size_t>::max();

// A layer over the base that backfitting left one colour draws nothing of its behavior: the
// layer added over it let the others settle. It is dropped, and the rest backfitted again
// (`mse`: their held-out MSE then).
void drop_collapsed(const CandidateSet& set, const Observations& obs, Selection& sel, double& mse) {
  bool dropped = false;
  for (size_t j = sel.layers.size(); j-- > 1;)
    if (sel.layers[j].map.stops() < 2) {
      sel.layers.erase(sel.layers.begin() + static_cast<long>(j));
      sel.ties.erase(sel.ties.begin() + static_cast<long>(j));
      dropped = true;
    }
  if (!dropped) return;
  sel.params = kNoParams;
  for (const FittedLayer& l : sel.layers) take_params(set.list[l.candidate], sel.params);
  if (sel.layers.size() > 1) mse = backfit(sel.layers, obs);
  sel.layers.back().cv_rmse = std::sqrt(mse);
}

// The greedy stack: the best base (or `forced_base`), then the best layer over it while it pays.
// `single_base`: the best base parametrization that is not a product, of the base's shortlist.
Selection grow(const CandidateSet& set, const Observations& obs, const SelectOptions& o, size_t forced_base,
               size_t* single_base) {
  Selection sel;
  const std::vector<size_t> screen_idx = stride_indices(obs.size(), kScreenPixels);
  const Observations small = subset(obs, screen_idx);
  double current_mse = std::numeric_limits<double>::infinity(), current_train = current_mse;
  for (int step = 0; step < o.max_layers; ++step) {
    const std::vector<float> below = step == 0 ? std::vector<float>{} : composite(sel.layers, obs);
    const std::vector<float> below_small = pick(below, screen_idx);
    const std::vector<Blend> blends =
        step == 0 ? std::vector<Blend>{Blend::base} : std::vector<Blend>(std::begin(kOverBlends), std::end(kOverBlends));
    // Screening: every candidate and blend by the training error of an 8-band map on few pixels.
    std::vector<Trial> trials;
    const std::string stage = "layer " + std::to_string(step + 1) + ": ";
    for (size_t c = 0; c < set.list.size(); ++c) {
      if (step == 0 && forced_base != kNone && c != forced_base) continue;
      if (o.progress) o.progress(stage + "screening candidates and blends", c + 1, set.list.size());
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
      if (o.progress) o.progress(stage + "the shortlist cross-validated", size_t(&t - trials.data()) + 1, trials.size());
      const MapData d = layer_data(obs, t.candidate, t.blend, below, {}, {});
      t.fit = fit_map(d);
      // A product must beat a single parametrization by 10 %: over the few views of a fit a
      // product can match a base parametrization closely and then part from it elsewhere. And by
      // the paint's 8-bit rounding at least: errors below it tell no candidate from another.
      const int more = set.list[t.candidate].factors - 1;
      t.score = t.fit.cv_mse() * (1 + 0.1 * more) + kRoundingMse * more;
    }
    std::sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.score < b.score; });
    if (trials.empty()) break;
    if (step == 0 && single_base)
      for (const Trial& t : trials)
        if (set.list[t.candidate].factors == 1) {
          *single_base = t.candidate;
          break;
        }
    // A layer must pay on held-out paint and on the paint itself: its held-out error is measured
    // with the layers below fixed (fitted on every pixel), so where they already reproduce the
    // paint exactly any new layer would look perfect there. It pays by halving the whole
    // object's error, or by explaining a region (explains_region) while lowering the whole's.
    const auto train_of = [](const Trial& t) { return t.fit.samples ? t.fit.train_sse / t.fit.samples : 0; };
    size_t chosen = trials.size();
    if (step == 0 || (trials[0].fit.cv_mse() < o.min_gain * current_mse && train_of(trials[0]) < o.min_gain * current_train))
      chosen = 0;
    // A layer whose map came out one colour draws it everywhere: its behavior explains nothing
    // (it only offsets the stack, which the layers below can do), so it is not a layer.
    if (chosen == 0 && step > 0 && trials[0].fit.model.stops() < 2) chosen = trials.size();
    for (size_t k = 0; chosen == trials.size() && k < std::min(trials.size(), 1 + kRegionTrials); ++k) {
      if (trials[k].fit.model.stops() < 2) continue;
      if (o.progress) o.progress(stage + "held out over the region each explains", k + 1, 1 + kRegionTrials);
      const Trial& t = trials[k];
      if (t.fit.cv_mse() < o.region_gain * current_mse && train_of(t) < o.region_gain * current_train &&
          explains_region(t, below, obs, o.min_gain))
        chosen = k;
    }
    if (chosen == trials.size()) break;
    const Trial best = trials[chosen];
    const double mse = best.fit.cv_mse();
    const double train = train_of(best);
    FittedLayer layer = layer_of(best);
    layer.cv_rmse = std::sqrt(mse);
    std::vector<NearTie> ties;
    for (size_t k = 0; k < trials.size(); ++k) {
      // One tie per behavior, its best blend (the trials are in order): the blends of one
      // behavior are the same question to the artist.
      bool listed = false;
      for (const NearTie& t : ties) listed = listed || set.list[t.candidate].behavior == set.list[trials[k].candidate].behavior;
      if (!listed && k != chosen && std::sqrt(trials[k].fit.cv_mse()) <= o.tie_ratio * layer.cv_rmse &&
          set.list[trials[k].candidate].behavior != set.list[best.candidate].behavior)
        ties.push_back({trials[k].candidate, trials[k].blend, std::sqrt(trials[k].fit.cv_mse())});
    }
    sel.layers.push_back(layer);
    sel.ties.push_back(ties);
    take_params(set.list[best.candidate], sel.params);
    current_mse = mse;
    current_train = train;
    // Backfitting: each layer below refitted with the new ones fixed over it, twice round.
    if (sel.layers.size() > 1) {
      current_mse = std::min(current_mse, backfit(sel.layers, obs));
      drop_collapsed(set, obs, sel, current_mse);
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
  return sel;
}

// The stack's held-out MSE (of its top layer, as it was added and backfitted).
double held_out_mse(const Selection& s) {
  return s.layers.empty() ? std::numeric_limits<double>::infinity() : s.layers.back().cv_rmse * s.layers.back().cv_rmse;
}

// Swaps once the stack is there: other behaviors per layer, the base and the next in the other order.
void refine(const CandidateSet& set, const Observations& obs, const SelectOptions& o, Selection& sel) {
  // Greedy choice fits the base before the layers over it exist, so the base may have taken a
  // product that imitates them (diffuse times silhouette for a diffuse ramp under a rim). Each
  // layer's behavior is tried against every base parametrization once the stack is there, the
  // stack backfitted, and a swap kept when it lowers the held-out error by 5 %.
  if (sel.layers.size() > 1) {
    double best = sel.layers.back().cv_rmse * sel.layers.back().cv_rmse;
    for (size_t j = 0; j < sel.layers.size(); ++j)
      for (size_t c = 0; c < set.list.size(); ++c) {
        if (o.progress) o.progress("layer " + std::to_string(j + 1) + ": other behaviors in the stack", c + 1, set.list.size());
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
    for (Blend blend : kOverBlends) {
      std::vector<FittedLayer> trial = sel.layers;
      std::swap(trial[0].candidate, trial[1].candidate);
      trial[1].blend = blend;
      // The upper layer starts from nothing (all unknowns 0 is transparent, black screened or
      // added, white multiplied; overlay's nothing is grey), with as many unknowns as its blend has.
      trial[1].map = MapModel{};
      trial[1].map.m = blend == Blend::normal ? 4 : 3;
      trial[1].map.positions = {0.0};
      trial[1].map.values.assign(trial[1].map.m, blend == Blend::overlay ? 0.5 : 0.0);
      const double cv = backfit(trial, obs);
      if (cv < 0.95 * best) {
        best = cv;
        trial.back().cv_rmse = std::sqrt(cv);
        sel.layers = trial;
      }
    }
  }
  double mse = held_out_mse(sel);
  drop_collapsed(set, obs, sel, mse);
}

}  // namespace

Selection select_layers(const CandidateSet& set, const Observations& obs, const SelectOptions& o) {
  size_t single = kNone;
  Selection sel = grow(set, obs, o, kNone, &single);
  refine(set, obs, o, sel);
  // A product base can imitate a base and the layer over it together (diffuse times specular for
  // a diffuse ramp under a rim), and then no layer over it pays. The stack grown from the best
  // base that is not a product is the other answer; the product's stack must win by the 10 % a
  // product must win by anywhere.
  if (!sel.layers.empty() && set.list[sel.layers[0].candidate].factors > 1 && single != kNone) {
    SelectOptions again = o;
    if (o.progress)
      again.progress = [&](const std::string& stage, size_t done, size_t total) {
        o.progress("from the base " + set.list[single].behavior + ", " + stage, done, total);
      };
    Selection other = grow(set, obs, again, single, nullptr);
    refine(set, obs, again, other);
    if (held_out_mse(other) <= 1.1 * held_out_mse(sel) + kRoundingMse) sel = std::move(other);
  }
  return sel;
}

}  // namespace stylfit
