// The distance passes on the CPU (stylc/distance.h): each function is the shader of the same
// name in templates/, operation for operation.
#include <algorithm>
#include <cmath>

#include "stylc/distance.h"

namespace stylc {

double distance_reach(const Quality& q, double widest, bool sculpt) {
  if (q.distance_max > 0) return q.distance_max;
  return sculpt ? std::max(widest, kSculptReach) : widest;
}

std::vector<int> distance_steps(const Quality& q, double reach) {
  const double px = std::ceil(reach * kDistanceMaxLines / 1080.0);
  int n = 1;
  while ((1 << n) - 1 < px) ++n;
  std::vector<int> steps;
  if (q.distance_passes == Quality::DistancePasses::OnePlusJfa) steps.push_back(1);
  for (int k = n - 1; k >= 0; --k) steps.push_back(1 << k);
  if (q.distance_passes == Quality::DistancePasses::JfaPlus1) steps.push_back(1);
  return steps;
}

bool distance_step_runs(int step, double reach, int flood_height) {
  return !(static_cast<float>(step) > 1.0f + static_cast<float>(reach) * static_cast<float>(flood_height) / 1080.0f);
}

namespace {

bool inside(int x, int y, int w, int h) { return x >= 0 && y >= 0 && x < w && y < h; }
size_t at(int x, int y, int w) { return static_cast<size_t>(y) * w + x; }
bool covered(const DistanceGBuffer& g, int x, int y) { return g.coverage[at(x, y, g.width)] > 0.5f; }

// A depth jump between two covered pixels, the curvature stencil's 5 % from the nearer side (so
// both sides agree); a depth that is not finite makes none.
bool depth_jump(float dp, float dq) {
  if (!std::isfinite(dp) || !std::isfinite(dq)) return false;
  return std::fabs(dq - dp) > kContourDepthJump * std::min(dp, dq);
}

constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

FloodImage empty_flood(int width, int height, int stride) {
  FloodImage f;
  f.stride = stride;
  f.width = (width + stride - 1) / stride;
  f.height = (height + stride - 1) / stride;
  f.x.assign(static_cast<size_t>(f.width) * f.height, -1);
  f.y = f.x;
  return f;
}

// Texel t of a half-resolution seed image holds the first of its pixels that passes `test`, in
// the order (0, 0), (1, 0), (0, 1), (1, 1).
template <class Test>
FloodImage seeds(const DistanceGBuffer& g, int stride, Test test) {
  FloodImage f = empty_flood(g.width, g.height, stride);
  for (int ty = 0; ty < f.height; ++ty)
    for (int tx = 0; tx < f.width; ++tx)
      for (int k = 0; k < stride * stride; ++k) {
        const int x = tx * stride + k % stride, y = ty * stride + k / stride;
        if (!inside(x, y, g.width, g.height) || !test(x, y)) continue;
        f.x[at(tx, ty, f.width)] = x;
        f.y[at(tx, ty, f.width)] = y;
        break;
      }
  return f;
}

int64_t squared(int64_t dx, int64_t dy) { return dx * dx + dy * dy; }

}  // namespace

bool is_contour_pixel(const DistanceGBuffer& g, int x, int y) {
  if (!covered(g, x, y)) return false;
  const float d = g.depth[at(x, y, g.width)];
  for (const auto& o : kNeighbours) {
    const int qx = x + o[0], qy = y + o[1];
    if (!inside(qx, qy, g.width, g.height)) continue;
    if (!covered(g, qx, qy) || depth_jump(d, g.depth[at(qx, qy, g.width)])) return true;
  }
  return false;
}

FloodImage contour_seeds(const DistanceGBuffer& g, int stride) {
  return seeds(g, stride, [&](int x, int y) { return is_contour_pixel(g, x, y); });
}

FloodImage jump_pass(const FloodImage& in, int step, double reach) {
  if (!distance_step_runs(step, reach, in.height)) return in;
  FloodImage out = in;
  for (int ty = 0; ty < in.height; ++ty)
    for (int tx = 0; tx < in.width; ++tx) {
      // Distances from the texel's first pixel, in full-resolution pixels.
      const int px = tx * in.stride, py = ty * in.stride;
      size_t best = at(tx, ty, in.width);
      int64_t best_d2 = in.x[best] >= 0 ? squared(in.x[best] - px, in.y[best] - py) : INT64_MAX;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int qx = tx + dx * step, qy = ty + dy * step;
          if (!inside(qx, qy, in.width, in.height)) continue;
          const size_t q = at(qx, qy, in.width);
          if (in.x[q] < 0) continue;
          const int64_t d2 = squared(in.x[q] - px, in.y[q] - py);
          if (d2 < best_d2) {
            best_d2 = d2;
            best = q;
          }
        }
      out.x[at(tx, ty, in.width)] = in.x[best];
      out.y[at(tx, ty, in.width)] = in.y[best];
    }
  return out;
}

