#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

template <typename T>
void check_length(const std::vector<T>& attribute, size_t vertices, const char* name, const std::string& what) {
  if (!attribute.empty() && attribute.size() != vertices) {
    throw Error(what + ": " + std::to_string(attribute.size()) + " " + name + " for " +
                std::to_string(vertices) + " vertices");
  }
}

// Zero or non-finite normals (seen in real exports) are replaced rather than rejected.
void repair_normals(Mesh& mesh) {
  std::vector<size_t> bad;
  for (size_t i = 0; i < mesh.normals.size(); ++i) {
    const glm::vec3 n = mesh.normals[i];
    const float len = finite(n) ? glm::length(n) : 0.0f;
    if (len > 1e-20f && std::isfinite(len)) {
      mesh.normals[i] = n / len;
    } else {
      bad.push_back(i);
    }
  }
  if (bad.empty()) return;
  Mesh computed;
  computed.positions = mesh.positions;
  computed.indices = mesh.indices;
  compute_smooth_normals(computed);
  for (size_t i : bad) mesh.normals[i] = computed.normals[i];
}

// Given tangents are re-orthogonalised against the (possibly repaired) normals; if any is
// unusable, all are recomputed, since a half-given tangent field has no consistent source.
bool orthogonalise_tangents(Mesh& mesh) {
  for (size_t i = 0; i < mesh.tangents.size(); ++i) {
    const glm::vec3 n = mesh.normals[i];
    const glm::vec3 t(mesh.tangents[i]);
    const glm::vec3 ortho = t - n * glm::dot(n, t);
    const float len = finite(ortho) ? glm::length(ortho) : 0.0f;
    if (!(len > 1e-6f) || !std::isfinite(mesh.tangents[i].w)) return false;
    mesh.tangents[i] = glm::vec4(ortho / len, mesh.tangents[i].w < 0.0f ? -1.0f : 1.0f);
  }
  return true;
}

}  // namespace

Mesh load_mesh(const std::string& source, const MeshOptions& options) {
  if (source.rfind(kBuiltinPrefix, 0) == 0) return make_builtin(std::string_view(source).substr(kBuiltinPrefix.size()));
  const std::filesystem::path path(source);
  const std::string ext = lower_extension(path);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(path, options);
  if (ext == ".obj") return load_obj(path, options);
  throw Error("mesh " + source + ": unknown mesh kind (expected builtin:NAME, .gltf, .glb or .obj)");
}

size_t remove_degenerate_triangles(Mesh& mesh) {
  size_t kept = 0;
  const size_t triangles = mesh.triangle_count();
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    bool degenerate = a == b || b == c || a == c;
    if (!degenerate) {
      const glm::dvec3 e1 = glm::dvec3(mesh.positions[b]) - glm::dvec3(mesh.positions[a]);
      const glm::dvec3 e2 = glm::dvec3(mesh.positions[c]) - glm::dvec3(mesh.positions[a]);
      const glm::dvec3 n = glm::cross(e1, e2);
      // |e1 x e2|^2 = |e1|^2 |e2|^2 sin^2(angle): scale-free, so tiny but well-shaped
      // triangles survive while collinear or zero-length-edge ones (sin^2 < 1e-12) go.
      degenerate = glm::dot(n, n) <= 1e-12 * glm::dot(e1, e1) * glm::dot(e2, e2);
    }
    if (!degenerate) {
      std::copy_n(mesh.indices.begin() + 3 * t, 3, mesh.indices.begin() + 3 * kept);
      ++kept;
    }
  }
  mesh.indices.resize(3 * kept);
  return triangles - kept;
}

void finish_mesh(Mesh& mesh, const std::string& what) {
  const size_t n = mesh.vertex_count();
  if (mesh.indices.empty() || n == 0) throw Error(what + ": the mesh has no triangles");
  if (mesh.indices.size() % 3 != 0) {
    throw Error(what + ": index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3");
  }
  check_length(mesh.normals, n, "normals", what);
  check_length(mesh.tangents, n, "tangents", what);
  check_length(mesh.uvs, n, "uvs", what);
  for (size_t i = 0; i < n; ++i) {
    if (!finite(mesh.positions[i])) {
      throw Error(what + ": vertex " + std::to_string(i) + " has a non-finite position (NaN or Inf)");
    }
  }
  for (size_t i = 0; i < mesh.uvs.size(); ++i) {
    if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y)) {
      throw Error(what + ": vertex " + std::to_string(i) + " has a non-finite texture coordinate");
    }
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= n) {
      throw Error(what + ": index " + std::to_string(mesh.indices[i]) + " is out of range (" +
                  std::to_string(n) + " vertices)");
    }
  }
  const size_t before = mesh.triangle_count();
  remove_degenerate_triangles(mesh);
  if (mesh.indices.empty()) {
    throw Error(what + ": all " + std::to_string(before) + " triangles are degenerate");
  }
  if (mesh.normals.empty()) {
    compute_smooth_normals(mesh);
  } else {
    repair_normals(mesh);
  }
  if (mesh.tangents.empty() || !orthogonalise_tangents(mesh)) {
    mesh.tangents.clear();
    compute_tangents(mesh);
  }
}

BoundingSphere bounding_sphere(const Mesh& mesh) {
  if (mesh.positions.empty()) return {};
  glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  BoundingSphere sphere{(lo + hi) * 0.5f, 0.0f};
  for (const glm::vec3& p : mesh.positions) sphere.radius = std::max(sphere.radius, glm::distance(p, sphere.center));
  return sphere;
}

}  // namespace stylrun
