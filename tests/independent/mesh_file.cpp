// read_gltf_triangles (shadow_reference.h), through tinygltf: in a library of its own, since
// stylrun's library holds tinygltf's implementation too and a test may link both.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cstring>

#include "shadow_reference.h"

namespace independent {
namespace {

// The bytes of accessor `a`, element i, when it is tightly packed or strided inside its buffer.
const unsigned char* element(const tinygltf::Model& m, const tinygltf::Accessor& a, size_t i, size_t size) {
  const tinygltf::BufferView& view = m.bufferViews.at(a.bufferView);
  const size_t stride = view.byteStride ? view.byteStride : size;
  const size_t at = view.byteOffset + a.byteOffset + i * stride;
  const std::vector<unsigned char>& data = m.buffers.at(view.buffer).data;
  if (at + size > data.size()) throw std::out_of_range("accessor outside its buffer");
  return data.data() + at;
}

}  // namespace

Triangles read_gltf_triangles(const std::filesystem::path& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadASCIIFromFile(&model, &err, &warn, path.string()) || model.meshes.size() != 1 ||
      model.meshes[0].primitives.size() != 1)
    return {};
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  if (prim.mode != TINYGLTF_MODE_TRIANGLES || prim.indices < 0 || !prim.attributes.count("POSITION")) return {};
  Triangles t;
  try {
    const tinygltf::Accessor& pos = model.accessors.at(prim.attributes.at("POSITION"));
    if (pos.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pos.type != TINYGLTF_TYPE_VEC3) return {};
    for (size_t i = 0; i < pos.count; ++i) {
      std::array<float, 3> v;
      std::memcpy(v.data(), element(model, pos, i, sizeof v), sizeof v);
      t.vertices.push_back(v);
    }
    if (prim.attributes.count("NORMAL")) {
      const tinygltf::Accessor& nor = model.accessors.at(prim.attributes.at("NORMAL"));
      if (nor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || nor.type != TINYGLTF_TYPE_VEC3 || nor.count != pos.count)
        return {};
      for (size_t i = 0; i < nor.count; ++i) {
        std::array<float, 3> n;
        std::memcpy(n.data(), element(model, nor, i, sizeof n), sizeof n);
        t.normals.push_back(n);
      }
    }
    const tinygltf::Accessor& ind = model.accessors.at(prim.indices);
    for (size_t i = 0; i < ind.count; ++i) {
      uint32_t k = 0;
      if (ind.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&k, element(model, ind, i, 4), 4);
      else if (ind.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        uint16_t s;
        std::memcpy(&s, element(model, ind, i, 2), 2);
        k = s;
      } else return {};
      if (k >= t.vertices.size()) return {};
      t.indices.push_back(k);
    }
  } catch (const std::exception&) {
    return {};
  }
  return t;
}

}  // namespace independent
