#include <sys/stat.h>

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/mesh.h"
#include "test_support.h"

namespace stylrun {
namespace {

using test::TempDir;
using test::write_file;

std::string error_of(const std::string& source) {
  try {
    load_mesh(source);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_well_formed(const Mesh& mesh) {
  ASSERT_GT(mesh.triangle_count(), 0u);
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    ASSERT_NEAR(glm::length(mesh.normals[i]), 1.0f, 1e-5f) << i;
    ASSERT_NEAR(glm::dot(mesh.normals[i], glm::vec3(mesh.tangents[i])), 0.0f, 1e-5f) << i;
  }
}

// --- the shared sample meshes ------------------------------------------------------------

class SampleMesh : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(file(".gltf"))) GTEST_SKIP() << "sample meshes not found at " << test::mesh_dir();
  }
  std::filesystem::path file(const std::string& ext) const { return test::mesh_dir() / (GetParam() + ext); }
};

TEST_P(SampleMesh, GltfLoadsWithUnitNormals) {
  const auto path = file(".gltf");
  const Mesh mesh = load_mesh(path.string());
  expect_well_formed(mesh);
  const BoundingSphere bounds = bounding_sphere(mesh);
  EXPECT_GT(bounds.radius, 0.0f);
  // Smooth normals of a closed, outward-facing mesh point away from its centre on average.
  double outward = 0.0;
  for (size_t i = 0; i < mesh.vertex_count(); ++i) outward += glm::dot(mesh.normals[i], glm::normalize(mesh.positions[i] - bounds.center));
  EXPECT_GT(outward / mesh.vertex_count(), 0.3);
}

TEST_P(SampleMesh, ObjLoadsAndMatchesTheGltf) {
  const auto obj = file(".obj");
  const Mesh from_obj = load_mesh(obj.string());
  expect_well_formed(from_obj);
  const Mesh from_gltf = load_mesh(file(".gltf").string());
  const BoundingSphere a = bounding_sphere(from_obj), b = bounding_sphere(from_gltf);
  EXPECT_LT(glm::distance(a.center, b.center), 0.01f * b.radius);
  EXPECT_NEAR(a.radius, b.radius, 0.01f * b.radius);
}

INSTANTIATE_TEST_SUITE_P(Shared, SampleMesh, ::testing::Values("spot", "stanford-bunny", "suzanne", "teapot"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// --- hand-written glTF files -------------------------------------------------------------

std::string bytes_of(const std::vector<float>& floats, const std::vector<uint16_t>& shorts = {}) {
  std::string out(floats.size() * 4 + shorts.size() * 2, '\0');
  std::memcpy(out.data(), floats.data(), floats.size() * 4);
  if (!shorts.empty()) std::memcpy(out.data() + floats.size() * 4, shorts.data(), shorts.size() * 2);
  return out;
}

// One triangle in the plane x + y = 0 with its normal, under `nodes_json` (which must place
// mesh 0). Returns the .gltf path.
std::filesystem::path write_triangle_gltf(const TempDir& dir, const std::string& nodes_json,
                                          const std::string& scenes_json = R"("scenes":[{"nodes":[0]}],)") {
  const float s = 0.70710678f;
  const std::vector<float> data = {0, 0, 0, -1, 1, 0, 0, 0, 1,   // positions
                                   s, s, 0, s, s, 0, s, s, 0};   // normals
  write_file(dir / "tri.bin", bytes_of(data));
  const std::string gltf = R"({"asset":{"version":"2.0"},)" + scenes_json + nodes_json + R"(,
    "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1}}]}],
    "buffers":[{"uri":"tri.bin","byteLength":72}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,0,0],"max":[0,1,1]},
                 {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}]})";
  write_file(dir / "tri.gltf", gltf);
  return dir / "tri.gltf";
}

glm::vec3 face_normal(const Mesh& m) {
  return glm::normalize(glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                                   m.positions[m.indices[2]] - m.positions[m.indices[0]]));
}

TEST(Gltf, NormalsFollowTheInverseTransposeOfNonUniformScale) {
  TempDir dir;
  const Mesh m = load_gltf(write_triangle_gltf(dir, R"("nodes":[{"mesh":0,"scale":[2,1,1],"translation":[0,0,5]}])"));
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_LT(glm::distance(m.positions[1], glm::vec3(-2, 1, 5)), 1e-6f);
  // M^-T n = (0.5, 1, 0) normalised; M n = (2, 1, 0) would not be perpendicular to the face.
  EXPECT_LT(glm::distance(m.normals[0], glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f))), 1e-6f);
  EXPECT_NEAR(glm::dot(m.normals[0], m.positions[1] - m.positions[0]), 0.0f, 1e-6f);
  EXPECT_GT(glm::dot(face_normal(m), m.normals[0]), 0.999f);
}

