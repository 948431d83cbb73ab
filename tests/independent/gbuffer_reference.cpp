#include "gbuffer_reference.h"

#include <cmath>

namespace independent {
namespace {

struct Neighbour {
  bool usable = false;
  double nx = 0, ny = 0;
};

// Inside the image, covered, within 5 % of the centre's depth; its normal normalized, or the
// centre's where it has no length.
Neighbour neighbour(const GBufferImages& g, int x, int y, double depth, const double centre[3]) {
  Neighbour q;
  if (!g.same_surface(x, y, depth)) return q;
  const float* n = g.normal.at(x, y);
  const double l = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
  q.usable = true;
  q.nx = l > 0 ? n[0] / l : centre[0];
  q.ny = l > 0 ? n[1] / l : centre[1];
  return q;
}

// d/d(pixel) of one component across the centre c, from the neighbours a (+) and b (-).
double derivative(const Neighbour& a, const Neighbour& b, double va, double vb, double c, int width) {
  if (a.usable && b.usable) return (va - vb) / (2.0 * width);
  if (a.usable) return (va - c) / width;
  if (b.usable) return (c - vb) / width;
  return 0;
}

}  // namespace

double mean_curvature(const GBufferImages& g, int x, int y, int width) {
  const float* c = g.normal.at(x, y);
  const double l = std::sqrt(double(c[0]) * c[0] + double(c[1]) * c[1] + double(c[2]) * c[2]);
  const double n[3] = {l > 0 ? c[0] / l : 0, l > 0 ? c[1] / l : 0, l > 0 ? c[2] / l : 1};
  const double depth = g.depth.at(x, y)[0];
  // Rows go down in the image and +y is up in view space: the row above is +y.
  const Neighbour east = neighbour(g, x + width, y, depth, n), west = neighbour(g, x - width, y, depth, n);
  const Neighbour north = neighbour(g, x, y - width, depth, n), south = neighbour(g, x, y + width, depth, n);
  const double dx = derivative(east, west, east.nx, west.nx, n[0], width);
  const double dy = derivative(north, south, north.ny, south.ny, n[1], width);
  return 0.5 * (dx + dy) * g.normal.height;
}

}  // namespace independent
