#pragma once
// A scene's geometry (docs/scenes.md): several objects in world space, each bound through its
// material name to a style. The G-buffer and the shadow maps draw them as one merged mesh; the
// object pass draws the same triangles with each vertex carrying its object's number, so a pixel
// knows whose surface it shows.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/mesh.h"

namespace stylrun {

// At most this many objects in a scene: each is a number in the object image (a float, exact far
// beyond it) and its screen rectangle is computed every frame.
constexpr size_t kMaxSceneObjects = 1024;

struct SceneObject {
  std::string name;         // for messages: the glTF node, or the scene file's object
  std::string material;     // what the scene binds to a style
  int material_index = -1;  // the glTF material's index (-1: none, or not from glTF)
  Mesh mesh;                // world space, finished
};

// The objects as one mesh (texture coordinates dropped: styles read none) and, when asked, each
// vertex's object number plus one (0 is left for the background). Throws when the merged mesh is
// larger than kMaxMeshVertices or kMaxMeshTriangles.
Mesh merge_objects(const std::vector<SceneObject>& objects, std::vector<float>* vertex_objects = nullptr);

// The bounding sphere (as bounding_sphere() computes it) of the positions of several meshes.
BoundingSphere bounding_sphere(const std::vector<const Mesh*>& meshes);

// A finished mesh placed by `scale` (positive, uniform), then rotations about X, Y and Z in that
// order (degrees), then `translation`: positions, normals and tangents.
void place_mesh(Mesh& mesh, float scale, const glm::vec3& rotation_deg, const glm::vec3& translation);

}  // namespace stylrun
