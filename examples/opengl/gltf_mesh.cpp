#include "gltf_mesh.h"

#include <stdexcept>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

namespace stylgl {
namespace {

// The accessor's bytes, checked to be `components` floats (or uint32 indices) per element, tight.
const unsigned char* accessor_bytes(const tinygltf::Model& m, int index, int type, int component, size_t& count) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) throw std::runtime_error("missing accessor");
  const tinygltf::Accessor& a = m.accessors[index];
  if (a.type != type || a.componentType != component || a.sparse.isSparse || a.bufferView < 0)
    throw std::runtime_error("an accessor that is not what stylrun --export-mesh writes");
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const tinygltf::Buffer& b = m.buffers.at(v.buffer);
  const size_t size = tinygltf::GetComponentSizeInBytes(component) * tinygltf::GetNumComponentsInType(type);
  if ((v.byteStride != 0 && v.byteStride != size) || a.byteOffset + v.byteOffset + a.count * size > b.data.size())
    throw std::runtime_error("an accessor outside its buffer");
  count = a.count;
  return b.data.data() + v.byteOffset + a.byteOffset;
}

}  // namespace

GlMesh load_mesh(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadASCIIFromFile(&model, &error, &warning, path)) throw std::runtime_error(path + ": " + error);
  if (model.meshes.size() != 1 || model.meshes[0].primitives.size() != 1)
    throw std::runtime_error(path + ": one mesh of one primitive expected (stylrun --export-mesh)");
  const tinygltf::Primitive& p = model.meshes[0].primitives[0];
  GlMesh mesh;
  glGenVertexArrays(1, &mesh.vao);
  glBindVertexArray(mesh.vao);
  glGenBuffers(5, mesh.buffers);
  const struct {
    const char* name;
    int type, size;
  } attributes[] = {{"POSITION", TINYGLTF_TYPE_VEC3, 3}, {"NORMAL", TINYGLTF_TYPE_VEC3, 3}, {"TANGENT", TINYGLTF_TYPE_VEC4, 4},
                    {"_MEAN_CURVATURE", TINYGLTF_TYPE_SCALAR, 1}};
  size_t vertices = 0;
  for (GLuint location = 0; location < 4; ++location) {
    auto it = p.attributes.find(attributes[location].name);
    if (it == p.attributes.end()) throw std::runtime_error(path + ": no " + attributes[location].name);
    size_t count = 0;
    const unsigned char* data = accessor_bytes(model, it->second, attributes[location].type, TINYGLTF_COMPONENT_TYPE_FLOAT, count);
    if (location > 0 && count != vertices) throw std::runtime_error(path + ": attributes of different lengths");
    vertices = count;
    glBindBuffer(GL_ARRAY_BUFFER, mesh.buffers[location]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * attributes[location].size * sizeof(float)), data, GL_STATIC_DRAW);
    glVertexAttribPointer(location, attributes[location].size, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  }
  size_t indices = 0;
  const unsigned char* data = accessor_bytes(model, p.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices);
  for (size_t i = 0; i < indices; ++i)
    if (reinterpret_cast<const uint32_t*>(data)[i] >= vertices) throw std::runtime_error(path + ": an index out of range");
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.buffers[4]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices * sizeof(uint32_t)), data, GL_STATIC_DRAW);
  mesh.index_count = static_cast<GLsizei>(indices);
  glBindVertexArray(0);
  return mesh;
}

void destroy(GlMesh& mesh) {
  glDeleteBuffers(5, mesh.buffers);
  glDeleteVertexArrays(1, &mesh.vao);
  mesh = {};
}

}  // namespace stylgl
