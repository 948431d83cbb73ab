#pragma once
// Line integral convolution of the noise image (RR-9225 sec. 6.1; spec "Noise", key `lic`): the
// CPU reference of templates/lib/lic.glsl, the same algorithm operation for operation (float32,
// same order), so the two agree to a few ulps. docs/noise.md, "Line integral convolution",
// describes the algorithm, its approximations and its measured behaviour.
#include <vector>

#include "stylc/style.h"

namespace stylc {

struct LicParams {
  bool tangent_field = false;  // false: the guide's screen-space gradient; true: the tangent
  bool rotate90 = false;       // (dx, dy) -> (-dy, dx)
  float half_length = 8;       // L, in output pixels (already scaled to the resolution)
  int steps = 8;               // S samples each way, clamped to 1..64
  // 1: the direction at each pixel (quality.lic_field: full). 2: a half-resolution field
  // (quality.lic_field: half): pixel (x, y) takes the direction computed at the even pixel
  // (x - x % 2, y - y % 2), its guide differenced 2 pixels away.
  int field_stride = 1;
  // 1: the filter at every pixel. 2: quality.lic_resolution: half: at the even pixels only,
  // then every covered pixel takes lic_upsample of them.
  int output_stride = 1;
};

// Every image is width * height, row-major, row 0 at the top, addressed per texel (no filtering).
struct LicImages {
  int width = 0, height = 0;
  const float* noise = nullptr;     // n, 1 value per pixel
  const float* guide = nullptr;     // g, 1 value per pixel; gradient field only (may be null otherwise)
  const float* coverage = nullptr;  // 1 value per pixel, > 0.5 = covered (normal.a)
  const float* depth = nullptr;     // 1 value per pixel, positive linear view depth
  const float* tangent = nullptr;   // view-space tangent xyz, `tangent_stride` floats per pixel
  int tangent_stride = 4;
};

constexpr float kLicDepthJump = 0.05f;  // relative depth jump that ends a difference or a streamline
constexpr int kLicMaxSteps = 64;

// The unit screen direction at (x, y) (x right, y down the image), or false when there is no
// smearing there (gradient under 1e-4 per pixel, non-finite, or an uncovered pixel, or with
// field_stride 2 an uncovered field sample).
bool lic_direction(const LicImages& img, const LicParams& p, int x, int y, float& dx, float& dy);
// The Hann window 0.5 (1 + cos(pi u)) for u = t / L in [-1, 1], as the polynomial both sides
// evaluate (within 2e-7 of the exact window).
float lic_hann(float u);
// One pixel: n(x, y) exactly where there is no smearing (including uncovered pixels).
double lic_at(const LicImages& img, const LicParams& p, int x, int y);
// Every pixel, 0 where uncovered; with output_stride 2 the upsample of the even pixels' filter.
std::vector<float> lic_image(const LicImages& img, const LicParams& p);

// The half-resolution image a LIC pass writes with quality.lic_resolution: half, ((width + 1) / 2)
// x ((height + 1) / 2): texel h holds the filter at pixel 2h and its surface key (depth where
// covered, NaN elsewhere).
struct LicHalfImage {
  int width = 0, height = 0;
  std::vector<float> value, key;
};
LicHalfImage lic_half_image(const LicImages& img, const LicParams& p);
// The value at full-resolution pixel (x, y), depth zp (templates/lib/lic_upsample.glsl): the
// bilinear mean of the texels around it whose key is within the 5 % depth jump of zp, or the plain
// bilinear mean where none is.
float lic_upsample(const LicHalfImage& half, int x, int y, float zp);

// steps times quality.lic_steps_scale, rounded, in 1..64: what the shader and the reference use.
int lic_steps(const Lic& lic, const Quality& q);

}  // namespace stylc