TEST(Gltf, MirroringFlipsTheWindingSoFrontsStayFronts) {
  TempDir dir;
  const Mesh m = load_gltf(write_triangle_gltf(dir, R"("nodes":[{"mesh":0,"scale":[-1,1,1]}])"));
  EXPECT_LT(glm::distance(m.normals[0], glm::normalize(glm::vec3(-1, 1, 0))), 1e-6f);
  EXPECT_GT(glm::dot(face_normal(m), m.normals[0]), 0.999f);
}

TEST(Gltf, NestedNodesCompose) {
  TempDir dir;
  // Child translated by +X inside a parent rotated 90 degrees about +Z: x -> y.
  const std::string nodes = R"("nodes":[{"children":[1],"rotation":[0,0,0.70710678,0.70710678]},
                                        {"mesh":0,"translation":[1,0,0]}])";
  const Mesh m = load_gltf(write_triangle_gltf(dir, nodes));
  EXPECT_LT(glm::distance(m.positions[0], glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_LT(glm::distance(m.positions[1], glm::vec3(-1, 0, 0)), 1e-6f);  // (-1,1,0) + x: (0,1,0) -> rotated
  // Without scenes every root node is drawn.
  const Mesh no_scene = load_gltf(write_triangle_gltf(dir, nodes, ""));
  EXPECT_EQ(no_scene.positions, m.positions);
}

TEST(Gltf, MatrixTransformsAndStripsWork) {
  TempDir dir;
  // 4 vertices as a strip (mode 5) with uint16 indices, placed by a column-major matrix.
  const std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  write_file(dir / "strip.bin", bytes_of(pos, {0, 1, 2, 3}));
  write_file(dir / "strip.gltf", R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,
    "nodes":[{"mesh":0,"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,20,30,1]}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":5}]}],
    "buffers":[{"uri":"strip.bin","byteLength":56}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":8}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5123,"count":4,"type":"SCALAR"}]})");
  const Mesh m = load_gltf(dir / "strip.gltf");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.positions[m.indices[5]], glm::vec3(11, 21, 30));  // the strip's fourth vertex closes its second triangle
  for (const glm::vec3& n : m.normals) EXPECT_LT(glm::distance(n, glm::vec3(0, 0, 1)), 1e-6f);  // both face +Z
}

TEST(Gltf, MixedPrimitivesAreCompletedPerPart) {
  TempDir dir;
  // Primitive 0: a +Z quad corner with NORMAL and normalised-ubyte TEXCOORD_0 (as in
  // KHR_mesh_quantization); primitive 1: the same triangle moved, positions only.
  const std::vector<float> floats = {0, 0, 0, 1, 0, 0, 0, 1, 0,   // positions
                                     0, 0, 1, 0, 0, 1, 0, 0, 1};  // normals
  std::string bin = bytes_of(floats);
  // uv = (y, x): +u runs along +Y, where the no-uv fallback would say +X.
  bin += std::string("\x00\x00\x00\xff\xff\x00\x00\x00", 8);  // (0,0) (0,1) (1,0), padded
  write_file(dir / "mixed.bin", bin);
  write_file(dir / "mixed.gltf", R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0,1]}],
    "nodes":[{"mesh":0},{"mesh":1,"translation":[0,0,-1]}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}}]},
              {"primitives":[{"attributes":{"POSITION":0}}]}],
    "buffers":[{"uri":"mixed.bin","byteLength":80}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36},
                   {"buffer":0,"byteOffset":72,"byteLength":6}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC2"}]})");
  const Mesh m = load_gltf(dir / "mixed.gltf");
  ASSERT_EQ(m.triangle_count(), 2u);
  ASSERT_EQ(m.vertex_count(), 6u);
  EXPECT_TRUE(m.uvs.empty()) << "uvs are kept only when every primitive has them";
  for (size_t i = 0; i < 6; ++i) EXPECT_LT(glm::distance(m.normals[i], glm::vec3(0, 0, 1)), 1e-6f) << i;
  // The first part's tangents came from its uvs before they were dropped; the second's from the
  // fallback rule.
  for (size_t i = 0; i < 3; ++i) EXPECT_LT(glm::distance(glm::vec3(m.tangents[i]), glm::vec3(0, 1, 0)), 1e-6f) << i;
  for (size_t i = 3; i < 6; ++i) EXPECT_LT(glm::distance(glm::vec3(m.tangents[i]), glm::vec3(1, 0, 0)), 1e-6f) << i;
  EXPECT_EQ(m.positions[4], glm::vec3(1, 0, -1));
}

