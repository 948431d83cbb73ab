#include "hard_gbuffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stylrun {

GBufferImages hard_gbuffer() {
  constexpr int kW = 16, kH = 16;
  GBufferImages g;
  g.width = kW;
  g.height = kH;
  const size_t n = static_cast<size_t>(kW) * kH;
  g.normal.assign(n * 4, 0);
  g.depth.assign(n, 0);
  g.back_depth.assign(n, 0);
  g.position.assign(n * 4, 0);
  g.tangent.assign(n * 4, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const size_t p = static_cast<size_t>(y) * kW + x;
      // A smooth bump as the base field, so curvature has something to measure.
      float nx = (x - 7.5f) / 10, ny = (7.5f - y) / 10, nz = std::sqrt(std::max(0.0f, 1 - nx * nx - ny * ny));
      switch ((x + 3 * y) % 9) {
        case 0: nx *= 1.0001f, ny *= 1.0001f, nz *= 1.0001f; break;  // a few ulps beyond unit length
        case 1: nx = ny = nz = 0; break;                              // zero length
        case 2: nx = ny = nz = nan; break;                            // NaN (a degenerate triangle)
        case 3: nx = 0, ny = 0, nz = -1; break;                       // facing away from the eye
        case 4: nx = 1, ny = 0, nz = 0; break;                        // exactly grazing
        default: break;
      }
      const float covered = (x == 0 && y == 0) ? 0.0f : 1.0f;  // one background pixel
      g.normal[p * 4] = nx, g.normal[p * 4 + 1] = ny, g.normal[p * 4 + 2] = nz;
      g.normal[p * 4 + 3] = covered;
      // Two depth planes: a discontinuity down the middle; back faces only on the left half.
      g.depth[p] = x < kW / 2 ? 2.0f : 5.0f;
      g.back_depth[p] = x < kW / 2 ? 2.5f : 0.0f;
      const bool nan_position = x == 3 && y == 5;
      g.position[p * 4] = nan_position ? nan : 0.1f * x;
      g.position[p * 4 + 1] = nan_position ? nan : -0.1f * y;
      g.position[p * 4 + 2] = nan_position ? nan : 0.25f;
      g.position[p * 4 + 3] = covered;
      // Tangents along the rows, zero on row 9 and NaN at one pixel of it.
      const float t = y == 9 ? (x == 6 ? nan : 0.0f) : 1.0f;
      g.tangent[p * 4] = t;
      g.tangent[p * 4 + 3] = covered;
    }
  }
  return g;
}

const char* const kEveryNodeStyle = R"yaml(stylc: 1
lights:
  behind: { direction: [0, 0, -1] }
  graze: { direction: [1, 0, 0] }
params: { curvature_scale: 1000000, thickness_range: 0.25 }
maps:
  ramp: { stops: [[0, 0.1], [0, 0.3], [1, 0.7], [1, 0.95]] }
  steps: { stops: [[0, 0], [0.5, 1]], interpolation: constant, resolution: 5 }
  paint: { stops: [[0, "#ff000000"], [0.5, "#00ff0080"], [1, "#0000ffff"]] }
noise:
  grain: { type: gradient, frequency: 4, octaves: 3, seed: 5 }
  cells: { type: cellular, frequency: 6, seed: 9 }
  streaks: { type: gradient, frequency: 12, lic: { field: gradient, length: 256, steps: 16 } }
  combed: { type: gradient, frequency: 12, lic: { field: tangent, length: 256, steps: 16 } }
layers:
  - { behavior: "map(diffuse(graze), ramp)", color_map: paint }
  - { behavior: "specular(behind) * silhouette", blend: multiply, color_map: paint }
  - { behavior: "screen(curvature, thickness, 0)", blend: screen }
  - { behavior: "invert(map(offset(diffuse(behind), grain, 16), steps))", blend: overlay, opacity: 0.5 }
  - { behavior: "multiply(offset(1, cells, 3), 1)", blend: add, color_map: paint }
  - { behavior: "texture(diffuse(graze), streaks)", blend: overlay, color_map: paint }
  - { behavior: "texture(silhouette, combed)", blend: screen, opacity: 0.7 }
)yaml";

}  // namespace stylrun
