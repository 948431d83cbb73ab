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
  if (stride == 2) f.x2 = f.y2 = f.x;
  return f;
}

// Texel t of a half-resolution seed image holds the first and the last of its pixels that pass
// `test`, in the order (0, 0), (1, 0), (0, 1), (1, 1) (the last only when it is another pixel).
template <class Test>
FloodImage seeds(const DistanceGBuffer& g, int stride, Test test) {
  FloodImage f = empty_flood(g.width, g.height, stride);
  const int n = stride * stride;
  for (int ty = 0; ty < f.height; ++ty)
    for (int tx = 0; tx < f.width; ++tx) {
      const size_t t = at(tx, ty, f.width);
      auto passes = [&](int k) {
        const int x = tx * stride + k % stride, y = ty * stride + k / stride;
        return inside(x, y, g.width, g.height) && test(x, y);
      };
      int first = 0;
      while (first < n && !passes(first)) ++first;
      if (first == n) continue;
      f.x[t] = tx * stride + first % stride;
      f.y[t] = ty * stride + first / stride;
      if (stride == 1) continue;
      int last = n - 1;
      while (last > first && !passes(last)) --last;
      if (last == first) continue;
      f.x2[t] = tx * stride + last % stride;
      f.y2[t] = ty * stride + last / stride;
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

namespace {

// The two nearest distinct seeds to a point, offered one at a time (first strictly nearer wins).
// A seed already held is as far as the one it equals, so only one nearer than the second and not
// nearer than the first can be the first again.
struct TwoNearest {
  int32_t x = -1, y = -1, x2 = -1, y2 = -1;
  int64_t d = INT64_MAX, d2 = INT64_MAX;
  void offer(int32_t sx, int32_t sy, int64_t dist) {
    if (sx < 0 || dist >= d2) return;
    if (dist < d) {
      x2 = x, y2 = y, d2 = d;
      x = sx, y = sy, d = dist;
    } else if (sx != x || sy != y) {
      x2 = sx, y2 = sy, d2 = dist;
    }
  }
};

// A half-resolution pass: distances from texel t's centre, 2t + 0.5 in full-resolution pixels,
// doubled to stay in integers.
FloodImage jump_pass_half(const FloodImage& in, int step) {
  FloodImage out = in;
  for (int ty = 0; ty < in.height; ++ty)
    for (int tx = 0; tx < in.width; ++tx) {
      const int cx = 4 * tx + 1, cy = 4 * ty + 1;
      TwoNearest best;
      auto offer_texel = [&](size_t q) {
        if (in.x[q] >= 0) best.offer(in.x[q], in.y[q], squared(2 * in.x[q] - cx, 2 * in.y[q] - cy));
        if (in.x2[q] >= 0) best.offer(in.x2[q], in.y2[q], squared(2 * in.x2[q] - cx, 2 * in.y2[q] - cy));
      };
      offer_texel(at(tx, ty, in.width));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int qx = tx + dx * step, qy = ty + dy * step;
          if (inside(qx, qy, in.width, in.height)) offer_texel(at(qx, qy, in.width));
        }
      const size_t t = at(tx, ty, in.width);
      out.x[t] = best.x, out.y[t] = best.y, out.x2[t] = best.x2, out.y2[t] = best.y2;
    }
  return out;
}

}  // namespace

FloodImage jump_pass(const FloodImage& in, int step, double reach) {
  if (!distance_step_runs(step, reach, in.height)) return in;
  if (in.stride == 2) return jump_pass_half(in, step);
  FloodImage out = in;
  for (int ty = 0; ty < in.height; ++ty)
    for (int tx = 0; tx < in.width; ++tx) {
      size_t best = at(tx, ty, in.width);
      int64_t best_d2 = in.x[best] >= 0 ? squared(in.x[best] - tx, in.y[best] - ty) : INT64_MAX;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int qx = tx + dx * step, qy = ty + dy * step;
          if (!inside(qx, qy, in.width, in.height)) continue;
          const size_t q = at(qx, qy, in.width);
          if (in.x[q] < 0) continue;
          const int64_t d2 = squared(in.x[q] - tx, in.y[q] - ty);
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
  auto offer = [&](int32_t cx, int32_t cy) {
    if (cx < 0) return;
    const int64_t d2 = squared(cx - x, cy - y);
    if (d2 < best) {
      best = d2;
      sx = cx;
      sy = cy;
    }
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = tx + dx, qy = ty + dy;
      if (!inside(qx, qy, f.width, f.height)) continue;
      const size_t q = at(qx, qy, f.width);
      offer(f.x[q], f.y[q]);
      offer(f.x2[q], f.y2[q]);
    }
  return sx >= 0;
}

FloodImage flood_from_texels(const float* rgba, int width, int height, int channels, int stride) {
  FloodImage f;
  f.width = width;
  f.height = height;
  f.stride = stride;
  f.x.assign(static_cast<size_t>(width) * height, -1);
  f.y = f.x;
  if (stride == 2) f.x2 = f.y2 = f.x;
  for (size_t i = 0; i < f.x.size(); ++i) {
    const float* t = rgba + i * static_cast<size_t>(channels);
    if (stride == 1) {
      if (!(t[2] > 0.5f)) continue;
      f.x[i] = static_cast<int32_t>(t[0]);
      f.y[i] = static_cast<int32_t>(t[1]);
      continue;
    }
    if (t[0] >= 1.0f) f.x[i] = static_cast<int32_t>(t[0]) - 1, f.y[i] = static_cast<int32_t>(t[1]) - 1;
    if (t[2] >= 1.0f) f.x2[i] = static_cast<int32_t>(t[2]) - 1, f.y2[i] = static_cast<int32_t>(t[3]) - 1;
  }
  return f;
}

bool is_centre_pixel(const DistanceGBuffer& g, const FloodImage& contour, int x, int y) {
  // A contour pixel's nearest is itself, which a half-resolution flood may not hold.
  const bool half = contour.stride == 2;
  if (!covered(g, x, y) || (half && is_contour_pixel(g, x, y))) return false;
  int cpx, cpy;
  if (!flood_seed(contour, x, y, cpx, cpy)) return false;
  const int ax = cpx - x, ay = cpy - y;
  const float a2 = static_cast<float>(ax * ax + ay * ay);
  if (!(a2 > 0.0f)) return false;
  const float d = g.depth[at(x, y, g.width)];
  for (const auto& o : kNeighbours) {
    const int qx = x + o[0], qy = y + o[1];
    if (!inside(qx, qy, g.width, g.height) || !covered(g, qx, qy) || depth_jump(d, g.depth[at(qx, qy, g.width)])) continue;
    if (half && is_contour_pixel(g, qx, qy)) continue;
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
