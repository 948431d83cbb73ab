#include "distance_hard_gbuffers.h"

#include <cmath>
#include <functional>
#include <limits>

namespace stylrun {
namespace {

// covered(x, y) > 0: the depth there (NaN and infinities included); a normal leaning outward.
GBufferImages make(int w, int h, const std::function<float(int, int)>& covered_depth) {
  GBufferImages g;
  g.width = w;
  g.height = h;
  g.normal.assign(static_cast<size_t>(w) * h * 4, 0.0f);
  g.depth.assign(static_cast<size_t>(w) * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = covered_depth(x, y);
      if (d == 0) continue;
      const size_t p = g.pixel(x, y);
      const float nx = (x - w / 2.0f) / w, ny = (h / 2.0f - y) / h;
      g.normal[p * 4] = nx;
      g.normal[p * 4 + 1] = ny;
      g.normal[p * 4 + 2] = std::sqrt(1 - nx * nx - ny * ny);
      g.normal[p * 4 + 3] = 1;
      g.depth[p] = d;
    }
  return g;
}

bool in_disc(int x, int y, float cx, float cy, float r) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; }

}  // namespace

std::vector<NamedGBuffer> distance_hard_gbuffers() {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  return {
      {"no object", make(23, 17, [](int, int) { return 0.0f; })},
      {"object filling the frame", make(23, 17, [](int x, int y) { return 2.0f + 0.01f * x + 0.005f * y; })},
      {"one-pixel object", make(23, 17, [](int x, int y) { return x == 11 && y == 8 ? 3.0f : 0.0f; })},
      {"one pixel, one line", make(1, 1, [](int, int) { return 3.0f; })},
      // A disc cut by the left border and a band along the bottom rows: contours meet the border.
      {"contours on the border", make(23, 17, [](int x, int y) { return in_disc(x, y, 0, 7, 6.5f) || y >= 14 ? 2.0f : 0.0f; })},
      {"non-finite depths", make(21, 15, [&](int x, int y) {
         if (!in_disc(x, y, 10, 7, 6)) return 0.0f;
         switch ((x + 2 * y) % 5) {
           case 0: return nan;
           case 1: return inf;
           case 2: return -inf;
           default: return 2.0f;
         }
       })},
      // Two discs side by side, the right one behind: an occluding contour where they touch.
      {"two objects touching", make(25, 13, [](int x, int y) {
         if (in_disc(x, y, 7, 6, 5.5f) && x <= 12) return 2.0f;
         return in_disc(x, y, 17, 6, 5.5f) ? 5.0f : 0.0f;
       })},
      {"one row", make(9, 1, [](int x, int) { return x >= 3 ? 2.0f : 0.0f; })},
  };
}

const char* const kDistanceStyle = R"yaml(stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
params: { contour_width: 120 }
quality: { distance_max: 1080 }
maps:
  fade: { stops: [[0, 1], [1, 0]] }
  warm: { stops: [[0, "#ff800000"], [1, "#ffe0a0ff"]] }
  ink: { stops: [[0, "#000000ff"], [0.5, "#00000000"], [1, "#00000000"]] }
layers:
  - { name: glow, behavior: "map(outside, fade) * diffuse(key)", color_map: warm, extend: 256 }
  - { name: rim, behavior: "invert(outside)", blend: screen, opacity: 0.5, extend: 100 }
  - { name: form, behavior: sculpt, blend: multiply }
  - { name: ink, behavior: contour, color_map: ink }
)yaml";

std::string distance_style_half() {
  std::string s = kDistanceStyle;
  const std::string full = "quality: { distance_max: 1080 }";
  return s.replace(s.find(full), full.size(), "quality: { distance_max: 1080, distance_resolution: half }");
}

}  // namespace stylrun
