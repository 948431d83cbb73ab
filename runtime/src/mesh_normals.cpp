#include <cmath>
#include <cstring>
#include <unordered_map>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

// Exact-bit position key: welding only identical positions never merges distinct geometry.
struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof(bits)) == 0; }
};
struct PositionKeyHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

PositionKey key_of(glm::vec3 p) {
  // +0 and -0 compare equal as floats but differ in bits; fold them together.
  for (int i = 0; i < 3; ++i)
    if (p[i] == 0.0f) p[i] = 0.0f;
  PositionKey k;
  std::memcpy(k.bits, &p, sizeof(k.bits));
  return k;
}

float corner_angle(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la == 0.0 || lb == 0.0) return 0.0f;
  return static_cast<float>(std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
}

glm::vec3 fallback_tangent(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

}  // namespace

void compute_smooth_normals(Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  std::unordered_map<PositionKey, uint32_t, PositionKeyHash> groups;
  std::vector<uint32_t> group_of(n);
  for (size_t i = 0; i < n; ++i) {
    group_of[i] = groups.emplace(key_of(mesh.positions[i]), static_cast<uint32_t>(groups.size())).first->second;
  }
  std::vector<glm::dvec3> sum(groups.size(), glm::dvec3(0.0));
  // A vertex whose weighted normals cancel (e.g. a sheet folded onto itself) falls back to the
  // normal of the first face that touches it.
  std::vector<glm::dvec3> first_face(groups.size(), glm::dvec3(0.0));
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t idx[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const glm::dvec3 p[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(cross);
    if (!(len > 0.0) || !std::isfinite(len)) continue;  // degenerate: no direction to give
    const glm::dvec3 face = cross / len;
    for (int c = 0; c < 3; ++c) {
      const uint32_t g = group_of[idx[c]];
      sum[g] += face * static_cast<double>(corner_angle(p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]));
      if (first_face[g] == glm::dvec3(0.0)) first_face[g] = face;
    }
  }
  mesh.normals.assign(n, glm::vec3(0.0f, 0.0f, 1.0f));
  for (size_t i = 0; i < n; ++i) {
    const uint32_t g = group_of[i];
    const double len = glm::length(sum[g]);
    if (len > 1e-12) {
      mesh.normals[i] = glm::vec3(sum[g] / len);
    } else if (first_face[g] != glm::dvec3(0.0)) {
      mesh.normals[i] = glm::vec3(first_face[g]);
    }
    // else: the vertex is in no triangle; +Z is as good as any unit vector.
  }
}

void make_flat_normals(Mesh& mesh) {
  Mesh flat;
  const size_t corners = mesh.triangle_count() * 3;
  flat.positions.reserve(corners);
  flat.normals.reserve(corners);
  const bool uvs = !mesh.uvs.empty(), tangents = !mesh.tangents.empty();
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* idx = &mesh.indices[3 * t];
    const glm::dvec3 a = mesh.positions[idx[0]], b = mesh.positions[idx[1]], c = mesh.positions[idx[2]];
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    const double len = glm::length(cross);
    const glm::vec3 face = len > 0.0 && std::isfinite(len) ? glm::vec3(cross / len) : glm::vec3(0.0f);
    for (int k = 0; k < 3; ++k) {
      flat.indices.push_back(static_cast<uint32_t>(flat.positions.size()));
      flat.positions.push_back(mesh.positions[idx[k]]);
      flat.normals.push_back(face);
      if (uvs) flat.uvs.push_back(mesh.uvs[idx[k]]);
      if (tangents) flat.tangents.push_back(mesh.tangents[idx[k]]);
    }
  }
  flat.warnings = std::move(mesh.warnings);
  mesh = std::move(flat);
}

void compute_tangents(Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  if (mesh.normals.size() != n) throw Error("compute_tangents needs one normal per vertex");
  std::vector<glm::dvec3> tan(n, glm::dvec3(0.0)), bitan_down(n, glm::dvec3(0.0));
  if (mesh.uvs.size() == n) {
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
      const glm::dvec3 e1 = glm::dvec3(mesh.positions[i1]) - glm::dvec3(mesh.positions[i0]);
      const glm::dvec3 e2 = glm::dvec3(mesh.positions[i2]) - glm::dvec3(mesh.positions[i0]);
      const glm::dvec2 d1 = glm::dvec2(mesh.uvs[i1]) - glm::dvec2(mesh.uvs[i0]);
      const glm::dvec2 d2 = glm::dvec2(mesh.uvs[i2]) - glm::dvec2(mesh.uvs[i0]);
      const double det = d1.x * d2.y - d2.x * d1.y;
      if (std::abs(det) < 1e-20) continue;  // zero uv area: the triangle defines no direction
      // Solve [e1 e2] = [T B] [d1 d2] for T = dP/du and B = dP/dv; the signed det keeps
      // mirrored uv islands' orientation, which decides w below.
      const glm::dvec3 t_dir = (e1 * d2.y - e2 * d1.y) / det;
      const glm::dvec3 b_dir = (e2 * d1.x - e1 * d2.x) / det;
      for (uint32_t i : {i0, i1, i2}) {
        tan[i] += t_dir;
        bitan_down[i] += b_dir;
      }
    }
  }
  mesh.tangents.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 normal = mesh.normals[i];
    const glm::dvec3 ortho = tan[i] - normal * glm::dot(normal, tan[i]);
    const double len = glm::length(ortho);
    if (len > 1e-12 * (1.0 + glm::length(tan[i])) && std::isfinite(len)) {
      const glm::dvec3 t = ortho / len;
      // The stored bitangent points up the texture, i.e. towards -v (see mesh.h).
      const double side = glm::dot(glm::cross(normal, t), -bitan_down[i]);
      mesh.tangents[i] = glm::vec4(glm::vec3(t), side < 0.0 ? -1.0f : 1.0f);
    } else {
      mesh.tangents[i] = glm::vec4(fallback_tangent(mesh.normals[i]), 1.0f);
    }
  }
}

}  // namespace stylrun
