#include "stylrun/mesh_curvature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace stylrun {
namespace {

// Positions on a grid of 1e-6 of the mesh's extent: a seam's two copies of a vertex, computed
// from angles 0 and 2 pi, differ in their last bits.
struct Cell {
  int64_t x, y, z;
  bool operator==(const Cell&) const = default;
};

struct CellHash {
  size_t operator()(const Cell& c) const {
    return static_cast<size_t>(c.x * 73856093) ^ static_cast<size_t>(c.y * 19349663) ^ static_cast<size_t>(c.z * 83492791);
  }
};

// The symmetric 3x3 system A x = b by Cramer's rule; false when it is singular (a degenerate
// face), which then counts as flat.
bool solve3(const std::array<double, 9>& a, const std::array<double, 3>& b, std::array<double, 3>& x) {
  auto det = [](const std::array<double, 9>& m) {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  };
  const double d = det(a);
  if (!(std::abs(d) > 1e-300)) return false;
  for (int c = 0; c < 3; ++c) {
    std::array<double, 9> m = a;
    for (int r = 0; r < 3; ++r) m[r * 3 + c] = b[r];
    x[c] = det(m) / d;
  }
  return true;
}

}  // namespace

std::vector<float> mean_curvature(const Mesh& mesh) {
  // Weld: one id per occupied grid cell.
  glm::dvec3 lo(mesh.positions.empty() ? glm::vec3(0) : mesh.positions[0]), hi = lo;
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const double cell = std::max(glm::length(hi - lo), 1e-30) * 1e-6;
  std::unordered_map<Cell, uint32_t, CellHash> ids;
  std::vector<uint32_t> weld(mesh.vertex_count());
  std::vector<glm::dvec3> points;
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const glm::dvec3 q = (glm::dvec3(mesh.positions[i]) - lo) / cell;
    const Cell key{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
    auto [it, added] = ids.emplace(key, static_cast<uint32_t>(points.size()));
    if (added) points.emplace_back(mesh.positions[i]);
    weld[i] = it->second;
  }
  // Normals of the welded mesh: the sum of its faces' area vectors.
  std::vector<glm::dvec3> normals(points.size(), glm::dvec3(0.0));
  for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
    const uint32_t a = weld[mesh.indices[f]], b = weld[mesh.indices[f + 1]], c = weld[mesh.indices[f + 2]];
    const glm::dvec3 area = glm::cross(points[b] - points[a], points[c] - points[a]);
    normals[a] += area;
    normals[b] += area;
    normals[c] += area;
  }
  for (glm::dvec3& n : normals) {
    const double len = glm::length(n);
    n = len > 0 ? n / len : glm::dvec3(0.0);
  }
  std::vector<double> sum(points.size(), 0.0), weight(points.size(), 0.0);
  for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
    const uint32_t v[3] = {weld[mesh.indices[f]], weld[mesh.indices[f + 1]], weld[mesh.indices[f + 2]]};
    const glm::dvec3 area = glm::cross(points[v[1]] - points[v[0]], points[v[2]] - points[v[0]]);
    const double twice_area = glm::length(area);
    if (!(twice_area > 0)) continue;
    // The face's frame: u along an edge, w its normal.
    const glm::dvec3 w = area / twice_area;
    const glm::dvec3 u = glm::normalize(points[v[1]] - points[v[0]]);
    const glm::dvec3 t = glm::cross(w, u);
    // Least squares for II = [[e, f], [f, g]]: II (edge.u, edge.t) = (dn.u, dn.t) on each edge.
    std::array<double, 9> ata{};
    std::array<double, 3> atb{};
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = v[(k + 1) % 3], q = v[(k + 2) % 3];
      const glm::dvec3 edge = points[q] - points[p], dn = normals[q] - normals[p];
      const double eu = glm::dot(edge, u), et = glm::dot(edge, t);
      // Rows (eu, et, 0) = dn.u and (0, eu, et) = dn.t.
      const double rows[2][3] = {{eu, et, 0}, {0, eu, et}};
      const double rhs[2] = {glm::dot(dn, u), glm::dot(dn, t)};
      for (int r = 0; r < 2; ++r)
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) ata[i * 3 + j] += rows[r][i] * rows[r][j];
          atb[i] += rows[r][i] * rhs[r];
        }
    }
    std::array<double, 3> efg{};
    if (!solve3(ata, atb, efg)) continue;
    const double h = 0.5 * (efg[0] + efg[2]);
    for (uint32_t i : v) {
      sum[i] += h * twice_area;
      weight[i] += twice_area;
    }
  }
  std::vector<float> out(mesh.vertex_count(), 0.0f);
  for (size_t i = 0; i < out.size(); ++i) {
    const uint32_t id = weld[i];
    out[i] = weight[id] > 0 ? static_cast<float>(sum[id] / weight[id]) : 0.0f;
  }
  return out;
}

}  // namespace stylrun
