#pragma once
// The smoothing of mesh_smoothing.h on an already welded mesh, for the curvature estimator at a
// scale (mesh_curvature.cpp): unit normals per welded vertex.
#include <vector>

#include "mesh_weld.h"
#include "stylrun/mesh_smoothing.h"

namespace stylrun {

std::vector<glm::dvec3> smoothed_welded_normals(const WeldedMesh& w, double scale, const SmoothingOptions& options = {},
                                                SmoothingReport* report = nullptr);

}  // namespace stylrun
