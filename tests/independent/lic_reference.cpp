#include "lic_reference.h"

#include <algorithm>
#include <cmath>

namespace independent {
namespace {

constexpr double kPi = 3.14159265358979323846;

// d guide / d(pixel) along (sx, sy) over same-surface neighbours: central, one-sided, or 0.
double difference(const std::vector<double>& guide, const GBufferImages& g, int x, int y, int sx, int sy, double depth) {
  const int w = g.normal.width;
  const bool a = g.same_surface(x + sx, y + sy, depth), b = g.same_surface(x - sx, y - sy, depth);
  const double c = guide[static_cast<size_t>(y) * w + x];
  if (a && b) return 0.5 * (guide[static_cast<size_t>(y + sy) * w + x + sx] - guide[static_cast<size_t>(y - sy) * w + x - sx]);
  if (a) return guide[static_cast<size_t>(y + sy) * w + x + sx] - c;
  if (b) return c - guide[static_cast<size_t>(y - sy) * w + x - sx];
  return 0;
}

}  // namespace

double lic_at(const LicDef& lic, const std::vector<double>& noise, const std::vector<double>& guide,
              const GBufferImages& g, int x, int y) {
  const int w = g.normal.width, h = g.normal.height;
  const double depth = g.depth.at(x, y)[0];
  const double centre = noise[static_cast<size_t>(y) * w + x];
  // The direction in pixels, x right and y down the image.
  double dx, dy;
  if (lic.tangent) {
    dx = g.tangent.at(x, y)[0];
    dy = -g.tangent.at(x, y)[1];  // view +y is up
  } else {
    dx = difference(guide, g, x, y, 1, 0, depth);
    dy = difference(guide, g, x, y, 0, 1, depth);
  }
  if (lic.rotate90) {
    const double r = dx;
    dx = -dy;
    dy = r;
  }
  const double length = std::hypot(dx, dy);
  // No direction (flat guide, no tangent): the noise as it is.
  if (!std::isfinite(length) || length < 1e-4) return centre;
  dx /= length;
  dy /= length;
  const double half_length = lic.length * h / 1080.0;
  const int steps = std::clamp(lic.steps, 1, 64);
  double sum_w = 1, sum_wn = centre;  // the centre, weight 1
  for (int side : {1, -1}) {
    double carried = 1;
    for (int k = 1; k <= steps; ++k) {
      const double t = side * k * half_length / steps;
      const double qx = x + dx * t, qy = y + dy * t;
      if (!(qx > -1 && qx < w && qy > -1 && qy < h)) break;
      const int x0 = static_cast<int>(std::floor(qx)), y0 = static_cast<int>(std::floor(qy));
      const double ax = qx - x0, ay = qy - y0;
      double value = 0, on_surface = 0;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          if (!g.same_surface(x0 + i, y0 + j, depth)) continue;
          const double b = (i ? ax : 1 - ax) * (j ? ay : 1 - ay);
          value += b * noise[static_cast<size_t>(y0 + j) * w + x0 + i];
          on_surface += b;
        }
      const double hann = 0.5 * (1 + std::cos(kPi * k / steps));
      sum_w += hann * carried * on_surface;
      sum_wn += hann * carried * value;
      carried *= on_surface;
      if (!(carried > 0)) break;
    }
  }
  return sum_wn / sum_w;
}

}  // namespace independent
