#include "stylrun/scene.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "stylrun/error.h"

namespace stylrun {

Mesh merge_objects(const std::vector<SceneObject>& objects, std::vector<float>* vertex_objects) {
  size_t vertices = 0, triangles = 0;
  for (const SceneObject& o : objects) {
    vertices += o.mesh.vertex_count();
    triangles += o.mesh.triangle_count();
  }
  if (vertices > kMaxMeshVertices || triangles > kMaxMeshTriangles)
    throw Error("the scene's " + std::to_string(objects.size()) + " objects hold " +
                std::to_string(vertices) + " vertices and " + std::to_string(triangles) +
                " triangles, more than the " + std::to_string(kMaxMeshVertices) + " of each a mesh may have");
  Mesh out;
  out.positions.reserve(vertices);
  out.normals.reserve(vertices);
  out.tangents.reserve(vertices);
  out.indices.reserve(3 * triangles);
  if (vertex_objects) vertex_objects->clear();
  for (size_t k = 0; k < objects.size(); ++k) {
    const Mesh& m = objects[k].mesh;
    const auto base = static_cast<uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
    out.tangents.insert(out.tangents.end(), m.tangents.begin(), m.tangents.end());
    for (uint32_t i : m.indices) out.indices.push_back(base + i);
    if (vertex_objects)
      vertex_objects->insert(vertex_objects->end(), m.vertex_count(), static_cast<float>(k + 1));
  }
  return out;
}

BoundingSphere bounding_sphere(const std::vector<const Mesh*>& meshes) {
  bool any = false;
  glm::vec3 lo(0.0f), hi(0.0f);
  for (const Mesh* m : meshes)
    for (const glm::vec3& p : m->positions) {
      lo = any ? glm::min(lo, p) : p;
      hi = any ? glm::max(hi, p) : p;
      any = true;
    }
  BoundingSphere sphere{(lo + hi) * 0.5f, 0.0f};
  for (const Mesh* m : meshes)
    for (const glm::vec3& p : m->positions)
      sphere.radius = std::max(sphere.radius, glm::distance(p, sphere.center));
  return sphere;
}

void place_mesh(Mesh& mesh, float scale, const glm::vec3& rotation_deg, const glm::vec3& translation) {
  glm::mat4 r(1.0f);
  r = glm::rotate(r, glm::radians(rotation_deg.z), {0, 0, 1});
  r = glm::rotate(r, glm::radians(rotation_deg.y), {0, 1, 0});
  r = glm::rotate(r, glm::radians(rotation_deg.x), {1, 0, 0});
  const glm::mat3 rotation(r);
  for (glm::vec3& p : mesh.positions) p = rotation * (scale * p) + translation;
  for (glm::vec3& n : mesh.normals) n = rotation * n;
  for (glm::vec4& t : mesh.tangents) t = glm::vec4(rotation * glm::vec3(t), t.w);
}

}  // namespace stylrun
