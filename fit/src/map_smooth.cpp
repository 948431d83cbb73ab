// Smooth maps: piecewise linear on uniform knots, second-difference penalty, penalty weight by
// cross-validation over the folds (held-out samples or spatial blocks, never random pixels).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "stylfit/map_fit.h"

namespace stylfit {
namespace {

// Penalty weights tried, relative to the data's mean diagonal weight per unknown.
constexpr double kLambdas[] = {1e-6, 1e-4, 1e-2, 1, 1e2, 1e4};

struct Normal {
  Eigen::MatrixXd G;
  Eigen::VectorXd b;
  double yy = 0;
  size_t count = 0;
};

// Per-fold normal equations of the sub-problem: channel `channel` alone with a scalar row
// (diagonal data), or every channel with the full m-row (channel < 0).
std::vector<Normal> accumulate(const MapData& d, int knots, int channel) {
  const int m = channel >= 0 ? 1 : d.m;
  const int n = (knots + 1) * m;
  std::vector<Normal> folds(d.folds);
  for (Normal& f : folds) {
    f.G = Eigen::MatrixXd::Zero(n, n);
    f.b = Eigen::VectorXd::Zero(n);
  }
  double row[8];
  for (size_t k = 0; k < d.size(); ++k) {
    Normal& f = folds[d.fold[k]];
    const double x = std::clamp(static_cast<double>(d.t[k]), 0.0, 1.0) * knots;
    const int i = std::min(static_cast<int>(x), knots - 1);
    const double w[2] = {1 - (x - i), x - i};
    for (int c = 0; c < 3; ++c) {
      if (channel >= 0 && c != channel) continue;
      const double y = d.y[k * 3 + c];
      const float* r = &d.r[(k * 3 + c) * d.m];
      if (channel >= 0) row[0] = r[channel];
      else
        for (int e = 0; e < m; ++e) row[e] = r[e];
      for (int a = 0; a < 2; ++a)
        for (int e = 0; e < m; ++e) {
          const double va = w[a] * row[e];
          if (va == 0) continue;
          const int ia = (i + a) * m + e;
          f.b[ia] += va * y;
          for (int bb = 0; bb < 2; ++bb)
            for (int g = 0; g < m; ++g) f.G(ia, (i + bb) * m + g) += va * w[bb] * row[g];
        }
      f.yy += y * y;
      ++f.count;
    }
  }
  return folds;
}

Eigen::MatrixXd penalty(int knots, int m) {
  const int n = (knots + 1) * m;
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 2 <= knots; ++i)
    for (int e = 0; e < m; ++e) {
      const int idx[3] = {i * m + e, (i + 1) * m + e, (i + 2) * m + e};
      const double c[3] = {1, -2, 1};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) P(idx[a], idx[b]) += c[a] * c[b];
    }
  return P;
}

Eigen::VectorXd solve(const Eigen::MatrixXd& G, const Eigen::VectorXd& b, const Eigen::MatrixXd& P, double lambda,
                      double scale) {
  Eigen::MatrixXd A = G + (lambda * scale) * P;
  // A tiny ridge: knots that no pixel reaches and no penalty pins (both ends of an unseen range
  // are pinned by the second difference only up to a line) stay finite.
  A.diagonal().array() += 1e-9 * scale;
  return A.ldlt().solve(b);
}

double error(const Normal& f, const Eigen::VectorXd& x) {
  const double e = f.yy - 2 * x.dot(f.b) + x.dot(f.G * x);
  return std::isfinite(e) ? std::max(0.0, e) : std::numeric_limits<double>::infinity();
}

// One sub-problem: the CV error of each lambda, and the unknowns at the best one on all data.
struct Sub {
  Eigen::VectorXd x;
  double cv = 0, train = 0, lambda = 0;
};

Sub fit_sub(const MapData& d, int knots, int channel) {
  const int m = channel >= 0 ? 1 : d.m;
  std::vector<Normal> folds = accumulate(d, knots, channel);
  Normal all = folds[0];
  for (size_t f = 1; f < folds.size(); ++f) {
    all.G += folds[f].G;
    all.b += folds[f].b;
    all.yy += folds[f].yy;
    all.count += folds[f].count;
  }
  const double scale = std::max(all.G.diagonal().mean(), 1e-12);
  const Eigen::MatrixXd P = penalty(knots, m);
  Sub best;
  best.cv = std::numeric_limits<double>::infinity();
  for (double lambda : kLambdas) {
    double cv = 0;
    for (const Normal& f : folds) {
      if (f.count == 0) continue;
      const Eigen::VectorXd x = solve(all.G - f.G, all.b - f.b, P, lambda, scale);
      cv += error(f, x);
    }
    // Ties go to the larger penalty (the smoother map), as lambdas grow along the list.
    if (cv <= best.cv * (1 + 1e-9)) {
      best.cv = cv;
      best.lambda = lambda;
    }
  }
  best.x = solve(all.G, all.b, P, best.lambda, scale);
  best.train = error(all, best.x);
  return best;
}

}  // namespace

