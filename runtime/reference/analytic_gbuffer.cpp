#include "analytic_gbuffer.h"

#include <cmath>

namespace stylrun {

GBufferImages sphere_gbuffer(const AnalyticCamera& cam, double radius, double distance) {
  GBufferImages g;
  g.width = cam.width;
  g.height = cam.height;
  const size_t n = static_cast<size_t>(g.width) * g.height;
  g.normal.assign(n * 4, 0);
  g.depth.assign(n, 0);
  g.position.assign(n * 4, 0);
  g.tangent.assign(n * 4, 0);
  g.back_depth.assign(n, 0);
  const double aspect = static_cast<double>(g.width) / g.height;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      // The ray through the pixel centre (row 0 at the top, view +Y up).
      const double ndc_x = (x + 0.5) / g.width * 2 - 1, ndc_y = 1 - (y + 0.5) / g.height * 2;
      double d[3] = {ndc_x * cam.tan_half_fov_y * aspect, ndc_y * cam.tan_half_fov_y, -1};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (double& c : d) c /= len;
      // |t d - c|^2 = r^2 with c = (0, 0, -distance).
      const double b = d[2] * -distance;  // d . c
      const double disc = b * b - (distance * distance - radius * radius);
      if (disc < 0) continue;
      const double t0 = b - std::sqrt(disc), t1 = b + std::sqrt(disc);
      const size_t p = static_cast<size_t>(y) * g.width + x;
      const double hit[3] = {t0 * d[0], t0 * d[1], t0 * d[2] + distance};  // relative to the centre
      for (int c = 0; c < 3; ++c) {
        g.normal[p * 4 + c] = static_cast<float>(hit[c] / radius);
        g.position[p * 4 + c] = static_cast<float>(hit[c]);
      }
      g.normal[p * 4 + 3] = 1;
      g.position[p * 4 + 3] = 1;
      g.depth[p] = static_cast<float>(-(t0 * d[2]));
      g.back_depth[p] = static_cast<float>(-(t1 * d[2]));
      // Tangent along the parallels (d/d azimuth about +Y), with a fallback at the poles.
      double t[3] = {hit[2], 0, -hit[0]};
      double tl = std::sqrt(t[0] * t[0] + t[2] * t[2]);
      if (tl < 1e-12) t[0] = 1, tl = 1;
      for (int c = 0; c < 3; ++c) g.tangent[p * 4 + c] = static_cast<float>(t[c] / tl);
      g.tangent[p * 4 + 3] = 1;
    }
  }
  // The sphere seen from any light through its shadow_matrix (fitted to this sphere, which the
  // default `object` uniform is at radius 1): a disc, 1 - z = (1 + sqrt(1 - x^2 - y^2)) / 2.
  for (int light = 0; light < kAnalyticShadowLights; ++light) {
    ShadowMapImage map{light, kAnalyticShadowSize, std::vector<float>(size_t{kAnalyticShadowSize} * kAnalyticShadowSize, 0)};
    for (int j = 0; j < map.size; ++j)
      for (int i = 0; i < map.size; ++i) {
        const double x = (i + 0.5) / map.size * 2 - 1, y = (j + 0.5) / map.size * 2 - 1, r2 = x * x + y * y;
        if (r2 < 1) map.height[static_cast<size_t>(j) * map.size + i] = static_cast<float>((1 + std::sqrt(1 - r2)) / 2);
      }
    g.shadows.push_back(std::move(map));
  }
  return g;
}

}  // namespace stylrun
