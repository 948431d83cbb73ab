#include "distance_reference.h"

#include <algorithm>
#include <cmath>

namespace independent {
namespace {

size_t at(int width, int x, int y) { return static_cast<size_t>(y) * width + x; }

double depth_at(const GBufferImages& g, int x, int y) { return g.depth.width ? g.depth.at(x, y)[0] : std::nan(""); }

// The depth jump of the contour rule, relative to the nearer depth; a non-finite depth makes none.
bool jump(double dp, double dq) {
  return std::isfinite(dp) && std::isfinite(dq) && std::abs(dq - dp) > 0.05 * std::min(dp, dq);
}

constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// Where two parabolas of the envelope meet, num / den with den > 0; den = 0 is minus infinity.
// Kept as a fraction so the envelope compares exactly at any image size, where the paper's
// floating-point intersections of nearby parabolas would round.
struct Boundary {
  int64_t num = 0, den = 0;
};

}  // namespace

std::vector<NearestSite> exact_nearest_sites(int width, int height, const std::vector<uint8_t>& seeds) {
  std::vector<NearestSite> out(static_cast<size_t>(std::max(width, 0)) * std::max(height, 0));
  if (width <= 0 || height <= 0) return out;
  // Along each column: the nearest seed's row (the one above on a tie), -1 where the column has none.
  std::vector<int> row_of(out.size(), -1);
  for (int x = 0; x < width; ++x) {
    int last = -1;
    for (int y = 0; y < height; ++y) row_of[at(width, x, y)] = last = seeds[at(width, x, y)] ? y : last;
    last = -1;
    for (int y = height - 1; y >= 0; --y) {
      if (seeds[at(width, x, y)]) last = y;
      int& s = row_of[at(width, x, y)];
      if (last >= 0 && (s < 0 || last - y < y - s)) s = last;
    }
  }
  // Along each row: the lower envelope of the parabolas (x - q)^2 + f(q), f(q) the squared
  // distance to column q's nearest seed; a column without a seed has no parabola.
  std::vector<int> v(width);
  std::vector<int64_t> f(width);
  std::vector<Boundary> z(width);
  for (int y = 0; y < height; ++y) {
    int k = -1;
    for (int q = 0; q < width; ++q) {
      const int s = row_of[at(width, q, y)];
      if (s < 0) continue;
      f[q] = static_cast<int64_t>(y - s) * (y - s);
      Boundary b;
      while (k >= 0) {
        const int r = v[k];
        b = {f[q] + static_cast<int64_t>(q) * q - f[r] - static_cast<int64_t>(r) * r, 2 * static_cast<int64_t>(q - r)};
        if (z[k].den == 0 || b.num * z[k].den > z[k].num * b.den) break;  // r is lowest somewhere: kept
        --k;
      }
      if (k < 0) b = {};
      v[++k] = q;
      z[k] = b;
    }
    const int count = k + 1;
    k = 0;
    for (int x = 0; count > 0 && x < width; ++x) {
      while (k + 1 < count && z[k + 1].num < static_cast<int64_t>(x) * z[k + 1].den) ++k;
      const int q = v[k];
      const int64_t squared = static_cast<int64_t>(x - q) * (x - q) + f[q];
      out[at(width, x, y)] = {q, row_of[at(width, q, y)], std::sqrt(static_cast<double>(squared))};
    }
  }
  return out;
}

std::vector<NearestSite> brute_force_nearest_sites(int width, int height, const std::vector<uint8_t>& seeds) {
  std::vector<NearestSite> out(static_cast<size_t>(std::max(width, 0)) * std::max(height, 0));
  std::vector<std::pair<int, int>> sites;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (seeds[at(width, x, y)]) sites.emplace_back(x, y);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int64_t best = -1;
      NearestSite& o = out[at(width, x, y)];
      for (auto [sx, sy] : sites) {
        const int64_t d = static_cast<int64_t>(x - sx) * (x - sx) + static_cast<int64_t>(y - sy) * (y - sy);
        if (best < 0 || d < best) best = d, o.x = sx, o.y = sy;
      }
      if (best >= 0) o.distance = std::sqrt(static_cast<double>(best));
    }
  return out;
}

