#pragma once
// The surface smoothing of docs/style-format.md ("Surface scale") written from its text alone,
// sharing no code with stylrun's (runtime/src/mesh_smoothing.cpp): vertices welded on the grid
// the format states, cotangents from the edge lengths, and the implicit step solved exactly by a sparse
// Cholesky factorisation (Eigen's SimplicialLDLT) where stylrun runs conjugate gradients.
#include <array>
#include <cstdint>
#include <vector>

namespace stylc::independent {

using Vec3 = std::array<double, 3>;

// One unit normal per input vertex, smoothed at `scale` bounding radii. `triangles` index
// `positions`, counter-clockwise from the outside.
std::vector<Vec3> reference_smoothed_normals(const std::vector<Vec3>& positions, const std::vector<uint32_t>& triangles,
                                             double scale);

}  // namespace stylc::independent
