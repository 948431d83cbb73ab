#include <cmath>

#include "stylc/shadow.h"

namespace stylc {

ShadowMatrix shadow_matrix(const std::array<double, 3>& l, const std::array<double, 3>& c, double r) {
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  // Within 0.1 degree of the vertical, up x l would lose its digits.
  const std::array<double, 3> up = std::abs(l[1]) > std::cos(0.1 * 3.14159265358979323846 / 180.0)
                                       ? std::array<double, 3>{0, 0, 1}
                                       : std::array<double, 3>{0, 1, 0};
  std::array<double, 3> x = cross(up, l);
  const double len = std::sqrt(dot(x, x));
  for (double& v : x) v /= len;
  // Down the map, as Vulkan's rows go down: seen from the light, a counter-clockwise (front) face
  // stays counter-clockwise in the map, and the pass culls its back faces.
  const std::array<double, 3> y = cross(x, l);
  ShadowMatrix m{};
  for (int k = 0; k < 3; ++k) {
    m[k * 4 + 0] = x[k] / r;
    m[k * 4 + 1] = y[k] / r;
    m[k * 4 + 2] = -l[k] / (2 * r);
  }
  m[12] = -dot(x, c) / r;
  m[13] = -dot(y, c) / r;
  m[14] = dot(l, c) / (2 * r) + 0.5;
  m[15] = 1;
  return m;
}

int shadow_filter_radius(Quality::ShadowFilter filter) {
  switch (filter) {
    case Quality::ShadowFilter::None: return 0;
    case Quality::ShadowFilter::Pcf3: return 1;
    case Quality::ShadowFilter::Pcf5: return 2;
  }
  return 1;
}

}  // namespace stylc
