// glTF as real files use it, and as hostile files abuse it (issue: hostile and real-world
// inputs, classes 4-6, 9, 10 and 25-29). Each test writes a small file of its own that uses the
// feature; docs/gltf.md lists the loader's conformance feature by feature.
#include <chrono>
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

std::string bytes(const std::vector<float>& floats) {
  std::string out(floats.size() * 4, '\0');
  std::memcpy(out.data(), floats.data(), out.size());
  return out;
}

template <typename T>
std::string bytes_of(const std::vector<T>& values) {
  std::string out(values.size() * sizeof(T), '\0');
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

// `body` is the JSON after "asset" (without the buffers, which `bin` becomes as data.bin).
std::filesystem::path write_gltf(const TempDir& dir, const std::string& body, const std::string& bin,
                                 const std::string& name = "m.gltf") {
  test::write_file(dir / "data.bin", bin);
  test::write_file(dir / name, R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data.bin","byteLength":)" +
                                   std::to_string(bin.size()) + "}]," + body + "}");
  return dir / name;
}

std::string error_of(const std::filesystem::path& path, const MeshOptions& options = {}) {
  try {
    load_gltf(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// One triangle (0,0,0) (1,0,0) (0,1,0) in the XY plane, facing +Z, positions only.
const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};
const std::string kTriangleParts = R"("bufferViews":[{"buffer":0,"byteLength":36}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}])";

TEST(GltfHierarchy, AChainOfTenThousandNodesLoadsWithoutRecursion) {
  TempDir dir;
  std::string nodes = R"("nodes":[)";
  for (int i = 0; i < 10000; ++i) nodes += i + 1 < 10000 ? R"({"children":[)" + std::to_string(i + 1) + R"(],"translation":[0,0,0.001]},)"
                                                        : std::string(R"({"mesh":0}])");
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],)" + nodes + R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + kTriangleParts,
                               bytes(kTriangle));
  const Mesh m = load_gltf(path);
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_NEAR(m.positions[0].z, 9999 * 0.001f, 1e-3f);  // every translation composed
}

TEST(GltfHierarchy, SharedChildrenAndCyclesAreErrorsNotExponentialWalks) {
  TempDir dir;
  // A diamond 30 deep: node 2k has children 2k+1 and 2k+2, which share the child 2k+3... glTF
  // allows one parent per node; the loader must say so at once, not walk 2^30 paths.
  std::string nodes = R"("nodes":[)";
  for (int k = 0; k < 30; ++k) {
    nodes += R"({"children":[)" + std::to_string(2 * k + 1) + "," + std::to_string(2 * k + 2) + "]},";
    nodes += R"({"children":[)" + std::to_string(2 * k + 2) + "]},";
  }
  nodes += R"({"mesh":0}])";
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],)" + nodes + R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + kTriangleParts,
                               bytes(kTriangle));
  const auto start = std::chrono::steady_clock::now();
  const std::string e = error_of(path);
  EXPECT_NE(e.find("has two parents"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));  // generous: a loaded CI machine

  const auto cycle = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{"children":[0],"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + kTriangleParts, bytes(kTriangle), "cycle.gltf");
  EXPECT_NE(error_of(cycle).find("reached twice"), std::string::npos) << error_of(cycle);
}

TEST(GltfHostile, JsonNestedTooDeepIsRefusedBeforeParsing) {
  TempDir dir;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"extras":)" + deep + R"(}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + kTriangleParts, bytes(kTriangle));
  const std::string e = error_of(path);
  EXPECT_NE(e.find("nests deeper than 128"), std::string::npos) << e;
  // Brackets inside strings do not count.
  const auto quoted = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"name":")" + std::string(1000, '[') + R"("}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + kTriangleParts, bytes(kTriangle), "quoted.gltf");
  EXPECT_EQ(load_gltf(quoted).triangle_count(), 1u);
}

TEST(GltfHostile, OffsetsNear2To64DoNotWrapTheBoundsCheck) {
  TempDir dir;
  for (const char* where : {R"("bufferViews":[{"buffer":0,"byteLength":36,"byteOffset":18446744073709551600}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])",
                            R"("bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"byteOffset":18446744073709551600,"componentType":5126,"count":3,"type":"VEC3"}])",
                            R"("bufferViews":[{"buffer":0,"byteLength":36,"byteStride":252}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":73201365371836868,"type":"VEC3"}])"}) {
    const auto path = write_gltf(dir, std::string(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)") + where, bytes(kTriangle));
    const std::string e = error_of(path);
    EXPECT_NE(e.find("m.gltf"), std::string::npos) << e;  // an error naming the file, no crash or garbage
    EXPECT_EQ(e.find("(no error)"), std::string::npos) << where;
  }
}

