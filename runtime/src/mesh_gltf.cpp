// glTF 2.0 scenes as one triangle mesh: the node hierarchy walked without recursion, each
// triangle primitive read in world space (morph targets at their default weights, normals
// flat when the file has none, double-sided materials facing both ways), then merged. The
// file itself is read by gltf/gltf_model.cpp and its accessors by gltf/gltf_accessors.cpp.
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_accessors.h"
#include "gltf/gltf_model.h"
#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

using gltf::AccessorReader;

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
  bool has_tangents = false, has_uvs = false;
  int node = -1, material = -1;
};

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return nullptr;
  }
}

// How many triangles `count` indices make in `mode` (a triangle mode).
size_t triangle_count(int mode, size_t count) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return count / 3;
  return count >= 3 ? count - 2 : 0;
}

std::vector<uint32_t> triangulate(int mode, std::vector<uint32_t> idx) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    idx.resize(idx.size() - idx.size() % 3);
    return idx;
  }
  out.reserve(3 * triangle_count(mode, idx.size()));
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

// Each triangle once more, wound the other way, its normals reversed (so the side facing the
// viewer is always a front face with its normal towards the viewer). The tangent keeps its
// direction and the bitangent too: w flips with the normal.
void add_back_faces(Mesh& m) {
  const auto n = static_cast<uint32_t>(m.positions.size());
  const size_t triangles = m.triangle_count();
  m.positions.reserve(2 * n);
  m.indices.reserve(6 * triangles);
  for (uint32_t i = 0; i < n; ++i) {
    m.positions.push_back(m.positions[i]);
    m.normals.push_back(-m.normals[i]);
    if (!m.tangents.empty()) m.tangents.push_back(glm::vec4(glm::vec3(m.tangents[i]), -m.tangents[i].w));
    if (!m.uvs.empty()) m.uvs.push_back(m.uvs[i]);
  }
  for (size_t t = 0; t < triangles; ++t)
    m.indices.insert(m.indices.end(), {m.indices[3 * t] + n, m.indices[3 * t + 2] + n, m.indices[3 * t + 1] + n});
}

// Budgets for the whole merged mesh, checked before each primitive is read.
struct Budget {
  size_t vertices = kMaxMeshVertices, triangles = kMaxMeshTriangles;
};

class SceneReader {
 public:
  SceneReader(const tinygltf::Model& model, const std::string& what, const MeshOptions& options)
      : model_(model), reader_(model, what), options_(options) {}

  Mesh read() {
    read_parts();
    Mesh mesh = merge();
    if (skipped_.size() > kMaxWarnings)
      warnings_.push_back("and " + std::to_string(skipped_.size() - kMaxWarnings) + " more primitives of lines or points are skipped");
    mesh.warnings = std::move(warnings_);
    return mesh;
  }

  // Each triangle primitive of each node apart, with its node and material (docs/scenes.md).
  std::vector<GltfObject> read_objects() {
    read_parts();
    std::vector<GltfObject> out;
    for (Part& part : parts_) {
      GltfObject o;
      const tinygltf::Node& node = model_.nodes[part.node];
      o.node = node.name.empty() ? "node " + std::to_string(part.node) : node.name;
      o.material_index = part.material;
      if (part.material >= 0) o.material = model_.materials[part.material].name;
      o.mesh = std::move(part.mesh);
      out.push_back(std::move(o));
    }
    if (skipped_.size() > kMaxWarnings)
      warnings_.push_back("and " + std::to_string(skipped_.size() - kMaxWarnings) + " more primitives of lines or points are skipped");
    if (!out.empty()) out.front().mesh.warnings = std::move(warnings_);
    return out;
  }

