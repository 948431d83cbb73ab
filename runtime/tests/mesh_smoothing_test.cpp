// The surface smoothing (mesh_smoothing.h) on shapes whose smoothed normals are known: a sphere
// keeps its radial normals at every scale, a bumpy sphere loses its bumps at a scale wider than
// them, the mean curvature at a scale reads the sphere under the bumps, and the bunny and a
// simplified copy of it (meshoptimizer) agree at the same scale. The independent sparse-solve
// reference is tests/independent/smoothing_reference_test.cpp.
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>

#include "stylrun/error.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_curvature.h"
#include "stylrun/mesh_smoothing.h"
#include "test_support.h"

namespace stylrun {
namespace {

double degrees_between(glm::vec3 a, glm::vec3 b) {
  return glm::degrees(
      std::acos(std::clamp(static_cast<double>(glm::dot(glm::normalize(a), glm::normalize(b))), -1.0, 1.0)));
}

// A UV sphere of radius 1 whose radius is 1 + amplitude * sin(k x) sin(k y) sin(k z).
Mesh bumpy_sphere(float amplitude, float k, int rings = 96, int segments = 192) {
  Mesh m;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i <= segments; ++i) {
      const float theta = 3.14159265f * static_cast<float>(j) / rings,
                  phi = 6.2831853f * static_cast<float>(i) / segments;
      const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      m.positions.push_back(d * (1.0f + amplitude * std::sin(k * d.x) * std::sin(k * d.y) * std::sin(k * d.z)));
    }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  finish_mesh(m, "bumpy sphere");
  return m;
}

double worst_radial_error(const Mesh& m, const std::vector<glm::vec3>& normals) {
  double worst = 0;
  for (size_t i = 0; i < normals.size(); ++i) worst = std::max(worst, degrees_between(normals[i], m.positions[i]));
  return worst;
}

TEST(MeshSmoothing, ASphereKeepsItsRadialNormalsAtEveryScale) {
  const Mesh sphere = bumpy_sphere(0.0f, 0.0f);
  for (double s : {0.01, 0.1, 1.0})
    EXPECT_LT(worst_radial_error(sphere, smoothed_normals(sphere, s)), 0.5) << "scale " << s;
}

TEST(MeshSmoothing, BumpsNarrowerThanTheScaleAreSmoothedAway) {
  const Mesh bumpy = bumpy_sphere(0.01f, 30.0f);
  EXPECT_GT(worst_radial_error(bumpy, bumpy.normals), 15.0);  // the mesh's own normals follow every bump
  SmoothingReport report;
  EXPECT_LT(worst_radial_error(bumpy, smoothed_normals(bumpy, 0.1, {}, &report)), 3.0);
  EXPECT_LT(report.iterations, SmoothingOptions{}.max_iterations);
  EXPECT_LE(report.residual, SmoothingOptions{}.tolerance);
  // A scale finer than the bumps keeps them.
  EXPECT_GT(worst_radial_error(bumpy, smoothed_normals(bumpy, 0.002)), 10.0);
}

TEST(MeshSmoothing, TheMeanCurvatureAtAScaleReadsTheShapeUnderTheBumps) {
  const Mesh bumpy = bumpy_sphere(0.01f, 30.0f);
  auto deviation = [](const std::vector<float>& h) {  // mean |H - 1|, the sphere's 1 / r
    double sum = 0;
    for (float v : h) sum += std::abs(v - 1.0) / static_cast<double>(h.size());
    return sum;
  };
  const std::vector<float> raw = mean_curvature(bumpy), smooth = mean_curvature(bumpy, 0.1);
  std::printf("mean |H - 1|: %.3f raw, %.3f at scale 0.1\n", deviation(raw), deviation(smooth));
  // Measured 1.62 and 0.028 (one filter pass instead of two left 0.17).
  EXPECT_GT(deviation(raw), 1.0);
  EXPECT_LT(deviation(smooth), 0.1);
}

TEST(MeshSmoothing, AScaleOutsideItsRangeIsRefused) {
  const Mesh sphere = make_builtin("sphere");
  for (double s : {0.0, -0.1, 1.5, std::nan("")}) {
    try {
      smoothed_normals(sphere, s);
      ADD_FAILURE() << "scale " << s << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("surface scale"), std::string::npos) << e.what();
    }
  }
}

// Issue #31's tessellation independence: the bunny (35k vertices) and a copy simplified to a
// quarter of its triangles, which keeps a subset of its vertices where they are; at a scale the
// normals at the kept vertices agree within the bound docs/style-format.md states.
TEST(MeshSmoothing, TheBunnyAndASimplifiedCopyAgreeAtTheSameScale) {
  const std::filesystem::path file = test::mesh_dir() / "stanford-bunny.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "sample meshes not found at " << test::mesh_dir();
  const Mesh bunny = load_mesh(file.string());
  Mesh coarse = bunny;
  coarse.indices.resize(bunny.indices.size());
  coarse.indices.resize(meshopt_simplify(coarse.indices.data(), bunny.indices.data(), bunny.indices.size(),
                                         &bunny.positions[0].x, bunny.vertex_count(), sizeof(glm::vec3),
                                         bunny.indices.size() / 4, 0.01f));
  ASSERT_LT(coarse.indices.size(), bunny.indices.size() / 3);
  std::vector<bool> kept(bunny.vertex_count(), false);
  for (uint32_t i : coarse.indices) kept[i] = true;
  // Measured (mean, 99th percentile, worst in degrees): 0.02: 1.47, 6.5, 17.7; 0.05: 0.69, 3.7, 10.2;
  // 0.1: 0.36, 2.1, 6.0. The worst are a few vertices beside the bunny's holes, whose rims the
  // simplifier moves.
  const struct { double scale, mean, p99; } bounds[] = {{0.02, 2.0, 8.0}, {0.05, 1.0, 4.5}, {0.1, 0.5, 2.5}};
  for (const auto& b : bounds) {
    const std::vector<glm::vec3> fine = smoothed_normals(bunny, b.scale), rough = smoothed_normals(coarse, b.scale);
    std::vector<double> e;
    for (size_t i = 0; i < kept.size(); ++i)
      if (kept[i]) e.push_back(degrees_between(fine[i], rough[i]));
    std::sort(e.begin(), e.end());
    double mean = 0;
    for (double x : e) mean += x / static_cast<double>(e.size());
    const double p99 = e[e.size() * 99 / 100];
    std::printf("scale %.2f: %zu kept vertices, mean %.3f deg, p99 %.3f deg, worst %.3f deg\n", b.scale, e.size(), mean,
                p99, e.back());
    EXPECT_LT(mean, b.mean) << "scale " << b.scale;
    EXPECT_LT(p99, b.p99) << "scale " << b.scale;
  }
}

}  // namespace
}  // namespace stylrun
