// glTF 2.0 loading through tinygltf. This file holds the tinygltf implementation (the only
// translation unit defining TINYGLTF_IMPLEMENTATION). Images are never decoded: the runtime
// needs geometry only, so no image library is linked.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <cstring>
#include <set>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

// Accepts embedded (data: URI) images without decoding them.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
  return true;
}

// Required extensions that do not change geometry, or that this loader handles itself
// (KHR_mesh_quantization: integer attributes, converted by Reader::floats).
bool extension_supported(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == "KHR_texture_transform" ||
         name.rfind("KHR_materials_", 0) == 0;
}

// A corrupt count must produce an error, not a multi-gigabyte allocation: 2^28 elements is far
// beyond any mesh this offline renderer is meant for.
constexpr size_t kMaxAccessorCount = size_t{1} << 28;

class Reader {
 public:
  Reader(const tinygltf::Model& model, std::string what) : model_(model), what_(std::move(what)) {}

  // Accessor `index` as `components` floats per element, normalising integer types as the
  // spec prescribes for normalized accessors.
  std::vector<float> floats(int index, int components, const char* semantic) const {
    const tinygltf::Accessor& acc = accessor(index, semantic);
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type)) != components) {
      fail(std::string(semantic) + " accessor has the wrong element type");
    }
    std::vector<float> out(acc.count * static_cast<size_t>(components), 0.0f);
    visit(acc, semantic, [&](size_t element, int component, const unsigned char* src) {
      out[element * components + component] = to_float(acc, src);
    });
    return out;
  }

  std::vector<uint32_t> indices(int index) const {
    const tinygltf::Accessor& acc = accessor(index, "indices");
    if (acc.type != TINYGLTF_TYPE_SCALAR) fail("index accessor is not SCALAR");
    std::vector<uint32_t> out(acc.count, 0);
    visit(acc, "indices", [&](size_t element, int, const unsigned char* src) {
      switch (acc.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[element] = *src; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out[element] = load<uint16_t>(src); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: out[element] = load<uint32_t>(src); break;
        default: fail("index accessor has a non-integer component type");
      }
    });
    return out;
  }

  size_t count(int index, const char* semantic) const { return accessor(index, semantic).count; }

  [[noreturn]] void fail(const std::string& message) const { throw Error(what_ + ": " + message); }

 private:
  template <typename T>
  static T load(const unsigned char* src) {
    T value;
    std::memcpy(&value, src, sizeof(T));
    return value;
  }

  const tinygltf::Accessor& accessor(int index, const char* semantic) const {
    if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size()) {
      fail(std::string(semantic) + " refers to a missing accessor");
    }
    const tinygltf::Accessor& acc = model_.accessors[index];
    if (acc.sparse.isSparse) fail(std::string(semantic) + " uses a sparse accessor, which is not supported");
    if (acc.count > kMaxAccessorCount) fail(std::string(semantic) + " accessor count is implausibly large");
    return acc;
  }

  float to_float(const tinygltf::Accessor& acc, const unsigned char* src) const {
    switch (acc.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(src);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return acc.normalized ? *src / 255.0f : *src;
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto v = load<int8_t>(src);
        return acc.normalized ? std::max(v / 127.0f, -1.0f) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const auto v = load<uint16_t>(src);
        return acc.normalized ? v / 65535.0f : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const auto v = load<int16_t>(src);
        return acc.normalized ? std::max(v / 32767.0f, -1.0f) : v;
      }
      default: fail("accessor has an unsupported component type");
    }
  }

  // Calls fn(element, component, bytes) for every component, after checking that the whole
  // strided range lies inside the buffer (a truncated .bin must not read out of bounds).
  template <typename Fn>
  void visit(const tinygltf::Accessor& acc, const char* semantic, Fn&& fn) const {
    if (acc.bufferView < 0) return;  // the spec: no buffer view means all zeros
    if (static_cast<size_t>(acc.bufferView) >= model_.bufferViews.size()) {
      fail(std::string(semantic) + " refers to a missing buffer view");
    }
    const tinygltf::BufferView& view = model_.bufferViews[acc.bufferView];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size()) {
      fail(std::string(semantic) + " refers to a missing buffer");
    }
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
    const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
    if (component_size <= 0 || components <= 0) fail(std::string(semantic) + " has an invalid accessor type");
    const size_t element_size = static_cast<size_t>(component_size) * components;
    const size_t stride = view.byteStride ? view.byteStride : element_size;
    const size_t start = view.byteOffset + acc.byteOffset;
    const size_t span = acc.count == 0 ? 0 : stride * (acc.count - 1) + element_size;
    if (acc.byteOffset + span > view.byteLength || view.byteOffset + view.byteLength > data.size()) {
      fail(std::string(semantic) + " data lies outside its buffer (truncated or corrupt .bin?)");
    }
    for (size_t e = 0; e < acc.count; ++e) {
      for (int c = 0; c < components; ++c) fn(e, c, data.data() + start + e * stride + c * component_size);
    }
  }

  const tinygltf::Model& model_;
  std::string what_;
};

