// The per-vertex mean curvature estimator (mesh_curvature.h) against shapes whose curvature is
// known: a sphere (1 / r), a cylinder (1 / 2r), a plane (0), and the same sphere with split,
// flat-shaded vertices (the estimate welds them, so it does not change).
#include <gtest/gtest.h>

#include <cmath>

#include "stylrun/mesh.h"
#include "stylrun/mesh_curvature.h"

namespace stylrun {
namespace {

double mean_abs_error(const std::vector<float>& h, double expected) {
  double sum = 0;
  for (float v : h) sum += std::abs(v - expected);
  return sum / static_cast<double>(h.size());
}

Mesh scaled(Mesh m, float s) {
  for (glm::vec3& p : m.positions) p *= s;
  return m;
}

TEST(MeshCurvature, ASphereOfRadiusRHasOneOverR) {
  for (float r : {0.05f, 1.0f, 20.0f}) {
    const std::vector<float> h = mean_curvature(scaled(make_builtin("sphere"), r));
    EXPECT_LT(mean_abs_error(h, 1.0 / r), 0.02 / r) << "radius " << r;
  }
}

TEST(MeshCurvature, ACylinderHasOneOverTwoR) {
  // An open cylinder of radius 0.5 along Y, 64 segments by 8 rows, outward normals (winding CCW
  // from outside). Its rim vertices see one ring of faces only; the estimate holds in between.
  Mesh m;
  const int segments = 64, rows = 8;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < segments; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / segments;
      m.positions.emplace_back(0.5f * std::cos(a), static_cast<float>(j) / rows, -0.5f * std::sin(a));
    }
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = j * segments + i, b = j * segments + (i + 1) % segments, c = a + segments, d = b + segments;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  const std::vector<float> h = mean_curvature(m);
  for (int j = 1; j < rows; ++j)
    for (int i = 0; i < segments; ++i) EXPECT_NEAR(h[j * segments + i], 1.0, 0.02) << j << "," << i;
}

TEST(MeshCurvature, APlaneIsFlat) {
  for (float v : mean_curvature(make_builtin("plane"))) EXPECT_NEAR(v, 0.0f, 1e-6f);
}

TEST(MeshCurvature, SplitFlatShadedVerticesAreWelded) {
  const Mesh smooth = make_builtin("sphere");
  Mesh split;  // every triangle with its own three vertices, as flat-shaded glTF has them
  for (uint32_t i : smooth.indices) {
    split.indices.push_back(static_cast<uint32_t>(split.positions.size()));
    split.positions.push_back(smooth.positions[i]);
  }
  const std::vector<float> a = mean_curvature(smooth), b = mean_curvature(split);
  for (size_t k = 0; k < split.indices.size(); ++k) ASSERT_NEAR(b[k], a[smooth.indices[k]], 1e-4f) << k;
}

}  // namespace
}  // namespace stylrun

namespace stylrun {
namespace {

// The torus's seam: its two copies of each seam vertex differ in their last bits (cos 0 against
// cos 2 pi); welding within 1e-6 of the extent joins them, so the seam has the curvature of the
// rest of its ring. Torus (ring 1, tube 0.4): H = (R + 2 r cos v) / (2 r (R + r cos v)).
TEST(MeshCurvature, TheTorusSeamIsWelded) {
  const Mesh torus = make_builtin("torus");
  const std::vector<float> h = mean_curvature(torus);
  double worst = 0;
  for (size_t i = 0; i < torus.vertex_count(); ++i) {
    const glm::vec3 p = torus.positions[i];
    const double ring = std::sqrt(double{p.x} * p.x + double{p.z} * p.z);
    const double cos_v = (ring - 1.0) / 0.4;
    const double expected = (1.0 + 2 * 0.4 * cos_v) / (2 * 0.4 * (1.0 + 0.4 * cos_v));
    worst = std::max(worst, std::abs(h[i] - expected));
  }
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace stylrun
