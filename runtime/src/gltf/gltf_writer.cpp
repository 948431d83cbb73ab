// save_gltf (stylrun/mesh.h): a finished mesh as one glTF 2.0 file, through tinygltf's writer.
// As in gltf_model.cpp, which holds the implementation: no image library (geometry only).
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>

#include "stylrun/error.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_curvature.h"

namespace stylrun {
namespace {

// Appends `data` to the one buffer as its own view, with an accessor over it.
template <typename T>
int add_accessor(tinygltf::Model& m, const std::vector<T>& data, int type, int component, int target, size_t count) {
  tinygltf::Buffer& buffer = m.buffers[0];
  const size_t offset = buffer.data.size();
  buffer.data.resize(offset + data.size() * sizeof(T));
  std::memcpy(buffer.data.data() + offset, data.data(), data.size() * sizeof(T));
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = data.size() * sizeof(T);
  view.target = target;
  m.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size() - 1);
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

}  // namespace

void save_gltf(const Mesh& mesh, const std::filesystem::path& path) {
  if (mesh.positions.empty() || mesh.normals.size() != mesh.vertex_count() || mesh.tangents.size() != mesh.vertex_count())
    throw Error("cannot write '" + path.string() + "': the mesh is empty or not finished");
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "stylrun --export-mesh";
  m.buffers.emplace_back();
  const size_t n = mesh.vertex_count();
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  const int position = add_accessor(m, mesh.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                    TINYGLTF_TARGET_ARRAY_BUFFER, n);
  // POSITION needs its bounds (glTF 2.0, 3.6.2.4).
  glm::vec3 lo = mesh.positions[0], hi = lo;
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  m.accessors[position].minValues = {lo.x, lo.y, lo.z};
  m.accessors[position].maxValues = {hi.x, hi.y, hi.z};
  prim.attributes["POSITION"] = position;
  prim.attributes["NORMAL"] =
      add_accessor(m, mesh.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, n);
  prim.attributes["TANGENT"] =
      add_accessor(m, mesh.tangents, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, n);
  // An application-specific attribute (glTF 2.0 3.7.2.1: names start with '_'): what stylrun's
  // mesh curvature estimate gives each vertex (docs/forward.md), so a client draws the same.
  prim.attributes["_MEAN_CURVATURE"] = add_accessor(m, mean_curvature(mesh), TINYGLTF_TYPE_SCALAR,
                                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, n);
  prim.indices = add_accessor(m, mesh.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, mesh.indices.size());
  tinygltf::Mesh gm;
  gm.name = "stylrun";
  gm.primitives.push_back(prim);
  m.meshes.push_back(gm);
  tinygltf::Node node;
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  // One self-contained file: the buffer embedded as base64.
  if (!writer.WriteGltfSceneToFile(&m, path.string(), false, true, true, false))
    throw Error("cannot write the mesh to '" + path.string() + "'");
}

}  // namespace stylrun