std::vector<uint8_t> contour_pixels(const GBufferImages& g) {
  const int w = g.normal.width, h = g.normal.height;
  std::vector<uint8_t> contour(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!g.covered(x, y)) continue;
      const double dp = depth_at(g, x, y);
      for (const auto& [sx, sy] : kNeighbours) {
        const int qx = x + sx, qy = y + sy;
        if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;  // the border is not a contour
        if (!g.covered(qx, qy) || jump(dp, depth_at(g, qx, qy))) contour[at(w, x, y)] = 1;
      }
    }
  return contour;
}

std::vector<uint8_t> centre_line_pixels(const GBufferImages& g, const std::vector<NearestSite>& to_contour) {
  const int w = g.normal.width, h = g.normal.height;
  std::vector<uint8_t> centre(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const NearestSite& cp = to_contour[at(w, x, y)];
      if (!g.covered(x, y) || !cp.found()) continue;
      // a = c(p) - p and b = c(q) - q more than 100 degrees apart (docs/style-format.md).
      const double ax = cp.x - x, ay = cp.y - y;
      if (ax == 0 && ay == 0) continue;
      const double dp = depth_at(g, x, y);
      for (const auto& [sx, sy] : kNeighbours) {
        const int qx = x + sx, qy = y + sy;
        if (qx < 0 || qy < 0 || qx >= w || qy >= h || !g.covered(qx, qy) || jump(dp, depth_at(g, qx, qy))) continue;
        const NearestSite& cq = to_contour[at(w, qx, qy)];
        if (!cq.found()) continue;
        const double bx = cq.x - qx, by = cq.y - qy;
        if (bx == 0 && by == 0) continue;
        if (ax * bx + ay * by < std::cos(100 * std::acos(-1.0) / 180) * std::hypot(ax, ay) * std::hypot(bx, by))
          centre[at(w, x, y)] = 1;
      }
    }
  return centre;
}

double DistanceFrame::contour_distance(int x, int y, double reach) const {
  const NearestSite& s = c(x, y);
  const double d = s.found() ? at_1080_lines(s.distance, height) : std::numeric_limits<double>::infinity();
  return d <= reach ? d : std::numeric_limits<double>::infinity();
}

DistanceFrame distance_frame(const GBufferImages& g) {
  DistanceFrame f;
  f.width = g.normal.width;
  f.height = g.normal.height;
  f.covered.assign(static_cast<size_t>(f.width) * f.height, 0);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) f.covered[at(f.width, x, y)] = g.covered(x, y);
  f.contour = contour_pixels(g);
  f.to_contour = exact_nearest_sites(f.width, f.height, f.contour);
  f.centre_line = centre_line_pixels(g, f.to_contour);
  f.to_centre_line = exact_nearest_sites(f.width, f.height, f.centre_line);
  return f;
}

double at_1080_lines(double pixels, int height) { return pixels * 1080.0 / height; }

double contour_at(const DistanceFrame& f, int x, int y, double contour_width, double reach) {
  return std::min(f.contour_distance(x, y, reach) / contour_width, 1.0);
}

double outside_at(const DistanceFrame& f, int x, int y, double extend, double reach) {
  if (f.covered[at(f.width, x, y)]) return 0;
  const double d = f.contour_distance(x, y, reach);
  return d <= extend ? d / extend : 1;
}

bool within_extend(const DistanceFrame& f, int x, int y, double extend, double reach) {
  return f.contour_distance(x, y, reach) <= extend;
}

double sculpt_at(const DistanceFrame& f, int x, int y, double reach) {
  const double dc = std::min(f.contour_distance(x, y, reach), reach);
  if (dc == 0) return 0;
  const NearestSite& m = f.m(x, y);
  const double dm = m.found() ? std::min(at_1080_lines(m.distance, f.height), reach) : reach;
  return dc / (dc + dm);
}

}  // namespace independent