TEST(GltfHostile, HugeCountsAreRefusedBeforeAllocating) {
  TempDir dir;
  // 2^28 positions and no buffer view (all zeros by the spec): 3 GiB if allocated.
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"componentType":5126,"count":268435456,"type":"VEC3"}])", bytes(kTriangle));
  std::string e = error_of(path);
  EXPECT_NE(e.find("more than the 16777216 allowed"), std::string::npos) << e;
  // The same with a buffer view too small for it: the bounds error comes before any allocation.
  const auto viewed = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"bufferViews":[{"buffer":0,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":16000000,"type":"VEC3"}])", bytes(kTriangle), "viewed.gltf");
  e = error_of(viewed);
  EXPECT_NE(e.find("outside its buffer"), std::string::npos) << e;
  // One accessor of 2^23 zeros named by 100 nodes: each is within the limit, together they are not.
  std::string nodes, roots;
  for (int i = 0; i < 100; ++i) {
    nodes += std::string(i ? "," : "") + R"({"mesh":0})";
    roots += std::string(i ? "," : "") + std::to_string(i);
  }
  const auto instanced = write_gltf(dir, R"("scenes":[{"nodes":[)" + roots + R"(]}],"nodes":[)" + nodes + R"(],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"componentType":5126,"count":8388608,"type":"VEC3"}])", bytes(kTriangle), "instanced.gltf");
  e = error_of(instanced);
  EXPECT_NE(e.find("larger than 16777216 vertices"), std::string::npos) << e;
}

// Files that load into a wrong mesh unless refused (issue #26): each error names the file and
// the JSON path that is wrong.
TEST(GltfHostile, InvalidIndicesAndStridesAreLocatedErrorsNotWrongMeshes) {
  TempDir dir;
  const std::string mesh = R"("nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)";
  // byteStride 4 under a 12-byte VEC3: each position would overlap the next.
  const auto stride = write_gltf(dir, R"("scenes":[{"nodes":[0]}],)" + mesh + R"("bufferViews":[{"buffer":0,"byteLength":36,"byteStride":4}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])", bytes(kTriangle), "stride.gltf");
  std::string e = error_of(stride);
  EXPECT_NE(e.find("stride.gltf: accessors[0].bufferView"), std::string::npos) << e;
  EXPECT_NE(e.find("bufferViews[0].byteStride 4 is less than the accessor's element size, 12 bytes"), std::string::npos) << e;
  // The element size itself is a valid stride.
  const auto tight = write_gltf(dir, R"("scenes":[{"nodes":[0]}],)" + mesh + R"("bufferViews":[{"buffer":0,"byteLength":36,"byteStride":12}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}])", bytes(kTriangle), "tight.gltf");
  EXPECT_EQ(load_gltf(tight).triangle_count(), 1u);

  // "scene": 1 of one scene drew scene 0.
  const auto scene = write_gltf(dir, R"("scene":1,"scenes":[{"nodes":[0]}],)" + mesh + kTriangleParts, bytes(kTriangle), "scene.gltf");
  e = error_of(scene);
  EXPECT_NE(e.find("scene.gltf: scene: 1 is out of range (1 scene(s))"), std::string::npos) << e;
  const auto root = write_gltf(dir, R"("scenes":[{"nodes":[0,5]}],)" + mesh + kTriangleParts, bytes(kTriangle), "root.gltf");
  e = error_of(root);
  EXPECT_NE(e.find("root.gltf: scenes[0].nodes[1]: node 5 is out of range (1 node(s))"), std::string::npos) << e;

  // Material 3 of one: its doubleSided was silently lost.
  const auto material = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"materials":[{"doubleSided":true}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0},{"attributes":{"POSITION":0},"material":3}]}],)" +
                                       kTriangleParts, bytes(kTriangle), "material.gltf");
  e = error_of(material);
  EXPECT_NE(e.find("material.gltf: meshes[0].primitives[1].material: 3 is out of range (1 material(s))"), std::string::npos) << e;
}

