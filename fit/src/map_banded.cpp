// Banded maps: the optimal piecewise-constant segmentation of the binned behavior values
// (dynamic programming, exact for the binned problem), the band count chosen by cross-validation
// over the folds, then each breakpoint moved to its best place on bins 16 times finer.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "stylfit/map_fit.h"

namespace stylfit {
namespace {

constexpr int kMaxM = 4;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxM, kMaxM>;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxM, 1>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRefine = 16;

struct Stats {
  Mat G;
  Vec b;
  double yy = 0;
  double count = 0;
  double tmin = kInf, tmax = -kInf;
  explicit Stats(int m = 1) : G(Mat::Zero(m, m)), b(Vec::Zero(m)) {}
  Stats& operator+=(const Stats& o) {
    G += o.G;
    b += o.b;
    yy += o.yy;
    count += o.count;
    tmin = std::min(tmin, o.tmin);
    tmax = std::max(tmax, o.tmax);
    return *this;
  }
  Stats& operator-=(const Stats& o) {
    G -= o.G;
    b -= o.b;
    yy -= o.yy;
    count -= o.count;
    return *this;
  }
};

Stats diff(const Stats& a, const Stats& b) {
  Stats s = a;
  s -= b;
  return s;
}

// The best constant and its squared error for the pixels of `s`.
Vec value(const Stats& s) {
  const double scale = std::max(s.G.diagonal().mean(), 1e-12);
  // Every blend but normal has one unknown per channel: G is diagonal, and the segmentation's
  // many solves are divisions (the same numbers the LDLT gives).
  bool diagonal = true;
  for (int e = 0; e < s.G.rows() && diagonal; ++e)
    for (int g = 0; g < s.G.cols() && diagonal; ++g) diagonal = e == g || s.G(e, g) == 0;
  if (diagonal) {
    Vec u(s.b.size());
    for (int e = 0; e < u.size(); ++e) u[e] = s.b[e] / (s.G(e, e) + 1e-9 * scale);
    return u;
  }
  Mat G = s.G;
  G.diagonal().array() += 1e-9 * scale;
  return G.ldlt().solve(s.b);
}

double cost(const Stats& s) {
  if (s.count < 0.5) return 0;
  const Vec u = value(s);
  return std::max(0.0, s.yy - u.dot(s.b));
}

double error_of(const Stats& s, const Vec& u) {
  const double e = s.yy - 2 * u.dot(s.b) + u.dot(s.G * u);
  return std::isfinite(e) ? std::max(0.0, e) : kInf;
}

// Prefix sums of per-bin statistics: prefix[i] holds bins [0, i).
struct Prefix {
  std::vector<Stats> p;
  Stats range(int i, int j) const { return diff(p[j], p[i]); }  // bins [i, j)
  int bins() const { return static_cast<int>(p.size()) - 1; }
};

// Per fold (and the last entry: all folds), prefix statistics over `bins` bins; `pooled`: one
// fold holding everything.
std::vector<Prefix> binned(const MapData& d, int bins, bool pooled = false) {
  const int folds = pooled ? 1 : d.folds;
  std::vector<std::vector<Stats>> per(folds + 1, std::vector<Stats>(bins, Stats(d.m)));
  for (size_t k = 0; k < d.size(); ++k) {
    const double t = std::clamp(static_cast<double>(d.t[k]), 0.0, 1.0);
    const int bin = std::min(static_cast<int>(t * bins), bins - 1);
    Stats& s = per[pooled ? 0 : d.fold[k]][bin];
    // By element: Eigen's outer product of these tiny rows was a third of a fit's time.
    for (int c = 0; c < 3; ++c) {
      const float* r = &d.r[(k * 3 + c) * d.m];
      const double y = d.y[k * 3 + c];
      for (int e = 0; e < d.m; ++e) {
        if (r[e] == 0) continue;
        s.b[e] += r[e] * y;
        for (int g = 0; g < d.m; ++g) s.G(e, g) += double(r[e]) * r[g];
      }
      s.yy += y * y;
    }
    s.count += 1;
    s.tmin = std::min(s.tmin, t);
    s.tmax = std::max(s.tmax, t);
  }
  std::vector<Prefix> out(folds + 1);
  for (int f = 0; f < folds; ++f)
    for (int b = 0; b < bins; ++b) per[folds][b] += per[f][b];
  for (int f = 0; f <= folds; ++f) {
    out[f].p.assign(bins + 1, Stats(d.m));
    for (int b = 0; b < bins; ++b) {
      out[f].p[b + 1] = out[f].p[b];
      out[f].p[b + 1] += per[f][b];
    }
    // Prefix min/max of t are not ranges: keep them per bin in a side channel instead.
    for (int b = 0; b < bins; ++b) {
      out[f].p[b + 1].tmin = per[f][b].tmin;
      out[f].p[b + 1].tmax = per[f][b].tmax;
    }
  }
  return out;
}

// The optimal segmentations into 1..S bands of the training statistics (all minus `held`, when
// given): for each S, the start bin of every band.
std::vector<std::vector<int>> segment(const Prefix& all, const Prefix* held, int S) {
  const int B = all.bins();
  auto stats = [&](int i, int j) {
    Stats s = all.range(i, j);
    if (held) s -= held->range(i, j);
    return s;
  };
  // cost[i][j]: one band over bins [i, j]; an empty band is never wanted (it has no colour).
  std::vector<std::vector<double>> c(B, std::vector<double>(B, kInf));
  for (int i = 0; i < B; ++i)
    for (int j = i; j < B; ++j) {
      const Stats s = stats(i, j + 1);
      c[i][j] = s.count < 0.5 ? kInf : cost(s);
    }
  // A band may start on an empty bin: the cost of [i, j] is that of its first non-empty bin on.
  std::vector<std::vector<double>> E(S + 1, std::vector<double>(B + 1, kInf));
  std::vector<std::vector<int>> from(S + 1, std::vector<int>(B + 1, -1));
  E[0][0] = 0;
  for (int s = 1; s <= S; ++s)
    for (int j = 1; j <= B; ++j)
      for (int i = s - 1; i < j; ++i) {
        if (E[s - 1][i] == kInf || c[i][j - 1] == kInf) continue;
        const double e = E[s - 1][i] + c[i][j - 1];
        if (e < E[s][j]) {
          E[s][j] = e;
          from[s][j] = i;
        }
      }
  std::vector<std::vector<int>> out(S + 1);
  for (int s = 1; s <= S; ++s) {
    // Trailing empty bins belong to the last band: take the best end at or before B with only
    // empty bins after it.
    int end = B;
    while (end > 0 && E[s][end] == kInf && stats(end - 1, end).count < 0.5) --end;
    if (end == 0 || E[s][end] == kInf) continue;
    std::vector<int> starts;
    for (int j = end, k = s; k > 0; --k) {
      starts.push_back(from[k][j]);
      j = from[k][j];
    }
    std::reverse(starts.begin(), starts.end());
    starts[0] = 0;
    out[s] = starts;
  }
  return out;
}

}  // namespace

namespace {

// Training statistics over fine bins [i, j): all the data, less the held-out fold if any.
struct Train {
  const Prefix& all;
  const Prefix* held;
  Stats range(int i, int j) const {
    Stats s = all.range(i, j);
    if (held) s -= held->range(i, j);
    return s;
  }
  double band(int i, int j) const {
    const Stats s = range(i, j);
    return s.count < 0.5 ? kInf : cost(s);
  }
};

// Band starts found on coarse bins, moved to their best fine bin (each within two coarse bins,
// twice round), then merged where a boundary does not pay for itself: a coarse bin that held
// two colours becomes a band of its own in the DP, and a sliver once its edge is refined.
std::vector<int> refine(const Train& train, std::vector<int> cut, int fine_bins, size_t pixels) {
  const auto end_of = [&](size_t k) { return k + 1 < cut.size() ? cut[k + 1] : fine_bins; };
  const auto sweep = [&]() {
    for (int round = 0; round < 2; ++round)
      for (size_t k = 1; k < cut.size(); ++k) {
        const int lo = cut[k - 1] + 1, hi = end_of(k) - 1;
        const int from = std::max(lo, cut[k] - 2 * kRefine), to = std::min(hi, cut[k] + 2 * kRefine);
        double best = train.band(cut[k - 1], cut[k]) + train.band(cut[k], end_of(k));
        for (int c = from; c <= to; ++c) {
          const double e = train.band(cut[k - 1], c) + train.band(c, end_of(k));
          if (e < best - 1e-12) {
            best = e;
            cut[k] = c;
          }
        }
      }
  };
  sweep();
  // A band narrower than 1/25 of the range is taken for the edge between its neighbours, not
  // a band: pixels on an edge that float rounding or a soft brush put between two colours (a
  // one-pixel blur spans 0.04 of diffuse near the terminator, where it changes slowly). An
  // inner one becomes a single edge at its middle; one at an end joins its neighbour. Bands
  // narrower than that are out of reach of stylfit.
  const int min_width = std::max(3, fine_bins / 25);
  for (bool changed = true; changed && cut.size() > 1;) {
    changed = false;
    for (size_t k = 0; k < cut.size() && !changed; ++k) {
      if (end_of(k) - cut[k] >= min_width) continue;
      if (k == 0) {
        cut.erase(cut.begin() + 1);
      } else if (k + 1 == cut.size()) {
        cut.erase(cut.begin() + static_cast<long>(k));
      } else {
        cut[k] = (cut[k] + cut[k + 1]) / 2;
        cut.erase(cut.begin() + static_cast<long>(k + 1));
      }
      changed = true;
    }
  }
  sweep();
  // Merging: a boundary stays when removing it costs more than a BIC-like price of its
  // parameters at the residual noise level.
  for (bool merged = true; merged && cut.size() > 1;) {
    merged = false;
    double total = 0;
    for (size_t k = 0; k < cut.size(); ++k) total += train.band(cut[k], end_of(k));
    // The floor: 8-bit paint is never more exact than its quantization, (1/255)^2 / 12.
    const double sigma2 = std::max(total / (3.0 * std::max<size_t>(pixels, 1)), 1.3e-6);
    const double price = 3 * sigma2 * std::log(std::max<double>(pixels, 2.0)) * 3;
    size_t best_k = 0;
    double best_rise = kInf;
    for (size_t k = 1; k < cut.size(); ++k) {
      const double rise = train.band(cut[k - 1], end_of(k)) - train.band(cut[k - 1], cut[k]) - train.band(cut[k], end_of(k));
      if (rise < best_rise) best_rise = rise, best_k = k;
    }
    if (best_rise < price) {
      cut.erase(cut.begin() + static_cast<long>(best_k));
      merged = true;
    }
  }
  return cut;
}

}  // namespace

namespace {

// Band edges as ramps of width w: a pixel's weights over the band values.
void ramp_weights(const std::vector<double>& edges, double w, double t, size_t& lo, double& s) {
  size_t band = 0;
  while (band + 1 < edges.size() && edges[band + 1] <= t) ++band;
  lo = band, s = 0;
  if (w <= 0) return;
  // Within w/2 of the edge below or above: blend the two bands linearly across the ramp.
  if (band > 0 && t < edges[band] + w / 2) lo = band - 1, s = (t - (edges[band] - w / 2)) / w;
  else if (band + 1 < edges.size() && t >= edges[band + 1] - w / 2) lo = band, s = (t - (edges[band + 1] - w / 2)) / w;
}

// Chooses by cross-validation whether the bands' edges are steps or ramps (widths from a
// 1024-texel step to 1/16), the edges fixed where the segmentation put them. A ramp up to 1/255
// (what a flat-painted map baked at 256 texels and read linearly has) turns the model into a
// piecewise linear one with two stops per band. A wider one is taken for blur in the paint (a
// brush's soft edge, a blurred scan): the bands stay hard, and only their held-out error is
// that of the ramps, so that they compete fairly with a smooth map, which would keep the blur.
void soften(const MapData& d, MapFit& fit) {
  const std::vector<double> edges = fit.model.positions;
  const size_t S = edges.size();
  const int n = static_cast<int>(S) * d.m;
  if (S < 2 || n > 64) return;
  const double widths[] = {0, 1.0 / 1024, 1.0 / 512, 1.0 / 255, 1.0 / 128, 1.0 / 64, 1.0 / 32, 1.0 / 16};
  double best_cv = kInf, hard_cv = kInf, best_w = 0;
  Eigen::VectorXd best_x;
  for (double w : widths) {
    std::vector<Eigen::MatrixXd> G(d.folds, Eigen::MatrixXd::Zero(n, n));
    std::vector<Eigen::VectorXd> b(d.folds, Eigen::VectorXd::Zero(n));
    std::vector<double> yy(d.folds, 0);
    for (size_t k = 0; k < d.size(); ++k) {
      size_t lo;
      double s;
      ramp_weights(edges, w, d.t[k], lo, s);
      const int f = d.fold[k];
      // The row's nonzeros only (two map positions): a dense rank update per pixel was most
      // of a fit's time.
      const int idx0 = static_cast<int>(lo) * d.m, spread = s > 0 ? 2 * d.m : d.m;
      for (int c = 0; c < 3; ++c) {
        const float* r = &d.r[(k * 3 + c) * d.m];
        const double y = d.y[k * 3 + c];
        double row[2 * kMaxM];
        for (int e = 0; e < d.m; ++e) row[e] = (1 - s) * r[e], row[d.m + e] = s * r[e];
        for (int a = 0; a < spread; ++a) {
          if (row[a] == 0) continue;
          b[f][idx0 + a] += row[a] * y;
          for (int q = 0; q <= a; ++q) G[f](idx0 + a, idx0 + q) += row[a] * row[q];
        }
        yy[f] += y * y;
      }
    }
    Eigen::MatrixXd Ga = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd ba = Eigen::VectorXd::Zero(n);
    for (int f = 0; f < d.folds; ++f) {
      G[f] = G[f].selfadjointView<Eigen::Lower>();
      Ga += G[f];
      ba += b[f];
    }
    const double ridge = 1e-9 * std::max(Ga.diagonal().mean(), 1e-12);
    double cv = 0;
    for (int f = 0; f < d.folds; ++f) {
      Eigen::MatrixXd A = Ga - G[f];
      A.diagonal().array() += ridge;
      const Eigen::VectorXd x = A.ldlt().solve(ba - b[f]);
      cv += std::max(0.0, yy[f] - 2 * x.dot(b[f]) + x.dot(G[f] * x));
    }
    if (w == 0) hard_cv = cv;
    // A ramp must earn its place (5 % less held-out error): blur in the paint is no reason.
    if (cv < best_cv * (w == 0 ? 1.0 : 0.95)) {
      Ga.diagonal().array() += ridge;
      best_cv = cv, best_w = w, best_x = Ga.ldlt().solve(ba);
    }
  }
  if (best_w == 0 || !(hard_cv > 0)) return;
  fit.cv_sse *= best_cv / hard_cv;
  if (best_w > 1.0 / 255 + 1e-9) return;
  MapModel soft;
  soft.banded = false;
  soft.m = d.m;
  soft.edge_width = best_w;
  for (size_t k = 0; k < S; ++k) {
    const double from = k == 0 ? 0 : std::min(edges[k] + best_w / 2, 1.0);
    const double to = k + 1 < S ? std::max(edges[k + 1] - best_w / 2, from) : 1;
    for (double p : {from, to}) {
      soft.positions.push_back(p);
      for (int e = 0; e < d.m; ++e) soft.values.push_back(best_x[k * d.m + e]);
    }
  }
  fit.model = std::move(soft);
}

}  // namespace

MapFit fit_banded(const MapData& d, int bins, int max_segments) {
  MapFit fit;
  fit.samples = d.size() * 3;
  const int fine_bins = bins * kRefine;
  const std::vector<Prefix> coarse = binned(d, bins), fine = binned(d, fine_bins);
  const Prefix &all = coarse[d.folds], &fine_all = fine[d.folds];
  // Held-out error of each band count, summed over folds: segmentation, refinement and merging
  // on the training part, the error on the fold's own fine bins.
  std::vector<double> cv(max_segments + 1, 0.0);
  for (int f = 0; f < d.folds; ++f) {
    const Prefix& held = fine[f];
    if (held.p.back().count < 0.5) continue;
    const Train train{fine_all, &held};
    const auto segs = segment(all, &coarse[f], max_segments);
    const size_t pixels = static_cast<size_t>(fine_all.p.back().count - held.p.back().count);
    for (int s = 1; s <= max_segments; ++s) {
      if (segs[s].empty()) {
        cv[s] = kInf;
        continue;
      }
      std::vector<int> cut;
      for (int b : segs[s]) cut.push_back(b * kRefine);
      cut = refine(train, cut, fine_bins, pixels);
      for (size_t k = 0; k < cut.size(); ++k) {
        const int i = cut[k], j = k + 1 < cut.size() ? cut[k + 1] : fine_bins;
        const Stats t = train.range(i, j), test = held.range(i, j);
        if (test.count < 0.5) continue;
        // A band no training pixel of this fold reaches has no colour: its test pixels count
        // against black, a heavy price for a model that needs data the fold lacks.
        cv[s] += t.count < 0.5 ? test.yy : error_of(test, value(t));
      }
    }
  }
  int best = 1;
  for (int s = 2; s <= max_segments; ++s)
    if (cv[s] < cv[best] * (1 - 1e-3)) best = s;
  fit.cv_sse = cv[best];

  const auto segs = segment(all, nullptr, best);
  if (segs[best].empty()) return fit;
  std::vector<int> cut;
  for (int b : segs[best]) cut.push_back(b * kRefine);
  const Train train{fine_all, nullptr};
  cut = refine(train, cut, fine_bins, d.size());
  fit.model.banded = true;
  fit.model.m = d.m;
  for (size_t k = 0; k < cut.size(); ++k) {
    const int i = cut[k], j = k + 1 < cut.size() ? cut[k + 1] : fine_bins;
    const Stats s = fine_all.range(i, j);
    // The breakpoint halfway between the last value below it and the first above it.
    double position = 0;
    if (k > 0) {
      double below = -kInf, above = kInf;
      for (int b = i - 1; b >= cut[k - 1] && below == -kInf; --b)
        if (fine_all.p[b + 1].tmax > -kInf) below = fine_all.p[b + 1].tmax;
      for (int b = i; b < j && above == kInf; ++b)
        if (fine_all.p[b + 1].tmin < kInf) above = fine_all.p[b + 1].tmin;
      position = below > -kInf && above < kInf ? 0.5 * (below + above) : static_cast<double>(i) / fine_bins;
    }
    fit.model.positions.push_back(position);
    const Vec u = value(s);
    for (int e = 0; e < d.m; ++e) fit.model.values.push_back(u[e]);
  }
  // Each edge placed between pixels rather than bins: a fine bin on the edge still holds both
  // colours; the split between sorted pixels that costs least, with the bands' values fixed.
  const auto pixel_error = [&](size_t k, size_t band) {
    double e = 0;
    for (int c = 0; c < 3; ++c) {
      double v = d.y[k * 3 + c];
      for (int q = 0; q < d.m; ++q) v -= d.r[(k * 3 + c) * d.m + q] * fit.model.values[band * d.m + q];
      e += v * v;
    }
    return e;
  };
  for (size_t band = 1; band < fit.model.positions.size(); ++band) {
    const double p = fit.model.positions[band], reach = 2.0 / fine_bins;
    const double lo = std::max(fit.model.positions[band - 1], p - reach);
    const double hi = band + 1 < fit.model.positions.size() ? std::min(fit.model.positions[band + 1], p + reach) : p + reach;
    std::vector<std::pair<float, size_t>> near;
    for (size_t k = 0; k < d.size(); ++k)
      if (d.t[k] > lo && d.t[k] < hi) near.emplace_back(d.t[k], k);
    if (near.size() < 2) continue;
    std::sort(near.begin(), near.end());
    // Split before index i: pixels [0, i) take the band below, [i, n) this band.
    double cost_right = 0;
    for (const auto& [t, k] : near) cost_right += pixel_error(k, band);
    double left = 0, best = cost_right;
    size_t best_i = 0;
    for (size_t i = 1; i <= near.size(); ++i) {
      left += pixel_error(near[i - 1].second, band - 1);
      cost_right -= pixel_error(near[i - 1].second, band);
      if (left + cost_right < best - 1e-12) best = left + cost_right, best_i = i;
    }
    if (best_i == 0) fit.model.positions[band] = 0.5 * (lo + near[0].first);
    else if (best_i == near.size()) fit.model.positions[band] = 0.5 * (near.back().first + hi);
    else fit.model.positions[band] = 0.5 * (near[best_i - 1].first + near[best_i].first);
  }
  // The bands' values again, from the pixels each now holds.
  std::vector<Stats> held(fit.model.positions.size(), Stats(d.m));
  for (size_t k = 0; k < d.size(); ++k) {
    size_t band = 0;
    while (band + 1 < fit.model.positions.size() && fit.model.positions[band + 1] <= d.t[k]) ++band;
    for (int c = 0; c < 3; ++c) {
      Eigen::Map<const Eigen::VectorXf> row(&d.r[(k * 3 + c) * d.m], d.m);
      held[band].G += row.cast<double>() * row.cast<double>().transpose();
      held[band].b += row.cast<double>() * static_cast<double>(d.y[k * 3 + c]);
    }
    held[band].count += 1;
  }
  for (size_t band = 0; band < held.size(); ++band)
    if (held[band].count > 0.5) {
      const Vec u = value(held[band]);
      for (int e = 0; e < d.m; ++e) fit.model.values[band * d.m + e] = u[e];
    }
  // Neighbours that came out the same once their pixels were split exactly were one band.
  for (size_t band = fit.model.positions.size(); band-- > 1;) {
    double diff = 0;
    for (int e = 0; e < d.m; ++e) diff = std::max(diff, std::abs(fit.model.values[band * d.m + e] - fit.model.values[(band - 1) * d.m + e]));
    if (diff < 2e-3) {
      fit.model.positions.erase(fit.model.positions.begin() + static_cast<long>(band));
      fit.model.values.erase(fit.model.values.begin() + static_cast<long>(band * d.m), fit.model.values.begin() + static_cast<long>((band + 1) * d.m));
    }
  }
  for (size_t k = 0; k < d.size(); ++k) {
    const std::vector<double> u = fit.model.at(d.t[k]);
    for (int c = 0; c < 3; ++c) {
      double v = d.y[k * 3 + c];
      for (int q = 0; q < d.m; ++q) v -= d.r[(k * 3 + c) * d.m + q] * u[q];
      fit.train_sse += v * v;
    }
  }
  soften(d, fit);
  return fit;
}

double screen_error(const MapData& d, int bins, int segments) {
  const std::vector<Prefix> p = binned(d, bins, true);
  const auto segs = segment(p[1], nullptr, segments);
  for (int s = segments; s >= 1; --s) {
    if (segs[s].empty()) continue;
    double e = 0;
    for (size_t k = 0; k < segs[s].size(); ++k)
      e += cost(p[1].range(segs[s][k], k + 1 < segs[s].size() ? segs[s][k + 1] : bins));
    return e;
  }
  return kInf;
}

}  // namespace stylfit
