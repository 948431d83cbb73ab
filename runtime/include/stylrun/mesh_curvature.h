#pragma once
// Per-vertex mean curvature of a mesh (quality.curvature_estimator: mesh, docs/forward.md): the
// estimate that does not show the tessellation, where the screen-space stencil of interpolated
// normals is constant over each triangle.
#include <vector>

#include "stylrun/mesh.h"

namespace stylrun {

// Rusinkiewicz, "Estimating Curvatures and Their Derivatives on Triangle Meshes" (3DPVT 2004):
// per face, the second fundamental form that best maps the three edges to the differences of
// their vertices' normals (least squares); per vertex, the area-weighted mean of its faces'
// mean curvatures (a third of each face's area: the paper's Voronoi weights differ only on
// obtuse triangles, and its rotation of each face's tensor into the vertex frame leaves the
// trace, the mean curvature, unchanged to first order). The mesh is welded by position first (to
// 1e-6 of its extent) and
// its normals recomputed from the welded faces, so split vertices (UV seams, flat-shaded glTF)
// do not break the estimate. Positive where the surface bends away from its normal (a sphere of
// radius r: 1 / r), in 1 / model units. `scale` > 0 filters that field twice by the step that
// smooths the normals at the scale (mesh_smoothing.h): the mean curvature of the surface there.
std::vector<float> mean_curvature(const Mesh& mesh, double scale);
// At the mesh's own surface_scale: what the G-buffer and the exported mesh carry.
std::vector<float> mean_curvature(const Mesh& mesh);

}  // namespace stylrun