glm::mat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));  // column-major, as glTF
    return glm::mat4(m);
  }
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {
    // glTF stores quaternions as (x, y, z, w); glm's constructor takes (w, x, y, z).
    m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return glm::mat4(m);
}

// One triangle primitive in world space, its attributes flagged present or not.
struct Part {
  Mesh mesh;
  bool has_normals = false, has_tangents = false, has_uvs = false;
};

std::vector<uint32_t> triangulate(int mode, std::vector<uint32_t> idx) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    idx.resize(idx.size() - idx.size() % 3);
    return idx;
  }
  for (size_t i = 2; i < idx.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Every other strip triangle is reversed so all keep the first one's winding.
      if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
      else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
    } else {  // fan
      out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
    }
  }
  return out;
}

Part read_primitive(const Reader& reader, const tinygltf::Primitive& prim, const glm::mat4& world) {
  Part part;
  const auto attribute = [&](const char* name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  const int pos_index = attribute("POSITION");
  if (pos_index < 0) reader.fail("a triangle primitive has no POSITION attribute");
  const std::vector<float> pos = reader.floats(pos_index, 3, "POSITION");
  const size_t n = pos.size() / 3;
  const auto same_count = [&](int index, const char* semantic) {
    if (reader.count(index, semantic) != n) reader.fail(std::string(semantic) + " count differs from POSITION count");
  };

  const glm::mat3 linear(world);
  const glm::mat3 normal_matrix = glm::inverseTranspose(linear);
  const bool mirrored = glm::determinant(linear) < 0.0f;
  Mesh& m = part.mesh;
  for (size_t i = 0; i < n; ++i) m.positions.push_back(glm::vec3(world * glm::vec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0f)));

  if (const int idx = attribute("NORMAL"); idx >= 0) {
    same_count(idx, "NORMAL");
    const std::vector<float> nrm = reader.floats(idx, 3, "NORMAL");
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3 v = normal_matrix * glm::vec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
      const float len = glm::length(v);
      m.normals.push_back(len > 0.0f ? v / len : v);  // zero or NaN ones are repaired by finish_mesh
    }
    part.has_normals = true;
  }
  if (const int idx = attribute("TANGENT"); idx >= 0) {
    same_count(idx, "TANGENT");
    const std::vector<float> tan = reader.floats(idx, 4, "TANGENT");
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3 t = linear * glm::vec3(tan[4 * i], tan[4 * i + 1], tan[4 * i + 2]);
      // A mirror flips cross(n, t), so the handedness flips with it.
      m.tangents.emplace_back(t, (tan[4 * i + 3] < 0.0f) != mirrored ? -1.0f : 1.0f);
    }
    part.has_tangents = true;
  }
  if (const int idx = attribute("TEXCOORD_0"); idx >= 0) {
    same_count(idx, "TEXCOORD_0");
    const std::vector<float> uv = reader.floats(idx, 2, "TEXCOORD_0");
    for (size_t i = 0; i < n; ++i) m.uvs.emplace_back(uv[2 * i], uv[2 * i + 1]);
    part.has_uvs = true;
  }

  std::vector<uint32_t> idx;
  if (prim.indices >= 0) {
    idx = reader.indices(prim.indices);
  } else {
    idx.resize(n);
    for (uint32_t i = 0; i < n; ++i) idx[i] = i;
  }
  m.indices = triangulate(prim.mode, std::move(idx));
  if (mirrored) {
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  }
  for (uint32_t i : m.indices) {
    if (i >= n) reader.fail("index " + std::to_string(i) + " is out of range (" + std::to_string(n) + " vertices)");
  }
  return part;
}

void collect(const tinygltf::Model& model, const Reader& reader, int node_index, const glm::mat4& parent,
             std::set<int>& path, std::vector<Part>& parts) {
  if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size()) reader.fail("a scene refers to a missing node");
  if (!path.insert(node_index).second) reader.fail("the node hierarchy contains a cycle");
  const tinygltf::Node& node = model.nodes[node_index];
  const glm::mat4 world = parent * local_transform(node);
  if (node.mesh >= 0) {
    if (static_cast<size_t>(node.mesh) >= model.meshes.size()) reader.fail("a node refers to a missing mesh");
    for (const tinygltf::Primitive& prim : model.meshes[node.mesh].primitives) {
      const bool triangles = prim.mode == TINYGLTF_MODE_TRIANGLES || prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
                             prim.mode == TINYGLTF_MODE_TRIANGLE_FAN;
      if (triangles) parts.push_back(read_primitive(reader, prim, world));  // points and lines are skipped
    }
  }
  for (int child : node.children) collect(model, reader, child, world, path, parts);
  path.erase(node_index);
}

std::vector<int> root_nodes(const tinygltf::Model& model) {
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
                          ? model.defaultScene
                          : 0;
    return model.scenes[scene].nodes;
  }
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes)
    for (int child : node.children)
      if (child >= 0 && static_cast<size_t>(child) < is_child.size()) is_child[child] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  return roots;
}

