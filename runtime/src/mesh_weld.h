#pragma once
// The mesh as one surface: vertices welded by position, so split vertices (UV seams, flat-shaded
// glTF) do not cut it into pieces. The curvature estimator and the smoothing both work on it.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/mesh.h"

namespace stylrun {

struct WeldedMesh {
  std::vector<uint32_t> weld;                  // per mesh vertex: its welded vertex
  std::vector<glm::dvec3> points;              // per welded vertex
  std::vector<std::array<uint32_t, 3>> faces;  // the mesh's triangles over welded vertices
};

// To 1e-6 of the mesh's extent: a seam's two copies of a vertex, computed from angles 0 and 2 pi,
// differ in their last bits.
WeldedMesh weld_mesh(const Mesh& mesh);

// Per welded vertex: the unit sum of its faces' area vectors (zero where it has no face).
std::vector<glm::dvec3> area_weighted_normals(const WeldedMesh& w);

}  // namespace stylrun
