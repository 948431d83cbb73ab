#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

std::string error_of(Mesh mesh) {
  try {
    finish_mesh(mesh, "test mesh");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

Mesh quad() {  // the unit square in XY facing +Z, uv origin top-left
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A cube with 4 vertices per face (24 in all), each face split along a different diagonal.
Mesh split_cube() {
  Mesh m;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      const glm::vec3 n = axes[axis] * side;
      const glm::vec3 u = axes[(axis + 1) % 3], v = axes[(axis + 2) % 3] * side;  // u x v = n
      const auto base = static_cast<uint32_t>(m.positions.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        m.positions.push_back(n + c.x * u + c.y * v);
      }
      if (side > 0) m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base + 1, base + 2, base + 3});
    }
  }
  return m;
}

TEST(SmoothNormals, AreAngleWeightedAndWeldedAcrossSplitVertices) {
  Mesh cube = split_cube();
  finish_mesh(cube, "cube");
  for (size_t i = 0; i < cube.vertex_count(); ++i) {
    // Every face meets a corner at 90 degrees however it is triangulated, so angle weighting
    // gives the exact diagonal; area or uniform weighting would not.
    const glm::vec3 expected = glm::normalize(glm::sign(cube.positions[i]));
    EXPECT_LT(glm::distance(cube.normals[i], expected), 1e-6f) << i;
  }
}

TEST(SmoothNormals, FlatSheetIsFlat) {
  Mesh m = quad();
  finish_mesh(m, "quad");
  for (const glm::vec3& n : m.normals) EXPECT_LT(glm::distance(n, glm::vec3(0, 0, 1)), 1e-7f);
}

TEST(Tangents, FollowPlusUWithGltfHandedness) {
  Mesh m = quad();
  finish_mesh(m, "quad");
  for (const glm::vec4& t : m.tangents) {
    EXPECT_LT(glm::distance(glm::vec3(t), glm::vec3(1, 0, 0)), 1e-6f);
    // Bitangent = w * cross(n, t) = +Y, towards -v (up the texture).
    EXPECT_EQ(t.w, 1.0f);
  }
  Mesh mirrored = quad();
  for (glm::vec2& uv : mirrored.uvs) uv.x = 1.0f - uv.x;
  finish_mesh(mirrored, "mirrored quad");
  for (const glm::vec4& t : mirrored.tangents) {
    EXPECT_LT(glm::distance(glm::vec3(t), glm::vec3(-1, 0, 0)), 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
}

TEST(Tangents, FallBackToTheYAxisRuleWithoutUvs) {
  Mesh m = quad();
  m.uvs.clear();
  finish_mesh(m, "quad");
  for (const glm::vec4& t : m.tangents) EXPECT_LT(glm::distance(glm::vec3(t), glm::vec3(1, 0, 0)), 1e-6f);  // cross(+Y, +Z)

  Mesh floor;  // facing +Y: the rule switches to +X, cross(+X, +Y) = +Z
  floor.positions = {{0, 0, 0}, {0, 0, -1}, {1, 0, 0}};
  floor.indices = {0, 2, 1};
  finish_mesh(floor, "floor");
  EXPECT_LT(glm::distance(floor.normals[0], glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_LT(glm::distance(glm::vec3(floor.tangents[0]), glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(Tangents, GivenOnesAreReorthogonalised) {
  Mesh m = quad();
  m.normals.assign(4, glm::vec3(0, 0, 2));  // not unit: normalised
  m.tangents.assign(4, glm::vec4(1, 0, 1, -3));
  finish_mesh(m, "quad");
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
  EXPECT_LT(glm::distance(m.tangents[0], glm::vec4(1, 0, 0, -1)), 1e-6f);
}

TEST(FinishMesh, DropsDegenerateTriangles) {
  Mesh m = quad();
  m.positions.push_back({2, 2, 0});  // collinear with vertices 0 and 2
  m.uvs.push_back({0, 0});
  m.indices.insert(m.indices.end(), {0, 0, 1, 0, 2, 4, 1, 1, 1});
  EXPECT_EQ(remove_degenerate_triangles(m), 3u);
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(FinishMesh, KeepsTinyButWellShapedTriangles) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1e-6f, 0, 0}, {0, 1e-6f, 0}};
  m.indices = {0, 1, 2};
  finish_mesh(m, "tiny");
  EXPECT_EQ(m.triangle_count(), 1u);
}

TEST(FinishMesh, RejectsBadInputWithClearMessages) {
  Mesh none;
  EXPECT_NE(error_of(none).find("no triangles"), std::string::npos);

  Mesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.indices = {0, 1, 2};
  EXPECT_NE(error_of(flat).find("all 1 triangles are degenerate"), std::string::npos) << error_of(flat);

  Mesh nan = quad();
  nan.positions[2].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(error_of(nan).find("vertex 2 has a non-finite position"), std::string::npos) << error_of(nan);
  Mesh inf = quad();
  inf.positions[1].x = std::numeric_limits<float>::infinity();
  EXPECT_NE(error_of(inf).find("non-finite"), std::string::npos);

  Mesh out_of_range = quad();
  out_of_range.indices[4] = 9;
  EXPECT_NE(error_of(out_of_range).find("index 9 is out of range"), std::string::npos);

  Mesh ragged = quad();
  ragged.indices.pop_back();
  EXPECT_NE(error_of(ragged).find("not a multiple of 3"), std::string::npos);

  Mesh short_uvs = quad();
  short_uvs.uvs.pop_back();
  EXPECT_NE(error_of(short_uvs).find("3 uvs for 4 vertices"), std::string::npos) << error_of(short_uvs);
  EXPECT_NE(error_of(none).find("test mesh"), std::string::npos) << "errors name the mesh";
}

TEST(FinishMesh, RepairsZeroAndNonFiniteNormals) {
  Mesh m = quad();
  m.normals = {{0, 0, 1}, {0, 0, 0}, {NAN, 0, 0}, {0, 0, 5}};
  finish_mesh(m, "quad");
  for (const glm::vec3& n : m.normals) EXPECT_LT(glm::distance(n, glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(BoundingSphereTest, CentresOnTheBoxAndReachesEveryPoint) {
  Mesh m;
  m.positions = {{-1, 0, 0}, {3, 0, 0}, {0, 2, 0}, {0, -2, 1}};
  const BoundingSphere s = bounding_sphere(m);
  EXPECT_EQ(s.center, glm::vec3(1, 0, 0.5f));
  for (const glm::vec3& p : m.positions) EXPECT_LE(glm::distance(p, s.center), s.radius + 1e-6f);
  EXPECT_FLOAT_EQ(s.radius, glm::distance(glm::vec3(0, -2, 1), s.center));
}

TEST(LoadMesh, RejectsUnknownKinds) {
  EXPECT_THROW(load_mesh("model.fbx"), Error);
}

}  // namespace
}  // namespace stylrun
