#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

// Signed volume by the divergence theorem: positive only for outward-facing closed surfaces.
double signed_volume(const Mesh& m) {
  double v = 0.0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::dvec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                     c = m.positions[m.indices[3 * t + 2]];
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

class Builtin : public ::testing::TestWithParam<std::string> {};

TEST_P(Builtin, HasUnitNormalsAndOrthogonalTangents) {
  const Mesh mesh = make_builtin(GetParam());
  ASSERT_GT(mesh.triangle_count(), 0u);
  ASSERT_EQ(mesh.normals.size(), mesh.vertex_count());
  ASSERT_EQ(mesh.tangents.size(), mesh.vertex_count());
  ASSERT_EQ(mesh.uvs.size(), mesh.vertex_count());
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const glm::vec3 n = mesh.normals[i], t(mesh.tangents[i]);
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << i;
    ASSERT_NEAR(glm::length(t), 1.0f, 1e-5f) << i;
    ASSERT_NEAR(glm::dot(n, t), 0.0f, 1e-5f) << i;
    ASSERT_EQ(mesh.tangents[i].w, 1.0f) << i;
  }
}

TEST_P(Builtin, WindingAgreesWithNormals) {
  const Mesh mesh = make_builtin(GetParam());
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    const glm::vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    const glm::vec3 vertex_normals = mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
    ASSERT_GT(glm::dot(face, vertex_normals), 0.0f) << "triangle " << t << " faces inwards";
  }
}

// The analytic tangent frame must be the one the uv method derives: +u and the same handedness.
// Per-vertex averages of chords lag the analytic tangent by up to half a segment (1.4 degrees
// next to the sphere's poles); the knot's tangent follows its centre line, from which the u
// lines stray by up to 8 degrees.
TEST_P(Builtin, AnalyticTangentsMatchTheUvDerivedOnes) {
  const float min_cos = std::cos(glm::radians(GetParam() == "knot" ? 9.0f : 2.0f));
  const Mesh mesh = make_builtin(GetParam());
  Mesh derived = mesh;
  derived.tangents.clear();
  compute_tangents(derived);
  std::vector<bool> used(mesh.vertex_count(), false);  // unreferenced pole copies keep the fallback
  for (uint32_t i : mesh.indices) used[i] = true;
  size_t agree = 0, considered = 0;
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    if (!used[i]) continue;
    ++considered;
    const float d = glm::dot(glm::vec3(mesh.tangents[i]), glm::vec3(derived.tangents[i]));
    agree += d > min_cos && mesh.tangents[i].w == derived.tangents[i].w;
  }
  EXPECT_EQ(agree, considered);
  EXPECT_GT(considered, mesh.vertex_count() * 99 / 100);
}

INSTANTIATE_TEST_SUITE_P(All, Builtin, ::testing::Values("sphere", "torus", "knot", "plane"));

TEST(BuiltinShapes, HaveTheDocumentedGeometry) {
  const Mesh sphere = make_builtin("sphere");
  for (size_t i = 0; i < sphere.vertex_count(); ++i) {
    ASSERT_NEAR(glm::length(sphere.positions[i]), 1.0f, 1e-6f);
    ASSERT_LT(glm::distance(sphere.positions[i], sphere.normals[i]), 1e-6f);
  }
  // Inscribed polyhedra fall slightly short of the analytic volume.
  EXPECT_NEAR(signed_volume(sphere), 4.0 / 3.0 * std::numbers::pi, 0.01 * 4.0 / 3.0 * std::numbers::pi);
  const BoundingSphere bounds = bounding_sphere(sphere);
  EXPECT_LT(glm::length(bounds.center), 1e-6f);
  EXPECT_NEAR(bounds.radius, 1.0f, 1e-6f);

  const Mesh torus = make_builtin("torus");
  EXPECT_NEAR(signed_volume(torus), 2.0 * std::numbers::pi * std::numbers::pi * 1.0 * 0.4 * 0.4, 0.01 * 2.0 * std::numbers::pi * std::numbers::pi * 0.16);
  EXPECT_NEAR(bounding_sphere(torus).radius, 1.4f, 1e-4f);

  // A tube of radius r along a closed curve of length L encloses pi r^2 L (Pappus).
  // The (2,3) centre line with ring 1 and amplitude 0.4, measured numerically.
  double length = 0.0;
  constexpr int kSteps = 100000;
  auto centre = [](double s) {
    const double r = 1.0 + 0.4 * std::cos(3.0 * s);
    return glm::dvec3(r * std::sin(2.0 * s), 0.4 * std::sin(3.0 * s), r * std::cos(2.0 * s));
  };
  for (int i = 0; i < kSteps; ++i) length += glm::distance(centre(2 * std::numbers::pi * i / kSteps), centre(2 * std::numbers::pi * (i + 1) / kSteps));
  const double tube = std::numbers::pi * 0.25 * 0.25 * length;
  EXPECT_NEAR(signed_volume(make_builtin("knot")), tube, 0.02 * tube);

  const Mesh plane = make_builtin("plane");
  EXPECT_EQ(plane.triangle_count(), 2u);
  for (const glm::vec3& n : plane.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(BuiltinShapes, UnknownNameListsTheKnownOnes) {
  try {
    make_builtin("cube");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("builtin:cube"), std::string::npos) << message;
    EXPECT_NE(message.find("sphere, torus, knot, plane"), std::string::npos) << message;
  }
  EXPECT_EQ(load_mesh("builtin:torus").triangle_count(), make_builtin("torus").triangle_count());
}

}  // namespace
}  // namespace stylrun
