#pragma once
// shadow(L) from docs/style-format.md ("Cast shadows") without its shadow map: whether light L
// reaches a surface point, by casting the ray from the point toward the light against the mesh's
// triangles (Embree 3, Debian's libembree-dev). It shares nothing with the shadow pass but the
// mesh and the rule that a surface facing away from L is in shadow.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace independent {

struct Triangles {
  std::vector<std::array<float, 3>> vertices;  // model space
  std::vector<uint32_t> indices;               // three per triangle
  std::vector<std::array<float, 3>> normals;   // NORMAL, one per vertex; empty when the file has none
};

// The triangles of a glTF file as stylrun --export-mesh writes it (one mesh, one primitive of
// indexed triangles); empty on a file it cannot read (tests/independent/mesh_file.cpp).
Triangles read_gltf_triangles(const std::filesystem::path& path);

// A UV sphere of `radius` at the origin with its vertices on the sphere.
Triangles uv_sphere(double radius, int rings, int segments);

class RayScene {
 public:
  explicit RayScene(const Triangles& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;
  // Whether the ray origin + t dir, t in (tnear, infinity), meets a triangle turned toward where
  // the ray goes (a front face seen from there: the faces a shadow map from there draws).
  bool occluded(const std::array<double, 3>& origin, const std::array<double, 3>& dir, double tnear) const;
  // The lit value of shadow(L) at model-space point p with model-space unit normal n, `l` the unit
  // world direction toward the light: 0 where n . l <= 1e-4 or the ray meets the mesh farther than
  // tnear, 1 elsewhere.
  double visibility(const std::array<double, 3>& p, const std::array<double, 3>& n, const std::array<double, 3>& l,
                    double tnear) const;

 private:
  Triangles mesh_;  // the filter's copy: which way each triangle turns
  void* device_;
  void* scene_;
};

}  // namespace independent
