#include "smoothing_reference.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace stylc::independent {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

std::vector<Vec3> reference_smoothed_normals(const std::vector<Vec3>& positions, const std::vector<uint32_t>& triangles,
                                             double scale) {
  // The format's one surface: positions equal on the grid of 1e-6 of the mesh's extent (the
  // diagonal of its box, from its low corner) are one vertex, so a seam's two copies join.
  Vec3 box_lo = positions.at(0), box_hi = positions.at(0);
  for (const Vec3& p : positions)
    for (int k = 0; k < 3; ++k) box_lo[k] = std::min(box_lo[k], p[k]), box_hi[k] = std::max(box_hi[k], p[k]);
  const double cell = std::max(norm(sub(box_hi, box_lo)), 1e-30) * 1e-6;
  std::map<std::array<long long, 3>, int> ids;
  std::vector<int> id(positions.size());
  std::vector<Vec3> points;
  for (size_t i = 0; i < positions.size(); ++i) {
    std::array<long long, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = std::llround((positions[i][k] - box_lo[k]) / cell);
    auto [it, added] = ids.emplace(key, static_cast<int>(points.size()));
    if (added) points.push_back(positions[i]);
    id[i] = it->second;
  }
  const int n = static_cast<int>(points.size());
  // The bounding radius: from the centre of the axis-aligned box to the farthest vertex.
  Vec3 lo = points.at(0), hi = points.at(0);
  for (const Vec3& p : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const Vec3 centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double radius = 0;
  for (const Vec3& p : points) radius = std::max(radius, norm(sub(p, centre)));
  const double t = (scale * radius) * (scale * radius) / 2;

  std::vector<double> area(n, 0.0);
  std::vector<Vec3> n0(n, Vec3{0, 0, 0});
  std::vector<Eigen::Triplet<double>> stiffness;
  for (size_t f = 0; f + 2 < triangles.size(); f += 3) {
    const int v[3] = {id[triangles[f]], id[triangles[f + 1]], id[triangles[f + 2]]};
    const Vec3 normal = cross(sub(points[v[1]], points[v[0]]), sub(points[v[2]], points[v[0]]));
    const double a = norm(normal) / 2;
    if (!(a > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      area[v[k]] += a / 3;
      for (int c = 0; c < 3; ++c) n0[v[k]][c] += normal[c];
    }
    // Corner k faces the edge (k+1, k+2): cot = (b^2 + c^2 - e^2) / (4 area), b and c its sides.
    for (int k = 0; k < 3; ++k) {
      const int i = v[(k + 1) % 3], j = v[(k + 2) % 3];
      const double b = norm(sub(points[i], points[v[k]])), c = norm(sub(points[j], points[v[k]]));
      const double e = norm(sub(points[i], points[j]));
      const double w = (b * b + c * c - e * e) / (4 * a) / 2;
      stiffness.emplace_back(i, j, -w);
      stiffness.emplace_back(j, i, -w);
      stiffness.emplace_back(i, i, w);
      stiffness.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> l(n, n), m(n, n);
  l.setFromTriplets(stiffness.begin(), stiffness.end());
  std::vector<Eigen::Triplet<double>> diagonal;
  for (int i = 0; i < n; ++i) diagonal.emplace_back(i, i, area[i] > 0 ? area[i] : 1.0);
  m.setFromTriplets(diagonal.begin(), diagonal.end());
  Eigen::SparseMatrix<double> a = m + t * l;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) throw std::runtime_error("smoothing reference: factorisation failed");
  Eigen::MatrixXd rhs(n, 3);
  for (int i = 0; i < n; ++i) {
    const double len = norm(n0[i]);
    for (int c = 0; c < 3; ++c) rhs(i, c) = len > 0 ? n0[i][c] / len : 0.0;
  }
  const Eigen::MatrixXd x = solver.solve(m * rhs);
  std::vector<Vec3> out(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector3d r = x.row(id[i]).transpose();
    const double len = r.norm();
    out[i] = len > 0 ? Vec3{r[0] / len, r[1] / len, r[2] / len} : Vec3{0, 0, 0};
  }
  return out;
}

}  // namespace stylc::independent
