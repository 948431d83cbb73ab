#include "stylrun/mesh_smoothing.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "mesh_smoothing_solve.h"
#include "stylrun/error.h"

namespace stylrun {

void smooth_welded_fields(const WeldedMesh& w, double scale, int columns, std::vector<double>& fields,
                          const SmoothingOptions& options, SmoothingReport* report) {
  if (!(scale > 0 && scale <= kMaxSurfaceScale))
    throw Error("surface scale " + std::to_string(scale) + " is outside (0, " + std::to_string(kMaxSurfaceScale) + "]");
  const size_t n = w.points.size();
  glm::dvec3 lo(0.0), hi(0.0);
  if (n > 0) lo = hi = w.points[0];
  for (const glm::dvec3& p : w.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  double radius = 0;
  for (const glm::dvec3& p : w.points) radius = std::max(radius, glm::length(p - 0.5 * (lo + hi)));
  const double t = 0.5 * (scale * radius) * (scale * radius);

  // Off-diagonal entries as triplets (six a face), the diagonal summed apart: the assembly's
  // memory is what docs/limits.md states.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(w.faces.size() * 6 + n);
  std::vector<double> mass(n, 0.0), diagonal(n, 0.0);
  for (const std::array<uint32_t, 3>& f : w.faces) {
    const double twice_area = glm::length(glm::cross(w.points[f[1]] - w.points[f[0]], w.points[f[2]] - w.points[f[0]]));
    if (!(twice_area > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = f[k], a = f[(k + 1) % 3], b = f[(k + 2) % 3];
      mass[c] += twice_area / 6;
      // Half the cotangent of the corner at c weighs the opposite edge (a, b).
      const glm::dvec3 ea = w.points[a] - w.points[c], eb = w.points[b] - w.points[c];
      const double wab = 0.5 * t * glm::dot(ea, eb) / twice_area;
      entries.emplace_back(a, b, -wab);
      entries.emplace_back(b, a, -wab);
      diagonal[a] += wab;
      diagonal[b] += wab;
    }
  }
  // A vertex on no face of positive area keeps its value: its row is the identity.
  for (double& m : mass)
    if (!(m > 0)) m = 1.0;
  for (size_t i = 0; i < n; ++i) entries.emplace_back(i, i, mass[i] + diagonal[i]);
  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(options.tolerance);
  cg.setMaxIterations(options.max_iterations);
  cg.compute(a);

  SmoothingReport r;
  for (int c = 0; c < columns; ++c) {
    Eigen::VectorXd rhs(n), guess(n);
    for (size_t i = 0; i < n; ++i) {
      guess[i] = fields[i * columns + c];
      rhs[i] = mass[i] * guess[i];
    }
    const Eigen::VectorXd x = cg.solveWithGuess(rhs, guess);
    r.iterations = std::max(r.iterations, static_cast<int>(cg.iterations()));
    r.residual = std::max(r.residual, cg.error());
    for (size_t i = 0; i < n; ++i) fields[i * columns + c] = x[i];
  }
  if (report) *report = r;
}

std::vector<glm::dvec3> smoothed_welded_normals(const WeldedMesh& w, double scale, const SmoothingOptions& options,
                                                SmoothingReport* report) {
  const std::vector<glm::dvec3> n0 = area_weighted_normals(w);
  std::vector<double> fields(n0.size() * 3);
  for (size_t i = 0; i < n0.size(); ++i)
    for (int c = 0; c < 3; ++c) fields[i * 3 + c] = n0[i][c];
  smooth_welded_fields(w, scale, 3, fields, options, report);
  std::vector<glm::dvec3> out(n0.size());
  for (size_t i = 0; i < n0.size(); ++i) {
    const glm::dvec3 v(fields[i * 3], fields[i * 3 + 1], fields[i * 3 + 2]);
    const double len = glm::length(v);
    out[i] = len > 1e-12 ? v / len : n0[i];
  }
  return out;
}

std::vector<glm::vec3> smoothed_normals(const Mesh& mesh, double scale, const SmoothingOptions& options,
                                        SmoothingReport* report) {
  const WeldedMesh w = weld_mesh(mesh);
  const std::vector<glm::dvec3> welded = smoothed_welded_normals(w, scale, options, report);
  std::vector<glm::vec3> out(mesh.vertex_count());
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::dvec3 s = welded[w.weld[i]];
    out[i] = glm::length(s) > 0 ? glm::vec3(s) : mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
  }
  return out;
}

void apply_surface_scale(Mesh& mesh, double scale) {
  if (scale == 0) return;
  mesh.normals = smoothed_normals(mesh, scale);
  for (size_t i = 0; i < mesh.tangents.size() && i < mesh.normals.size(); ++i) {
    const glm::vec3 n = mesh.normals[i], t = glm::vec3(mesh.tangents[i]);
    glm::vec3 o = t - n * glm::dot(n, t);
    // A tangent along the new normal: any direction across it, as compute_tangents' fallback.
    if (!(glm::length(o) > 1e-6f)) o = glm::cross(std::abs(n.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n);
    mesh.tangents[i] = glm::vec4(glm::normalize(o), mesh.tangents[i].w);
  }
  mesh.surface_scale = scale;
}

}  // namespace stylrun