// Attributes missing from only some parts are completed per part, so the merged mesh has them
// everywhere; missing from all parts, they are left to finish_mesh, which then also smooths
// normals across part boundaries.
Mesh merge(std::vector<Part>& parts) {
  const bool all_uvs = std::all_of(parts.begin(), parts.end(), [](const Part& p) { return p.has_uvs; });
  const bool any_normals = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.has_normals; });
  const bool any_tangents = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.has_tangents; });
  const bool any_uvs = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.has_uvs; });
  // Tangents are derived per part when some part has them, or when uvs are about to be dropped
  // (so the parts that had uvs still get uv-derived tangents).
  const bool part_tangents = any_tangents || (any_uvs && !all_uvs);
  Mesh out;
  for (Part& part : parts) {
    Mesh& m = part.mesh;
    if (any_normals && !part.has_normals) compute_smooth_normals(m);
    if (part_tangents && !part.has_tangents) {
      if (m.normals.empty()) compute_smooth_normals(m);
      compute_tangents(m);
    }
    if (!all_uvs) m.uvs.clear();
    const auto base = static_cast<uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
    out.tangents.insert(out.tangents.end(), m.tangents.begin(), m.tangents.end());
    out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
    for (uint32_t i : m.indices) out.indices.push_back(base + i);
  }
  // Normals computed above only to derive a part's tangents are dropped again when no part
  // had normals: finish_mesh then computes them for the whole mesh (and re-orthogonalises).
  if (!any_normals) out.normals.clear();
  return out;
}

// File access for tinygltf (its buffers and the file itself), confined to the mesh's folder: a
// relative uri such as "../../../etc/passwd" is refused, and so is anything that is not a regular
// file (a FIFO or /dev/zero would block or never end) or is larger than kMaxBufferBytes.
constexpr std::uintmax_t kMaxBufferBytes = std::uintmax_t{1} << 30;

struct Confinement {
  std::filesystem::path root;  // the mesh's folder, canonical
};

std::string confined_problem(const std::string& file, const Confinement& c, std::filesystem::path& resolved) {
  std::error_code ec;
  resolved = std::filesystem::weakly_canonical(file, ec);
  if (ec) return "cannot resolve '" + file + "'";
  auto [r, p] = std::mismatch(c.root.begin(), c.root.end(), resolved.begin(), resolved.end());
  if (r != c.root.end()) return "'" + file + "' is outside the mesh's folder " + c.root.string();
  if (!std::filesystem::is_regular_file(resolved, ec)) return "'" + file + "' is not a regular file";
  const std::uintmax_t size = std::filesystem::file_size(resolved, ec);
  if (ec || size > kMaxBufferBytes)
    return "'" + file + "' is larger than " + std::to_string(kMaxBufferBytes >> 20) + " MiB";
  return {};
}

// Any existing path "exists", so that confined_read() is asked and says what is wrong with it
// (tinygltf would only say "File not found").
bool confined_exists(const std::string& file, void*) {
  std::error_code ec;
  return std::filesystem::exists(file, ec);
}

std::string unexpanded(const std::string& file, void*) { return file; }  // no ~ or $VAR expansion

bool confined_read(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
  std::filesystem::path resolved;
  if (std::string problem = confined_problem(file, *static_cast<Confinement*>(user), resolved); !problem.empty()) {
    if (err) *err += problem;
    return false;
  }
  std::ifstream in(resolved, std::ios::binary);
  out->assign(std::istreambuf_iterator<char>(in), {});
  if (!in.good() && !in.eof()) {
    if (err) *err += "cannot read '" + file + "'";
    return false;
  }
  return true;
}

bool no_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "stylrun writes no glTF files";
  return false;
}

}  // namespace

Mesh load_gltf(const std::filesystem::path& path) {
  const std::string what = "glTF file " + path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(what + ": no such file");

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(ignore_image, nullptr);
  // The folder the file is named in (tinygltf joins uris to it), canonical: a symlinked .gltf
  // reads its buffers beside the link.
  Confinement confinement{std::filesystem::weakly_canonical(std::filesystem::absolute(path).parent_path(), ec)};
  if (ec || confinement.root.empty()) throw Error(what + ": cannot resolve its folder");
  loader.SetFsCallbacks(tinygltf::FsCallbacks{confined_exists, unexpanded, confined_read, no_write, &confinement});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                       : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  } catch (const std::exception& e) {  // nlohmann::json may throw on malformed input
    throw Error(what + ": cannot parse: " + e.what());
  }
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    throw Error(what + ": cannot parse: " + (err.empty() ? std::string("unknown error") : err));
  }
  for (const std::string& ext : model.extensionsRequired) {
    if (!extension_supported(ext)) throw Error(what + ": requires the unsupported glTF extension " + ext);
  }

  const Reader reader(model, what);
  std::vector<Part> parts;
  std::set<int> path_nodes;
  for (int root : root_nodes(model)) collect(model, reader, root, glm::mat4(1.0f), path_nodes, parts);
  if (parts.empty()) throw Error(what + ": the mesh has no triangles (no triangle primitive in the scene)");
  Mesh mesh = merge(parts);
  finish_mesh(mesh, what);
  return mesh;
}

}  // namespace stylrun