// A meshopt file's fallback buffer has no uri, which tinygltf reports as such; the reason to give
// is the extension, and what stylrun reads instead.
TEST(GltfHostile, CompressedFilesNameTheirExtension) {
  TempDir dir;
  for (const char* ext : {"EXT_meshopt_compression", "KHR_meshopt_compression"}) {
    const std::string name = std::string(ext) + ".gltf";
    test::write_file(dir / name, R"({"asset":{"version":"2.0"},"extensionsUsed":[")" + std::string(ext) +
                                     R"("],"extensionsRequired":[")" + ext + R"("],
      "buffers":[{"byteLength":36,"extensions":{")" + ext + R"(":{"fallback":true}}}],
      "bufferViews":[{"buffer":0,"byteLength":36,"extensions":{")" + ext + R"(":{"buffer":0,"byteLength":36,"byteStride":12,"count":3,"mode":"ATTRIBUTES"}}}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
      "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]})");
    const std::string e = error_of(dir / name);
    EXPECT_NE(e.find(name + ": extensionsRequired[0]: requires the unsupported glTF extension " + ext), std::string::npos) << e;
    EXPECT_NE(e.find("compressed geometry"), std::string::npos) << e;
    EXPECT_NE(e.find("supports KHR_mesh_quantization, KHR_texture_transform and KHR_materials_*"), std::string::npos) << e;
    EXPECT_EQ(e.find("uri"), std::string::npos) << e;  // not tinygltf's message
  }
}

TEST(GltfFeatures, SparseAccessorsApplyOverTheirBaseOrOverZeros) {
  TempDir dir;
  // Base: the triangle. Sparse: vertex 2 becomes (0, 2, 0). uint16 index 2, then one VEC3.
  std::string bin = bytes(kTriangle);                     // 0..35
  bin += bytes_of<uint16_t>({2, 0});                       // 36..39 (padded)
  bin += bytes({0, 2, 0});                                 // 40..51
  const std::string views = R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":2},
    {"buffer":0,"byteOffset":40,"byteLength":12}],)";
  const std::string sparse = R"("sparse":{"count":1,"indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":2}})";
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" + views +
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)" + sparse + "}]", bin);
  Mesh m = load_gltf(path);
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_EQ(m.positions[m.indices[2]], glm::vec3(0, 2, 0));
  EXPECT_EQ(m.positions[m.indices[1]], glm::vec3(1, 0, 0));

  // No base buffer view: zeros, then vertices 1 and 2 substituted.
  std::string bin2 = bytes_of<uint8_t>({1, 2, 0, 0}) + bytes({1, 0, 0, 0, 1, 0});
  const auto zeros = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "bufferViews":[{"buffer":0,"byteLength":2},{"buffer":0,"byteOffset":4,"byteLength":24}],
    "accessors":[{"componentType":5126,"count":3,"type":"VEC3",
      "sparse":{"count":2,"indices":{"bufferView":0,"componentType":5121},"values":{"bufferView":1}}}])", bin2, "zeros.gltf");
  m = load_gltf(zeros);
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_EQ(m.positions[m.indices[0]], glm::vec3(0, 0, 0));
  EXPECT_EQ(m.positions[m.indices[2]], glm::vec3(0, 1, 0));

  // A sparse index past the accessor's count is an error naming it.
  std::string bad = bytes_of<uint8_t>({7, 0, 0, 0}) + bytes({1, 0, 0});
  const auto out_of_range = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "bufferViews":[{"buffer":0,"byteLength":1},{"buffer":0,"byteOffset":4,"byteLength":12}],
    "accessors":[{"componentType":5126,"count":3,"type":"VEC3",
      "sparse":{"count":1,"indices":{"bufferView":0,"componentType":5121},"values":{"bufferView":1}}}])", bad, "bad.gltf");
  EXPECT_NE(error_of(out_of_range).find("sparse index 7 is out of range"), std::string::npos) << error_of(out_of_range);
}

// SimpleMorph of the glTF sample models, rebuilt: a triangle whose apex two targets raise.
std::string simple_morph(const std::string& node_extra, const std::string& mesh_weights) {
  return R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0)" + node_extra + R"(}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"targets":[{"POSITION":1},{"POSITION":2}]}])" + mesh_weights + R"(}],
    "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36},{"buffer":0,"byteOffset":72,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"}])";
}