FloodImage jump_flood(FloodImage seeds, const DistanceSettings& s) {
  for (int step : s.steps) seeds = jump_pass(seeds, step, s.reach);
  return seeds;
}

bool flood_seed(const FloodImage& f, int x, int y, int& sx, int& sy) {
  sx = sy = -1;
  if (f.stride == 1) {
    const size_t t = at(x, y, f.width);
    sx = f.x[t];
    sy = f.y[t];
    return sx >= 0;
  }
  int64_t best = INT64_MAX;
  const int tx = x / 2, ty = y / 2;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = tx + dx, qy = ty + dy;
      if (!inside(qx, qy, f.width, f.height)) continue;
      const size_t q = at(qx, qy, f.width);
      if (f.x[q] < 0) continue;
      const int64_t d2 = squared(f.x[q] - x, f.y[q] - y);
      if (d2 < best) {
        best = d2;
        sx = f.x[q];
        sy = f.y[q];
      }
    }
  return sx >= 0;
}

bool is_centre_pixel(const DistanceGBuffer& g, const FloodImage& contour, int x, int y) {
  if (!covered(g, x, y)) return false;
  int cpx, cpy;
  if (!flood_seed(contour, x, y, cpx, cpy)) return false;
  const int ax = cpx - x, ay = cpy - y;
  const float a2 = static_cast<float>(ax * ax + ay * ay);
  if (!(a2 > 0.0f)) return false;
  const float d = g.depth[at(x, y, g.width)];
  for (const auto& o : kNeighbours) {
    const int qx = x + o[0], qy = y + o[1];
    if (!inside(qx, qy, g.width, g.height) || !covered(g, qx, qy) || depth_jump(d, g.depth[at(qx, qy, g.width)])) continue;
    int cqx, cqy;
    if (!flood_seed(contour, qx, qy, cqx, cqy)) continue;
    const int bx = cqx - qx, by = cqy - qy;
    const float b2 = static_cast<float>(bx * bx + by * by);
    if (b2 > 0.0f && static_cast<float>(ax * bx + ay * by) < kCentreCos * std::sqrt(a2 * b2)) return true;
  }
  return false;
}

FloodImage centre_seeds(const DistanceGBuffer& g, const FloodImage& contour, int stride) {
  return seeds(g, stride, [&](int x, int y) { return is_centre_pixel(g, contour, x, y); });
}

float seed_distance(const FloodImage& f, int x, int y, int height, double reach) {
  int sx, sy;
  if (!flood_seed(f, x, y, sx, sy)) return kFar;
  const float dx = static_cast<float>(sx - x), dy = static_cast<float>(sy - y);
  const float d = std::sqrt(dx * dx + dy * dy) * 1080.0f / static_cast<float>(height);
  return d <= static_cast<float>(reach) ? d : kFar;
}

float contour_value(float contour_distance, float width) { return std::min(contour_distance / width, 1.0f); }

float outside_value(float outside_distance, float extend) { return std::min(outside_distance / extend, 1.0f); }

float sculpt_value(float contour_distance, float centre_distance, float reach) {
  if (!(contour_distance > 0.0f)) return 0.0f;
  const float dc = std::min(contour_distance, reach), dm = std::min(centre_distance, reach);
  return dc / (dc + dm);
}

}  // namespace stylc