  // The directional lights of KHR_lights_punctual placed by the walk of read_objects(): each
  // shines down its node's -Z. Point and spot lights have no direction a style's light can take.
  std::vector<GltfLight> lights(std::vector<std::string>& warnings) const {
    std::vector<GltfLight> out;
    for (const auto& [index, world] : light_nodes_) {
      const tinygltf::Light& l = model_.lights[index];
      const std::string name = l.name.empty() ? "light " + std::to_string(index) : l.name;
      if (l.type != "directional") {
        warnings.push_back("light '" + name + "' is a " + l.type + " light and is not used: a style's lights are directional");
        continue;
      }
      const glm::vec3 toward = glm::vec3(world * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
      if (!(glm::length(toward) > 0.0f) || !std::isfinite(glm::length(toward))) reader_.fail("light '" + name + "' has no direction");
      out.push_back({name, glm::normalize(toward)});
    }
    return out;
  }

 private:
  void read_parts() {
    check_hierarchy();
    const std::vector<std::pair<int, glm::mat4>> instances = mesh_instances();
    // The whole scene's size from its counts alone, before any primitive is read: a small file
    // naming one big accessor from many nodes fails at once.
    for (const auto& instance : instances)
      for_each_triangle_primitive(instance.first, [&](const tinygltf::Primitive& prim, const std::string& name) { reserve(prim, name); });
    for (const auto& instance : instances) {
      const glm::mat4& world = instance.second;
      const tinygltf::Node& node = model_.nodes[instance.first];
      // The node's weights override the mesh's (glTF 2.0, 3.7.2.2).
      const std::vector<double>& weights = node.weights.empty() ? model_.meshes[node.mesh].weights : node.weights;
      for_each_triangle_primitive(instance.first, [&](const tinygltf::Primitive& prim, const std::string& name) {
        parts_.push_back(read_primitive(prim, name, weights, world));
        parts_.back().node = instance.first;
        parts_.back().material = prim.material;
      });
    }
    if (parts_.empty()) reader_.fail("the mesh has no triangles (no triangle primitive in the scene)");
  }

  // glTF: a node has at most one parent, and the hierarchy is a forest. Checked up front, so that
  // shared children (a diamond 30 deep is 2^30 paths) are an error, not an exponential walk.
  void check_hierarchy() const {
    std::vector<int> parent(model_.nodes.size(), -1);
    for (size_t p = 0; p < model_.nodes.size(); ++p) {
      for (int child : model_.nodes[p].children) {
        if (child < 0 || static_cast<size_t>(child) >= model_.nodes.size())
          reader_.fail("node " + std::to_string(p) + " has a missing child " + std::to_string(child));
        if (parent[child] >= 0)
          reader_.fail("node " + std::to_string(child) + " has two parents (nodes " + std::to_string(parent[child]) + " and " +
                       std::to_string(p) + "); glTF allows one");
        parent[child] = static_cast<int>(p);
      }
    }
  }

  std::vector<int> root_nodes() const {
    // A "scene" naming no scene is an error, not the first scene: it would draw another model.
    if (model_.defaultScene < -1 || (model_.defaultScene >= 0 && static_cast<size_t>(model_.defaultScene) >= model_.scenes.size()))
      reader_.fail("scene: " + std::to_string(model_.defaultScene) + " is out of range (" + std::to_string(model_.scenes.size()) +
                   " scene(s))");
    if (!model_.scenes.empty()) {
      const size_t scene = model_.defaultScene >= 0 ? static_cast<size_t>(model_.defaultScene) : 0;
      const std::vector<int>& nodes = model_.scenes[scene].nodes;
      for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i] < 0 || static_cast<size_t>(nodes[i]) >= model_.nodes.size())
          reader_.fail("scenes[" + std::to_string(scene) + "].nodes[" + std::to_string(i) + "]: node " + std::to_string(nodes[i]) +
                       " is out of range (" + std::to_string(model_.nodes.size()) + " node(s))");
      return nodes;
    }
    std::vector<bool> is_child(model_.nodes.size(), false);
    for (const tinygltf::Node& node : model_.nodes)
      for (int child : node.children) is_child[child] = true;  // in range: check_hierarchy()
    std::vector<int> roots;
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }

  // Every node with a mesh in the scene, with its world matrix, in depth-first order. The walk is
  // iterative: a chain of 10,000 nodes must not be 10,000 stack frames.
  std::vector<std::pair<int, glm::mat4>> mesh_instances() {
    std::vector<std::pair<int, glm::mat4>> stack, instances;
    const std::vector<int> roots = root_nodes();
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::mat4(1.0f));
    std::vector<bool> visited(model_.nodes.size(), false);
    while (!stack.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      if (index < 0 || static_cast<size_t>(index) >= model_.nodes.size()) reader_.fail("a scene refers to a missing node");
      if (visited[index]) reader_.fail("node " + std::to_string(index) + " is reached twice (a scene lists it twice, or the hierarchy has a cycle)");
      visited[index] = true;
      const tinygltf::Node& node = model_.nodes[index];
      const glm::mat4 world = parent * local_transform(node);
      if (auto light = node.extensions.find("KHR_lights_punctual"); light != node.extensions.end() && light->second.Has("light")) {
        const tinygltf::Value& i = light->second.Get("light");
        if (!i.IsInt() || i.GetNumberAsInt() < 0 || static_cast<size_t>(i.GetNumberAsInt()) >= model_.lights.size())
          reader_.fail("nodes[" + std::to_string(index) + "].extensions.KHR_lights_punctual.light is not one of the file's " +
                       std::to_string(model_.lights.size()) + " light(s)");
        light_nodes_.emplace_back(i.GetNumberAsInt(), world);
      }
      if (node.mesh >= 0) {
        if (static_cast<size_t>(node.mesh) >= model_.meshes.size()) reader_.fail("node " + std::to_string(index) + " refers to a missing mesh");
        instances.emplace_back(index, world);
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.emplace_back(*it, world);
    }
    return instances;
  }

  // fn(primitive, its name for messages) for every triangle primitive of the node's mesh; lines
  // and points are skipped, each with a warning (once, however many nodes share the mesh).
  template <typename Fn>
  void for_each_triangle_primitive(int node_index, Fn&& fn) {
    const int mesh_index = model_.nodes[node_index].mesh;
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const char* mode = mode_name(prim.mode);
      const std::string name = "mesh " + std::to_string(mesh_index) + (mesh.name.empty() ? "" : " '" + mesh.name + "'") +
                               " primitive " + std::to_string(p);
      if (!mode) reader_.fail(name + " has the unknown mode " + std::to_string(prim.mode));
      // A missing material would silently lose its doubleSided: the back faces would not be drawn.
      if (prim.material < -1 || (prim.material >= 0 && static_cast<size_t>(prim.material) >= model_.materials.size()))
        reader_.fail("meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(p) + "].material: " +
                     std::to_string(prim.material) + " is out of range (" + std::to_string(model_.materials.size()) +
                     " material(s))");
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP && prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (skipped_.insert(static_cast<int64_t>(mesh_index) << 32 | static_cast<int64_t>(p)).second) {
          if (skipped_.size() <= kMaxWarnings) warnings_.push_back(name + " is skipped: its mode " + mode + " has no surface to shade");
        }
        continue;
      }
      fn(prim, name);
    }
  }

  bool flat_normals(const tinygltf::Primitive& prim) const {
    return prim.attributes.count("NORMAL") == 0 && options_.missing_normals != MissingNormals::smooth;
  }
  bool double_sided(const tinygltf::Primitive& prim) const {
    return prim.material >= 0 && static_cast<size_t>(prim.material) < model_.materials.size() &&
           model_.materials[prim.material].doubleSided;
  }

  // Takes the primitive's vertices and triangles, as the mesh will hold them, out of the budget.
  void reserve(const tinygltf::Primitive& prim, const std::string& name) {
    auto it = prim.attributes.find("POSITION");
    if (it == prim.attributes.end()) reader_.fail(name + " has no POSITION attribute");
    const size_t n = reader_.count(it->second, name + " POSITION", kMaxMeshVertices);
    const size_t index_count = prim.indices >= 0 ? reader_.count(prim.indices, name + " indices", 3 * kMaxMeshTriangles + 2) : n;
    const size_t sides = double_sided(prim) ? 2 : 1;
    const size_t triangles = triangle_count(prim.mode, index_count) * sides;
    const size_t vertices = (flat_normals(prim) ? 3 * triangle_count(prim.mode, index_count) : n) * sides;
    if (triangles > budget_.triangles || vertices > budget_.vertices)
      reader_.fail(name + " makes the mesh larger than " + std::to_string(kMaxMeshVertices) + " vertices or " +
                   std::to_string(kMaxMeshTriangles) + " triangles");
    budget_.triangles -= triangles;
    budget_.vertices -= vertices;
  }

  Part read_primitive(const tinygltf::Primitive& prim, const std::string& name, const std::vector<double>& weights,
                      const glm::mat4& world) {
    const auto attribute = [&](const std::map<std::string, int>& attributes, const char* semantic) {
      auto it = attributes.find(semantic);
      return it == attributes.end() ? -1 : it->second;
    };
    const int pos_index = attribute(prim.attributes, "POSITION");
    const size_t n = reader_.count(pos_index, name + " POSITION", kMaxMeshVertices);  // within budget: reserve()
    const bool has_normals = attribute(prim.attributes, "NORMAL") >= 0;
    const bool flat = flat_normals(prim);

    Part part;
    Mesh& m = part.mesh;
    std::vector<float> pos = reader_.floats(pos_index, 3, name + " POSITION");
    std::vector<float> nrm, tan;
    const auto same_count = [&](int index, const std::string& semantic) {
      if (reader_.count(index, semantic, n) != n) reader_.fail(semantic + " count differs from POSITION count");
    };
    if (const int idx = attribute(prim.attributes, "NORMAL"); idx >= 0) {
      same_count(idx, name + " NORMAL");
      nrm = reader_.floats(idx, 3, name + " NORMAL");
    }
    if (const int idx = attribute(prim.attributes, "TANGENT"); idx >= 0) {
      same_count(idx, name + " TANGENT");
      tan = reader_.floats(idx, 4, name + " TANGENT");
      part.has_tangents = true;
    }
    apply_morph_targets(prim, name, weights, n, pos, nrm, tan);

    const glm::mat3 linear(world);
    const glm::mat3 normal_matrix = glm::inverseTranspose(linear);
    const bool mirrored = glm::determinant(linear) < 0.0f;
    m.positions.reserve(n);
    for (size_t i = 0; i < n; ++i) m.positions.push_back(glm::vec3(world * glm::vec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0f)));
    for (size_t i = 0; 3 * i < nrm.size(); ++i) {
      const glm::vec3 v = normal_matrix * glm::vec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
      const float len = glm::length(v);
      m.normals.push_back(len > 0.0f ? v / len : v);  // zero or NaN ones are repaired by finish_mesh
    }
    for (size_t i = 0; 4 * i < tan.size(); ++i) {
      const glm::vec3 t = linear * glm::vec3(tan[4 * i], tan[4 * i + 1], tan[4 * i + 2]);
      // A mirror flips cross(n, t), so the handedness flips with it.
      m.tangents.emplace_back(t, (tan[4 * i + 3] < 0.0f) != mirrored ? -1.0f : 1.0f);
    }
    if (const int idx = attribute(prim.attributes, "TEXCOORD_0"); idx >= 0) {
      same_count(idx, name + " TEXCOORD_0");
      const std::vector<float> uv = reader_.floats(idx, 2, name + " TEXCOORD_0");
      for (size_t i = 0; i < n; ++i) m.uvs.emplace_back(uv[2 * i], uv[2 * i + 1]);
      part.has_uvs = true;
    }

    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
      idx = reader_.indices(prim.indices);
    } else {
      idx.resize(n);
      for (uint32_t i = 0; i < n; ++i) idx[i] = i;
    }
    for (uint32_t i : idx)
      if (i >= n) reader_.fail(name + ": index " + std::to_string(i) + " is out of range (" + std::to_string(n) + " vertices)");
    m.indices = triangulate(prim.mode, std::move(idx));
    if (mirrored) {
      for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    }
    // Normals are made here, per primitive, so that the back faces below get theirs reversed.
    if (!has_normals) {
      if (flat) make_flat_normals(m);
      else compute_smooth_normals(m);
    }
    if (double_sided(prim)) add_back_faces(m);
    return part;
  }

  // position += sum of weight * target position, likewise normals and tangents (xyz; the
  // tangent's w stays). Targets with a zero weight are not read.
  void apply_morph_targets(const tinygltf::Primitive& prim, const std::string& name, const std::vector<double>& weights,
                           size_t n, std::vector<float>& pos, std::vector<float>& nrm, std::vector<float>& tan) const {
    for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
      const auto w = static_cast<float>(weights[t]);
      if (w == 0.0f) continue;
      if (!std::isfinite(w)) reader_.fail(name + " morph target " + std::to_string(t) + " has a non-finite weight");
      const auto add = [&](const char* semantic, std::vector<float>& into, int stride) {
        auto it = prim.targets[t].find(semantic);
        if (it == prim.targets[t].end() || into.empty()) return;
        const std::string what = name + " morph target " + std::to_string(t) + " " + semantic;
        if (reader_.count(it->second, what, n) != n) reader_.fail(what + " count differs from POSITION count");
        const std::vector<float> delta = reader_.floats(it->second, 3, what);
        for (size_t i = 0; i < n; ++i)
          for (int c = 0; c < 3; ++c) into[stride * i + c] += w * delta[3 * i + c];
      };
      add("POSITION", pos, 3);
      add("NORMAL", nrm, 3);
      add("TANGENT", tan, 4);
    }
  }

  // Uvs missing from only some parts are dropped everywhere; tangents are then derived per part
  // first (so the parts that had uvs still get uv-derived tangents), and likewise when only some
  // parts bring tangents.
  Mesh merge() {
    const bool all_uvs = std::all_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.has_uvs; });
    const bool any_tangents = std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.has_tangents; });
    const bool any_uvs = std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.has_uvs; });
    const bool part_tangents = any_tangents || (any_uvs && !all_uvs);
    Mesh out;
    for (Part& part : parts_) {
      Mesh& m = part.mesh;
      if (part_tangents && !part.has_tangents) compute_tangents(m);
      if (!all_uvs) m.uvs.clear();
      const auto base = static_cast<uint32_t>(out.positions.size());
      out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
      out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
      out.tangents.insert(out.tangents.end(), m.tangents.begin(), m.tangents.end());
      out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
      for (uint32_t i : m.indices) out.indices.push_back(base + i);
      m = Mesh();  // the merged copy is the one kept
    }
    return out;
  }

  const tinygltf::Model& model_;
  AccessorReader reader_;
  MeshOptions options_;
  Budget budget_;
  std::vector<Part> parts_;
  std::vector<std::pair<int, glm::mat4>> light_nodes_;
  std::vector<std::string> warnings_;
  // Primitives of lines or points (mesh << 32 | primitive), each warned about once, the first
  // kMaxWarnings by name.
  static constexpr size_t kMaxWarnings = 20;
  std::set<int64_t> skipped_;
};

}  // namespace

GltfScene load_gltf_scene(const std::filesystem::path& path, const MeshOptions& options) {
  const std::string what = "glTF file " + path.string();
  const tinygltf::Model model = gltf::read_model(path, what);
  SceneReader reader(model, what, options);
  GltfScene scene;
  scene.objects = reader.read_objects();
  if (!scene.objects.empty()) scene.warnings = std::move(scene.objects.front().mesh.warnings);
  scene.lights = reader.lights(scene.warnings);
  for (GltfObject& o : scene.objects) finish_mesh(o.mesh, what + " node '" + o.node + "'");
  return scene;
}

Mesh load_gltf(const std::filesystem::path& path, const MeshOptions& options) {
  const std::string what = "glTF file " + path.string();
  const tinygltf::Model model = gltf::read_model(path, what);  // refuses unsupported required extensions
  Mesh mesh = SceneReader(model, what, options).read();
  finish_mesh(mesh, what);
  return mesh;
}

}  // namespace stylrun
