#pragma once
// Per-vertex normals of a mesh smoothed at a scale (issue #31, docs/style-format.md "Surface
// scale"): what the normal-reading parametrizations and the mesh curvature see when a style asks
// for the surface at that scale instead of every small bump.
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/mesh.h"

namespace stylrun {

// The smoothing is one implicit step of the heat flow over the welded mesh, (M + t L) N = M N0,
// with L the cotangent Laplacian, M the lumped (one third of each face) vertex areas, N0 the
// area-weighted vertex normals and t = (s R)^2 / 2 for scale s and bounding radius R: to first
// order a Gaussian of standard deviation s R along the surface, whatever the tessellation (L and M
// are the linear finite elements'). Solved by conjugate gradients from N0, rows renormalized.
struct SmoothingOptions {
  double tolerance = 1e-4;   // CG's relative residual |A x - b| / |b|, per coordinate
  int max_iterations = 400;  // bounds the time on a large mesh at a large scale (docs/limits.md)
};

struct SmoothingReport {
  int iterations = 0;   // the most CG took over the three coordinates
  double residual = 0;  // the largest relative residual it stopped at
};

// The largest scale accepted, in bounding radii: beyond it the whole object is one blur.
constexpr double kMaxSurfaceScale = 1.0;

// One normal per mesh vertex (split copies of a vertex get the same one). `scale` in
// (0, kMaxSurfaceScale]; a vertex whose smoothed normal vanishes keeps its own.
std::vector<glm::vec3> smoothed_normals(const Mesh& mesh, double scale, const SmoothingOptions& options = {},
                                        SmoothingReport* report = nullptr);

// The mesh as a style at `scale` sees it (the manifest's "surface_scale"): its normals smoothed,
// its tangents made orthogonal to them again, and mesh.surface_scale set for its mean curvature.
// Positions, and so silhouettes, depths and shadows, do not change. Scale 0 leaves it as it is.
void apply_surface_scale(Mesh& mesh, double scale);

}  // namespace stylrun