TEST(GltfFeatures, MorphTargetsApplyAtTheirDefaultWeights) {
  TempDir dir;
  const std::string bin = bytes({0, 0, 0, 1, 0, 0, 0.5f, 0.5f, 0}) + bytes({0, 0, 0, 0, 0, 0, 0, 1, 0}) +
                          bytes({0, 0, 0, 0, 0, 0, 0, 1, 0});
  const auto apex = [](const Mesh& m) {
    float y = 0;
    for (const glm::vec3& p : m.positions) y = std::max(y, p.y);
    return y;
  };
  EXPECT_FLOAT_EQ(apex(load_gltf(write_gltf(dir, simple_morph("", R"(,"weights":[0.5,0.5])"), bin))), 1.5f);
  EXPECT_FLOAT_EQ(apex(load_gltf(write_gltf(dir, simple_morph("", ""), bin, "none.gltf"))), 0.5f);  // no weights: 0
  // The node's weights win over the mesh's.
  EXPECT_FLOAT_EQ(apex(load_gltf(write_gltf(dir, simple_morph(R"(,"weights":[1,0])", R"(,"weights":[0.5,0.5])"), bin, "node.gltf"))),
                  1.5f);
}

TEST(GltfFeatures, LinesAndPointsAreSkippedWithAWarningThatNamesThem) {
  TempDir dir;
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"name":"wire","primitives":[{"attributes":{"POSITION":0}},{"attributes":{"POSITION":0},"mode":1},
                                          {"attributes":{"POSITION":0},"mode":0}]}],)" + kTriangleParts, bytes(kTriangle));
  const Mesh m = load_gltf(path);
  EXPECT_EQ(m.triangle_count(), 1u);
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_NE(m.warnings[0].find("mesh 0 'wire' primitive 1"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("LINES"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[1].find("POINTS"), std::string::npos) << m.warnings[1];

  const auto only_lines = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":3}]}],)" + kTriangleParts, bytes(kTriangle), "lines.gltf");
  EXPECT_NE(error_of(only_lines).find("no triangles"), std::string::npos) << error_of(only_lines);
}

TEST(GltfFeatures, DoubleSidedMaterialsRenderBothSidesWithTheNormalTowardTheViewer) {
  TempDir dir;
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"materials":[{"doubleSided":true}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],)" + kTriangleParts, bytes(kTriangle));
  const Mesh m = load_gltf(path);
  ASSERT_EQ(m.triangle_count(), 2u);
  for (size_t t = 0; t < 2; ++t) {
    const uint32_t* i = &m.indices[3 * t];
    const glm::vec3 face = glm::normalize(glm::cross(m.positions[i[1]] - m.positions[i[0]], m.positions[i[2]] - m.positions[i[0]]));
    // Each triangle's stored normal agrees with its winding, so whichever side faces the camera
    // is a front face whose normal points at the camera.
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(m.normals[i[k]], face), 0.999f) << t;
    EXPECT_NEAR(std::abs(face.z), 1.0f, 1e-6f);
  }
  const uint32_t* second = &m.indices[3];
  EXPECT_LT(m.normals[second[0]].z, -0.999f);
  // Without the material flag: one side only.
  const auto single = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"materials":[{}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],)" + kTriangleParts, bytes(kTriangle), "single.gltf");
  EXPECT_EQ(load_gltf(single).triangle_count(), 1u);
}

TEST(GltfFeatures, MeshesWithoutNormalsGetFlatNormalsUnlessSmoothIsAsked) {
  TempDir dir;
  // A quad folded 90 degrees along x = 0: two triangles sharing the fold's two vertices.
  const std::vector<float> pos = {0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1};
  const auto path = write_gltf(dir, R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                 {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}])",
                               bytes(pos) + bytes_of<uint16_t>({0, 2, 1, 0, 1, 3}));
  const Mesh flat = load_gltf(path);
  ASSERT_EQ(flat.triangle_count(), 2u);
  EXPECT_EQ(flat.vertex_count(), 6u);  // unwelded: one vertex per corner
  for (size_t t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(flat.normals[flat.indices[3 * t + k]], flat.normals[flat.indices[3 * t]]);
  EXPECT_EQ(flat.normals[flat.indices[0]], glm::vec3(0, 0, 1));
  EXPECT_EQ(flat.normals[flat.indices[3]], glm::vec3(1, 0, 0));

  const Mesh smooth = load_gltf(path, {MissingNormals::smooth});
  EXPECT_EQ(smooth.vertex_count(), 4u);
  EXPECT_NEAR(glm::dot(smooth.normals[0], glm::normalize(glm::vec3(1, 0, 1))), 1.0f, 1e-5f);  // on the fold
}

}  // namespace
}  // namespace stylrun
