// stylrun's surface smoothing (conjugate gradients, runtime/src/mesh_smoothing.cpp) against the
// independent exact solve (smoothing_reference.h) on the bunny at three scales: the bound is the
// one docs/style-format.md ("Surface scale") states for SmoothingOptions' defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "smoothing_reference.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_smoothing.h"

namespace stylc::independent {
namespace {

// The worst angle between stylrun's normals and the exact ones, and the mean, in degrees.
std::pair<double, double> compare(const stylrun::Mesh& mesh, double s) {
  std::vector<Vec3> positions;
  for (const glm::vec3& p : mesh.positions) positions.push_back({p.x, p.y, p.z});
  const std::vector<Vec3> exact = reference_smoothed_normals(positions, mesh.indices, s);
  const std::vector<glm::vec3> fast = stylrun::smoothed_normals(mesh, s);
  double worst = 0, sum = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double d = exact[i][0] * fast[i].x + exact[i][1] * fast[i].y + exact[i][2] * fast[i].z;
    const double e = std::acos(std::clamp(d / glm::length(fast[i]), -1.0, 1.0)) * 180 / 3.14159265358979;
    worst = std::max(worst, e);
    sum += e;
  }
  return {worst, sum / static_cast<double>(exact.size())};
}

// The knot's seams (copies of a vertex a few ulps apart) are welded by both.
TEST(SmoothingReference, StylrunsIterativeSolveMatchesTheExactOneOnTheKnot) {
  const auto [worst, mean] = compare(stylrun::make_builtin("knot"), 0.05);
  std::printf("knot, scale 0.05: mean %.4f deg, worst %.4f deg\n", mean, worst);
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(worst, 0.25);
}

TEST(SmoothingReference, StylrunsIterativeSolveMatchesTheExactOneOnTheBunny) {
  const std::filesystem::path file = std::filesystem::path(STYLRUN_TEST_MESH_DIR) / "stanford-bunny.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "sample meshes not found at " << STYLRUN_TEST_MESH_DIR;
  const stylrun::Mesh bunny = stylrun::load_mesh(file.string());
  for (double s : {0.02, 0.05, 0.1}) {
    const auto [worst, mean] = compare(bunny, s);
    std::printf("scale %.2f: mean %.4f deg, worst %.4f deg\n", s, mean, worst);
    // Measured with the default tolerance (1e-4): mean 0.0025 deg at each scale, worst 0.11 deg
    // (0.02), 0.023 (0.05), 0.016 (0.1).
    EXPECT_LT(mean, 0.01) << "scale " << s;
    EXPECT_LT(worst, 0.25) << "scale " << s;
  }
}

}  // namespace
}  // namespace stylc::independent
