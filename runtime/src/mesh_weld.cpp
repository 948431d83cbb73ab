#include "mesh_weld.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace stylrun {
namespace {

struct Cell {
  int64_t x, y, z;
  bool operator==(const Cell&) const = default;
};

struct CellHash {
  size_t operator()(const Cell& c) const {
    return static_cast<size_t>(c.x * 73856093) ^ static_cast<size_t>(c.y * 19349663) ^
           static_cast<size_t>(c.z * 83492791);
  }
};

}  // namespace

WeldedMesh weld_mesh(const Mesh& mesh) {
  glm::dvec3 lo(mesh.positions.empty() ? glm::vec3(0) : mesh.positions[0]), hi = lo;
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const double cell = std::max(glm::length(hi - lo), 1e-30) * 1e-6;
  std::unordered_map<Cell, uint32_t, CellHash> ids;
  WeldedMesh w;
  w.weld.resize(mesh.vertex_count());
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const glm::dvec3 q = (glm::dvec3(mesh.positions[i]) - lo) / cell;
    const Cell key{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
    auto [it, added] = ids.emplace(key, static_cast<uint32_t>(w.points.size()));
    if (added) w.points.emplace_back(mesh.positions[i]);
    w.weld[i] = it->second;
  }
  w.faces.reserve(mesh.triangle_count());
  for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3)
    w.faces.push_back({w.weld[mesh.indices[f]], w.weld[mesh.indices[f + 1]], w.weld[mesh.indices[f + 2]]});
  return w;
}

std::vector<glm::dvec3> area_weighted_normals(const WeldedMesh& w) {
  std::vector<glm::dvec3> normals(w.points.size(), glm::dvec3(0.0));
  for (const auto& [a, b, c] : w.faces) {
    const glm::dvec3 area = glm::cross(w.points[b] - w.points[a], w.points[c] - w.points[a]);
    normals[a] += area;
    normals[b] += area;
    normals[c] += area;
  }
  for (glm::dvec3& n : normals) {
    const double len = glm::length(n);
    n = len > 0 ? n / len : glm::dvec3(0.0);
  }
  return normals;
}

}  // namespace stylrun
