#include "stylrun/mesh_curvature.h"

#include "mesh_smoothing_solve.h"
#include "mesh_weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace stylrun {
namespace {

// The filter passes of the mean curvature at a scale. One step, 1 / (1 + t k^2) on a wave of
// number k, leaves a second derivative's fine noise (k^2 times the bump's height) at a level
// that no longer falls with k; each more pass divides it by t k^2 again.
constexpr int kCurvaturePasses = 2;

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

std::vector<float> mean_curvature(const Mesh& mesh, double scale) {
  const WeldedMesh w = weld_mesh(mesh);
  const std::vector<glm::dvec3> normals = area_weighted_normals(w);
  const std::vector<glm::dvec3>& points = w.points;
  std::vector<double> sum(points.size(), 0.0), weight(points.size(), 0.0);
  for (const std::array<uint32_t, 3>& v : w.faces) {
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
  std::vector<double> h(points.size());
  for (size_t i = 0; i < h.size(); ++i) h[i] = weight[i] > 0 ? sum[i] / weight[i] : 0.0;
  // At a scale, the field filtered as the normals are (twice, kCurvaturePasses): the mean
  // curvature of the smoothed normals (H = -div n / 2, and the filter commutes with div), without
  // the bumps that the edges of the unsmoothed positions would put back into a fit against them.
  for (int pass = 0; scale > 0 && pass < kCurvaturePasses; ++pass) smooth_welded_fields(w, scale, 1, h);
  std::vector<float> out(mesh.vertex_count(), 0.0f);
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(h[w.weld[i]]);
  return out;
}

std::vector<float> mean_curvature(const Mesh& mesh) { return mean_curvature(mesh, mesh.surface_scale); }

}  // namespace stylrun
