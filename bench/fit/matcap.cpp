#include "matcap.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace benchfit {
namespace {

// The four grid nodes around (nx, ny) and their bilinear weights.
void weights(int n, double nx, double ny, int idx[4], double w[4]) {
  const double gx = std::clamp((nx + 1) * 0.5, 0.0, 1.0) * (n - 1), gy = std::clamp((ny + 1) * 0.5, 0.0, 1.0) * (n - 1);
  const int x = std::min(static_cast<int>(gx), n - 2), y = std::min(static_cast<int>(gy), n - 2);
  const double fx = gx - x, fy = gy - y;
  idx[0] = y * n + x, idx[1] = y * n + x + 1, idx[2] = (y + 1) * n + x, idx[3] = (y + 1) * n + x + 1;
  w[0] = (1 - fx) * (1 - fy), w[1] = fx * (1 - fy), w[2] = (1 - fx) * fy, w[3] = fx * fy;
}

using Sparse = Eigen::SparseMatrix<double>;

}  // namespace

std::array<double, 3> Matcap::at(double nx, double ny) const {
  int idx[4];
  double w[4];
  weights(n, nx, ny, idx, w);
  std::array<double, 3> c{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int ch = 0; ch < 3; ++ch) c[ch] += w[k] * rgb[idx[k] * 3 + ch];
  for (double& v : c) v = std::clamp(v, 0.0, 1.0);
  return c;
}

Matcap fit_matcap(const std::vector<MatcapPixel>& pixels, int folds, int n) {
  const int u = n * n;
  std::vector<std::vector<Eigen::Triplet<double>>> trip(folds);
  std::vector<Eigen::MatrixXd> rhs(folds, Eigen::MatrixXd::Zero(u, 3));
  std::vector<double> yy(folds, 0);
  std::vector<size_t> count(folds, 0);
  for (const MatcapPixel& p : pixels) {
    int idx[4];
    double w[4];
    weights(n, p.nx, p.ny, idx, w);
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) trip[p.fold].emplace_back(idx[a], idx[b], w[a] * w[b]);
      for (int c = 0; c < 3; ++c) rhs[p.fold](idx[a], c) += w[a] * p.rgb[c];
    }
    for (int c = 0; c < 3; ++c) yy[p.fold] += double(p.rgb[c]) * p.rgb[c];
    ++count[p.fold];
  }
  std::vector<Sparse> G(folds, Sparse(u, u));
  Sparse all(u, u);
  Eigen::MatrixXd all_rhs = Eigen::MatrixXd::Zero(u, 3);
  for (int f = 0; f < folds; ++f) {
    G[f].setFromTriplets(trip[f].begin(), trip[f].end());
    all += G[f];
    all_rhs += rhs[f];
  }
  // Second differences along x and along y.
  std::vector<Eigen::Triplet<double>> d;
  int row = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x + 2 < n; ++x, ++row)
      for (int k = 0; k < 3; ++k) d.emplace_back(row, y * n + x + k, k == 1 ? -2 : 1);
  for (int y = 0; y + 2 < n; ++y)
    for (int x = 0; x < n; ++x, ++row)
      for (int k = 0; k < 3; ++k) d.emplace_back(row, (y + k) * n + x, k == 1 ? -2 : 1);
  Sparse D(row, u);
  D.setFromTriplets(d.begin(), d.end());
  const Sparse P = Sparse(D.transpose()) * D;
  Sparse I(u, u);
  I.setIdentity();
  const double scale = std::max(all.diagonal().mean(), 1e-12);
  auto solve = [&](const Sparse& g, const Eigen::MatrixXd& b, double lambda) {
    const Sparse A = g + (lambda * scale) * P + (1e-9 * scale) * I;
    Eigen::SimplicialLDLT<Sparse> ldlt(A);
    return Eigen::MatrixXd(ldlt.solve(b));
  };
  Matcap m;
  m.n = n;
  double best = std::numeric_limits<double>::infinity();
  for (double lambda : {1e-6, 1e-4, 1e-2, 1.0, 1e2}) {
    double cv = 0;
    for (int f = 0; f < folds; ++f) {
      if (!count[f]) continue;
      const Eigen::MatrixXd x = solve(all - G[f], all_rhs - rhs[f], lambda);
      // The held-out yy term is the same for every lambda: left out of the comparison.
      for (int c = 0; c < 3; ++c) cv += x.col(c).dot(G[f] * x.col(c)) - 2 * x.col(c).dot(rhs[f].col(c));
    }
    if (cv < best) best = cv, m.lambda = lambda;
  }
  const Eigen::MatrixXd x = solve(all, all_rhs, m.lambda);
  m.rgb.resize(static_cast<size_t>(u) * 3);
  for (int k = 0; k < u; ++k)
    for (int c = 0; c < 3; ++c) m.rgb[k * 3 + c] = x(k, c);
  return m;
}

}  // namespace benchfit