MapFit fit_smooth(const MapData& d, int knots) {
  MapFit fit;
  fit.model.banded = false;
  fit.model.m = d.m;
  for (int i = 0; i <= knots; ++i) fit.model.positions.push_back(static_cast<double>(i) / knots);
  fit.model.values.assign(static_cast<size_t>(knots + 1) * d.m, 0.0);
  fit.samples = d.size() * 3;
  fit.cv_sse = 0;
  double tmin = 1, tmax = 0;
  for (float t : d.t) tmin = std::min<double>(tmin, t), tmax = std::max<double>(tmax, t);
  if (d.diagonal) {
    for (int c = 0; c < 3; ++c) {
      const Sub s = fit_sub(d, knots, c);
      for (int i = 0; i <= knots; ++i) fit.model.values[static_cast<size_t>(i) * d.m + c] = s.x[i];
      fit.cv_sse += s.cv;
      fit.train_sse += s.train;
      fit.model.lambda = std::max(fit.model.lambda, s.lambda);
    }
  } else {
    const Sub s = fit_sub(d, knots, -1);
    for (int i = 0; i < (knots + 1) * d.m; ++i) fit.model.values[i] = s.x[i];
    fit.cv_sse = s.cv;
    fit.train_sse = s.train;
    fit.model.lambda = s.lambda;
  }
  // Beyond the values the paint shows, the map holds its last fitted value: the penalty would
  // extend it as a line, which runs out of [0, 1] on a view that sees more of the range.
  const int i0 = std::clamp(static_cast<int>(std::floor(tmin * knots)), 0, knots);
  const int i1 = std::clamp(static_cast<int>(std::ceil(tmax * knots)), i0, knots);
  for (int i = 0; i <= knots; ++i)
    if (i < i0 || i > i1)
      for (int e = 0; e < d.m; ++e)
        fit.model.values[static_cast<size_t>(i) * d.m + e] = fit.model.values[static_cast<size_t>(i < i0 ? i0 : i1) * d.m + e];
  return fit;
}

std::vector<double> MapModel::at(double t) const {
  std::vector<double> u(m, 0.0);
  if (positions.empty()) return u;
  t = std::clamp(t, 0.0, 1.0);
  if (banded) {
    size_t s = 0;
    while (s + 1 < positions.size() && positions[s + 1] <= t) ++s;
    for (int e = 0; e < m; ++e) u[e] = values[s * m + e];
    return u;
  }
  // Piecewise linear between stops at any positions (uniform knots, or soft-edged bands).
  const auto hi = std::upper_bound(positions.begin(), positions.end(), t);
  if (hi == positions.begin() || hi == positions.end()) {
    const size_t k = hi == positions.begin() ? 0 : positions.size() - 1;
    for (int e = 0; e < m; ++e) u[e] = values[k * m + e];
    return u;
  }
  const size_t i = static_cast<size_t>(hi - positions.begin()) - 1;
  const double span = positions[i + 1] - positions[i], w = span > 0 ? (t - positions[i]) / span : 1;
  for (int e = 0; e < m; ++e) u[e] = (1 - w) * values[i * m + e] + w * values[(i + 1) * m + e];
  return u;
}

MapFit fit_map(const MapData& data, const MapFitOptions& o) {
  MapFit best;
  // Coupled unknowns (alpha and alpha times colour) make one system four times as large: half the
  // knots keep it as cheap as the base's three channel systems.
  if (o.smooth) best = fit_smooth(data, data.diagonal ? o.knots : o.knots / 2);
  if (o.banded) {
    MapFit b = fit_banded(data, o.bins, o.max_segments);
    // Bands win unless the smooth map is clearly better (25 % less held-out error: eight bands approximating a smooth ramp under noise of 0.03 lose by more): blurred
    // paint favours a smooth map's ramps at the edges on the paint itself, while the sharp bands
    // it was blurred from are what a held-out render needs.
    if (!o.smooth || b.cv_sse < 1.25 * best.cv_sse) best = std::move(b);
  }
  return best;
}

}  // namespace stylfit
