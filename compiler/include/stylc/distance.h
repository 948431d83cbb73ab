#pragma once
// The distance passes (docs/style-format.md, "Distance to contours"): contour seeds, a jump
// flood, the centre-line seeds and their flood. This is the CPU twin of templates/distance_*.glsl
// and templates/lib/contour.glsl, the same algorithm step for step (float32 where the shader
// compares depths, exact integers for squared distances), so the two agree exactly but for
// float rounding at the depth-jump threshold. The compiler plans its passes from distance_steps();
// the runtime's reference computes the images with the rest.
#include <cstdint>
#include <vector>

#include "stylc/style.h"

namespace stylc {

constexpr float kContourDepthJump = 0.05f;  // relative depth jump that makes an occluding contour
constexpr int kDistanceMaxLines = 4320;     // the floods reach quality.distance_max up to this height
constexpr double kSculptReach = 540;        // quality.distance_max's default with sculpt
constexpr float kCentreCos = -0.173648178f;  // cos(100 degrees): the centre-line test's angle

// The G-buffer the seed passes read: width * height, row-major, row 0 at the top.
struct DistanceGBuffer {
  int width = 0, height = 0;
  const float* coverage = nullptr;  // > 0.5 = covered (normal.a)
  const float* depth = nullptr;     // positive linear view depth
};

// A flood image: per texel the full-resolution coordinates of a seed pixel, or none. At half
// resolution (quality.distance_resolution: half) it is ((width + 1) / 2) x ((height + 1) / 2) and
// a texel keeps two seeds, the nearest and the second nearest to its centre: a 2x2 block often
// holds two contour pixels, and a texel that kept one lost the other for every pixel around it.
struct FloodImage {
  int width = 0, height = 0;
  int stride = 1;                 // 1 full resolution, 2 half
  std::vector<int32_t> x, y;      // -1: no seed
  std::vector<int32_t> x2, y2;    // half resolution only: the second seed, -1: none
  bool has(int tx, int ty) const { return x[static_cast<size_t>(ty) * width + tx] >= 0; }
};

// A flood image as the passes write it (RGBA32F, `channels` floats a texel, rows as `rgba`
// holds them): at full resolution (x, y, 1, 0) per seed texel and 0 elsewhere; at half
// resolution (x + 1, y + 1, x2 + 1, y2 + 1), 0 for a slot without a seed, so that a texel the
// pass did not draw (cleared to 0) holds none either way.
FloodImage flood_from_texels(const float* rgba, int width, int height, int channels, int stride);

// What the module's distance passes do, from the module (passes/distance_passes.h fills it).
struct DistanceSettings {
  double reach = 0;        // quality.distance_max, resolved: pixels at 1080 lines
  std::vector<int> steps;  // the jump passes' steps, in order (distance_steps)
  int stride = 1;          // 2 at half resolution
};

// The style's reach (pixels at 1080 lines): quality.distance_max if set, else the widest of
// `widths`, or kSculptReach with sculpt.
double distance_reach(const Quality& q, double widest, bool sculpt);
// The steps: 2^(N-1) .. 1 with N the smallest count whose reach 2^N - 1 covers `reach` at
// kDistanceMaxLines, and with quality.distance_passes one more 1 after (jfa+1) or before (1+jfa).
std::vector<int> distance_steps(const Quality& q, double reach);
// Whether a pass of `step` runs at flood height `flood_height` (else it copies its input): the
// passes after it reach far enough, `step > 1 + reach * flood_height / 1080` (float32, as the
// shader).
bool distance_step_runs(int step, double reach, int flood_height);

// The contour pixels of `g` as seeds (templates/distance_seed.glsl).
bool is_contour_pixel(const DistanceGBuffer& g, int x, int y);
FloodImage contour_seeds(const DistanceGBuffer& g, int stride);
// One jump pass (templates/distance_jump.glsl; at half resolution distance_jump_half.glsl, which
// keeps the two nearest distinct seeds to each texel's centre), and every pass of `s`.
FloodImage jump_pass(const FloodImage& in, int step, double reach);
FloodImage jump_flood(FloodImage seeds, const DistanceSettings& s);
// The centre-line pixels as seeds, from the contour flood (templates/distance_centre.glsl).
bool is_centre_pixel(const DistanceGBuffer& g, const FloodImage& contour, int x, int y);
FloodImage centre_seeds(const DistanceGBuffer& g, const FloodImage& contour, int stride);

// The seed a flood gives pixel (x, y): its texel at full resolution; at half resolution the
// nearest to it of the two seeds of each of the 3x3 texels around (x, y) / 2 (the first strictly
// nearest, rows going down, a texel's nearest before its second). False where there is none.
bool flood_seed(const FloodImage& f, int x, int y, int& sx, int& sy);
// Pixel (x, y)'s distance, in pixels at 1080 lines of an image `height` tall, to its flood seed,
// or kFar when there is none or it is beyond `reach`.
constexpr float kFar = 1e30f;
float seed_distance(const FloodImage& f, int x, int y, int height, double reach);
// The values the style pass computes from the distances (templates/lib/contour.glsl).
float contour_value(float contour_distance, float width);
float outside_value(float outside_distance, float extend);
float sculpt_value(float contour_distance, float centre_distance, float reach);

}  // namespace stylc
