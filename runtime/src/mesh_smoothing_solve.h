#pragma once
// The smoothing of mesh_smoothing.h on an already welded mesh: any per-welded-vertex field, so
// the curvature estimator at a scale (mesh_curvature.cpp) filters its mean curvature as the
// normals are filtered.
#include <vector>

#include "mesh_weld.h"
#include "stylrun/mesh_smoothing.h"

namespace stylrun {

// `fields` per welded vertex, `columns` values each (row-major), smoothed in place. Throws for a
// scale outside (0, kMaxSurfaceScale].
void smooth_welded_fields(const WeldedMesh& w, double scale, int columns, std::vector<double>& fields,
                          const SmoothingOptions& options = {}, SmoothingReport* report = nullptr);

// Unit normals per welded vertex at `scale`.
std::vector<glm::dvec3> smoothed_welded_normals(const WeldedMesh& w, double scale, const SmoothingOptions& options = {},
                                                SmoothingReport* report = nullptr);

}  // namespace stylrun