TEST(Gltf, CorruptAndMissingFilesGiveClearErrors) {
  TempDir dir;
  write_file(dir / "bad.gltf", "{ this is not json");
  const std::string corrupt = error_of((dir / "bad.gltf").string());
  EXPECT_NE(corrupt.find("bad.gltf"), std::string::npos) << corrupt;
  EXPECT_NE(corrupt.find("cannot parse"), std::string::npos) << corrupt;

  const std::string missing = error_of((dir / "nope.gltf").string());
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;

  write_file(dir / "garbage.glb", std::string(100, '\x7f'));
  EXPECT_NE(error_of((dir / "garbage.glb").string()).find("cannot parse"), std::string::npos);
}

TEST(Gltf, TruncatedBuffersAndMissingPartsAreErrors) {
  TempDir dir;
  const auto path = write_triangle_gltf(dir, R"("nodes":[{"mesh":0}])");
  write_file(dir / "tri.bin", std::string(40, '\0'));  // shorter than byteLength
  EXPECT_THROW(load_gltf(path), Error);

  write_file(dir / "empty.gltf", R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[]}]})");
  EXPECT_NE(error_of((dir / "empty.gltf").string()).find("no triangles"), std::string::npos);

  TempDir nan_dir;
  const auto nan_path = write_triangle_gltf(nan_dir, R"("nodes":[{"mesh":0}])");
  std::vector<float> data = {0, 0, 0, -1, 1, 0, NAN, 0, 1, 1, 1, 0, 1, 1, 0, 1, 1, 0};
  write_file(nan_dir / "tri.bin", bytes_of(data));
  EXPECT_NE(error_of(nan_path.string()).find("non-finite"), std::string::npos);

  write_file(dir / "draco.gltf", R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],
    "extensionsRequired":["KHR_draco_mesh_compression"]})");
  EXPECT_NE(error_of((dir / "draco.gltf").string()).find("KHR_draco_mesh_compression"), std::string::npos);
}

// --- OBJ ---------------------------------------------------------------------------------

TEST(Obj, ParsesPolygonsNegativeIndicesAndFlipsV) {
  TempDir dir;
  write_file(dir / "quad.obj",
             "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
             "vn 0 0 1\ns off\nf -4/1/1 -3/2/1 -2/3/1 -1/4/1\n");
  const Mesh m = load_mesh((dir / "quad.obj").string());
  EXPECT_EQ(m.triangle_count(), 2u);
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.uvs[0], glm::vec2(0, 1));  // OBJ's bottom-left becomes glTF's v = 1
  EXPECT_EQ(m.normals[2], glm::vec3(0, 0, 1));
  EXPECT_LT(glm::distance(glm::vec3(m.tangents[0]), glm::vec3(1, 0, 0)), 1e-6f);
  EXPECT_EQ(m.tangents[0].w, 1.0f);
}

TEST(Obj, ErrorsNameTheLine) {
  TempDir dir;
  write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 x\n");
  const std::string bad_number = error_of((dir / "bad.obj").string());
  EXPECT_NE(bad_number.find("bad.obj:3"), std::string::npos) << bad_number;
  write_file(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_NE(error_of((dir / "range.obj").string()).find("range.obj:4: vertex index 4 is out of range"), std::string::npos)
      << error_of((dir / "range.obj").string());
  write_file(dir / "empty.obj", "v 0 0 0\n");
  EXPECT_NE(error_of((dir / "empty.obj").string()).find("no triangles"), std::string::npos);
  EXPECT_NE(error_of((dir / "missing.obj").string()).find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace stylrun

namespace stylrun {
namespace {

// A buffer uri reaches only the mesh's own folder, and only regular files (issue: hostile
// inputs, classes 11 and 18).
TEST(Gltf, BufferUrisStayInTheMeshsFolderAndReadOnlyRegularFiles) {
  test::TempDir dir;
  const std::filesystem::path sub = dir / "mesh";
  std::filesystem::create_directories(sub);
  const std::string head = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)";
  test::write_file(dir / "outside.bin", std::string(36, '\0'));
  test::write_file(sub / "up.gltf", head + R"("buffers":[{"uri":"../outside.bin","byteLength":36}]})");
  std::string e = error_of((sub / "up.gltf").string());
  EXPECT_NE(e.find("outside the mesh's folder"), std::string::npos) << e;
  test::write_file(sub / "etc.gltf", head + R"("buffers":[{"uri":"../../../../../../../etc/passwd","byteLength":36}]})");
  e = error_of((sub / "etc.gltf").string());
  EXPECT_NE(e.find("outside the mesh's folder"), std::string::npos) << e;
  ASSERT_EQ(mkfifo((sub / "pipe.bin").c_str(), 0600), 0);
  test::write_file(sub / "fifo.gltf", head + R"("buffers":[{"uri":"pipe.bin","byteLength":36}]})");
  e = error_of((sub / "fifo.gltf").string());  // returns at once: a FIFO is never opened
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
  test::write_file(sub / "dot.gltf", head + R"("buffers":[{"uri":".","byteLength":36}]})");
  e = error_of((sub / "dot.gltf").string());
  EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
}

}  // namespace
}  // namespace stylrun
