#include "shadow_twin.h"

#include <algorithm>
#include <cmath>

#include "stylc/shadow.h"

namespace stylrun {
namespace {

// Float rounding of the GPU's matrix product and slope, in map units (texels of uv, and 1 - z):
// a few ulps of values of order 1, with room to spare.
constexpr double kEps = 1e-5;
// docs/style-format.md, "Cast shadows": n . l at most this faces away; tan(angle(n, l)) capped.
constexpr double kTerminator = 1e-4, kMaxSlope = 64;

// The lit fraction of the taps around texel (tx, ty) against height h.
double lit_fraction(const ShadowMapImage& map, int tx, int ty, int radius, double h) {
  int lit = 0;
  for (int j = -radius; j <= radius; ++j)
    for (int i = -radius; i <= radius; ++i) {
      const int x = std::clamp(tx + i, 0, map.size - 1), y = std::clamp(ty + j, 0, map.size - 1);
      lit += map.height[static_cast<size_t>(y) * map.size + x] <= h ? 1 : 0;
    }
  return static_cast<double>(lit) / ((2 * radius + 1) * (2 * radius + 1));
}

}  // namespace

ShadowValue shadow_value(const ShadowMapImage& map, const std::array<float, 16>& m, const float* p,
                         const std::array<double, 3>& n, const std::array<double, 3>& l, const stylc::Quality& quality) {
  const double c = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
  ShadowValue out;
  if (!(c > kTerminator)) {
    // Within float rounding of the threshold the GPU may still count the taps.
    if (c > kTerminator - kEps) out.hi = 1;
    return out;
  }
  double q[3];
  for (int r = 0; r < 3; ++r) q[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
  const int radius = stylc::shadow_filter_radius(quality.shadow_filter);
  const double res = map.size;
  const double slope = std::min(std::sqrt(std::max(1 - c * c, 0.0)) / c, kMaxSlope);
  const double h = 1 - q[2] + (quality.shadow_bias + std::sqrt(2.0) * (radius + 1) * slope) / res;
  const double u = (q[0] * 0.5 + 0.5) * res, v = (q[1] * 0.5 + 0.5) * res;
  auto texel = [&](double t) { return std::clamp(static_cast<int>(std::floor(t)), 0, map.size - 1); };
  out.value = lit_fraction(map, texel(u), texel(v), radius, h);
  out.lo = out.hi = out.value;
  for (double du : {-kEps * res, kEps * res})
    for (double dv : {-kEps * res, kEps * res})
      for (double dh : {-kEps, kEps}) {
        const double f = lit_fraction(map, texel(u + du), texel(v + dv), radius, h + dh);
        out.lo = std::min(out.lo, f);
        out.hi = std::max(out.hi, f);
      }
  if (c < kTerminator + kEps) out.lo = 0;
  return out;
}

}  // namespace stylrun
