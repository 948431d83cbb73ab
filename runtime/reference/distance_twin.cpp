// The distance passes' CPU twin (distance_twin.h). stylc/distance.h computes every pass over
// the whole image; the GPU draws them inside the renderer's scissor only, reading no seed
// outside it, and a jump flood through a smaller image can pick other seeds. So each flood runs
// here on the region cropped out of its seed image, which has the same effect: the kernel skips
// texels outside its image as the shader finds no seed in them.
#include "distance_twin.h"

#include <algorithm>
#include <limits>

namespace stylrun {
namespace {

// The region in flood texels (half resolution: the renderer's half_rect).
struct TexelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

TexelRect texels_of(const ScreenRect& r, int width, int height, int stride) {
  TexelRect t{0, 0, width, height};
  if (r.width >= 0) {
    t.x0 = std::clamp(r.x, 0, width);
    t.y0 = std::clamp(r.y, 0, height);
    t.x1 = std::clamp(r.x + r.width, t.x0, width);
    t.y1 = std::clamp(r.y + std::max(r.height, 0), t.y0, height);
  }
  if (stride == 2) t = {t.x0 / 2, t.y0 / 2, (t.x1 + 1) / 2, (t.y1 + 1) / 2};
  return t;
}

bool inside(const TexelRect& r, int tx, int ty) { return tx >= r.x0 && ty >= r.y0 && tx < r.x1 && ty < r.y1; }

// The pass drew nothing outside the region: its image holds no seed there.
void clear_outside(stylc::FloodImage& f, const TexelRect& r) {
  for (int ty = 0; ty < f.height; ++ty)
    for (int tx = 0; tx < f.width; ++tx)
      if (!inside(r, tx, ty)) {
        const size_t t = static_cast<size_t>(ty) * f.width + tx;
        f.x[t] = f.y[t] = -1;
        if (f.stride == 2) f.x2[t] = f.y2[t] = -1;
      }
}

// Every jump pass of `s` over the region of `seeds`. Whether a pass runs depends on the whole
// image's height (the shader's textureSize), so that is decided here and the cropped pass is
// told to run.
stylc::FloodImage flood_in(stylc::FloodImage seeds, const stylc::DistanceSettings& s, const TexelRect& r) {
  clear_outside(seeds, r);
  stylc::FloodImage crop;
  crop.stride = seeds.stride;
  crop.width = r.x1 - r.x0;
  crop.height = r.y1 - r.y0;
  crop.x.assign(static_cast<size_t>(crop.width) * crop.height, -1);
  crop.y = crop.x;
  const bool two = seeds.stride == 2;
  if (two) crop.x2 = crop.y2 = crop.x;
  // The region's origin is a whole texel, so the crop's texel centres stay where they were.
  const int ox = r.x0 * seeds.stride, oy = r.y0 * seeds.stride;
  auto full = [&](int tx, int ty) { return static_cast<size_t>(ty + r.y0) * seeds.width + tx + r.x0; };
  auto move = [](const std::vector<int32_t>& fx, const std::vector<int32_t>& fy, size_t from, std::vector<int32_t>& tx,
                 std::vector<int32_t>& ty, size_t to, int dx, int dy) {
    tx[to] = fx[from] < 0 ? -1 : fx[from] + dx;
    ty[to] = fx[from] < 0 ? -1 : fy[from] + dy;
  };
  for (int ty = 0; ty < crop.height; ++ty)
    for (int tx = 0; tx < crop.width; ++tx) {
      const size_t t = full(tx, ty), c = static_cast<size_t>(ty) * crop.width + tx;
      move(seeds.x, seeds.y, t, crop.x, crop.y, c, -ox, -oy);
      if (two) move(seeds.x2, seeds.y2, t, crop.x2, crop.y2, c, -ox, -oy);
    }
  constexpr double kAlwaysRuns = std::numeric_limits<double>::infinity();
  for (int step : s.steps)
    if (stylc::distance_step_runs(step, s.reach, seeds.height)) crop = stylc::jump_pass(crop, step, kAlwaysRuns);
  for (int ty = 0; ty < crop.height; ++ty)
    for (int tx = 0; tx < crop.width; ++tx) {
      const size_t t = full(tx, ty), c = static_cast<size_t>(ty) * crop.width + tx;
      move(crop.x, crop.y, c, seeds.x, seeds.y, t, ox, oy);
      if (two) move(crop.x2, crop.y2, c, seeds.x2, seeds.y2, t, ox, oy);
    }
  return seeds;
}

}  // namespace

bool in_region(const ScreenRect& r, int x, int y) {
  return r.width < 0 || (x >= r.x && y >= r.y && x < r.x + r.width && y < r.y + std::max(r.height, 0));
}

DistanceFloods compute_distance_floods(const stylc::CompileResult& c, const GBufferImages& g, const ScreenRect& region) {
  DistanceFloods out;
  const stylc::DistanceWork& work = c.module.passes.distance;
  out.contour = work.contour;
  out.centre = work.centre;
  out.widest_extend = c.module.widest_extend();
  out.reach = work.settings.reach;
  if (!work.contour) return out;
  const size_t pixels = static_cast<size_t>(g.width) * g.height;
  std::vector<float> coverage(pixels, 0.0f), depth = g.depth;
  for (size_t p = 0; p < pixels && !g.normal.empty(); ++p) coverage[p] = g.normal[p * 4 + 3];
  depth.resize(pixels, 0.0f);
  const stylc::DistanceGBuffer dg{g.width, g.height, coverage.data(), depth.data()};
  const stylc::DistanceSettings& s = work.settings;
  const TexelRect r = texels_of(region, g.width, g.height, s.stride);
  out.contour_flood = flood_in(stylc::contour_seeds(dg, s.stride), s, r);
  if (work.centre) out.centre_flood = flood_in(stylc::centre_seeds(dg, out.contour_flood, s.stride), s, r);
  return out;
}

DistanceSite distance_site(const DistanceFloods& f, const GBufferImages& g, int x, int y) {
  DistanceSite s;
  s.x = x;
  s.y = y;
  if (!f.contour) return s;
  s.contour_d = stylc::seed_distance(f.contour_flood, x, y, g.height, f.reach);
  if (f.centre) s.centre_d = stylc::seed_distance(f.centre_flood, x, y, g.height, f.reach);
  // templates/nodes.glsl's input_extend, in float as there.
  if (f.widest_extend > 0 && !g.covered(x, y) && s.contour_d <= static_cast<float>(f.widest_extend)) {
    int sx = x, sy = y;
    stylc::flood_seed(f.contour_flood, x, y, sx, sy);
    s.outside_d = s.contour_d;
    s.contour_d = 0;
    s.x = sx;
    s.y = sy;
  }
  return s;
}

}  // namespace stylrun
