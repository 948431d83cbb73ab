#include "stylc/lic.h"

#include <algorithm>
#include <cmath>
#include <limits>

// Everything below is float32 in the order templates/lib/lic.glsl computes it: the GPU does the
// same operations, so the two differ only by the GPU's division/sqrt ulps (docs/noise.md).

namespace stylc {

namespace {

struct Frame {
  const LicImages& img;
  int x, y;
  float zp;    // depth at the centre
  float jump;  // kLicDepthJump * zp

  size_t at(int qx, int qy) const { return static_cast<size_t>(qy) * img.width + qx; }
  // Covered and on the centre's surface (no relative depth jump above 5%). NaN fails both tests.
  bool same_surface(int qx, int qy) const {
    size_t i = at(qx, qy);
    return img.coverage[i] > 0.5f && std::fabs(img.depth[i] - zp) <= jump;
  }
  bool usable_neighbour(int qx, int qy) const {
    return qx >= 0 && qx < img.width && qy >= 0 && qy < img.height && same_surface(qx, qy);
  }
  // Central difference of the guide along (sx, sy), one-sided where one neighbour qualifies.
  float guide_derivative(int sx, int sy) const {
    bool ua = usable_neighbour(x + sx, y + sy);
    bool ub = usable_neighbour(x - sx, y - sy);
    float c = img.guide[at(x, y)];
    if (ua && ub) return 0.5f * (img.guide[at(x + sx, y + sy)] - img.guide[at(x - sx, y - sy)]);
    if (ua) return img.guide[at(x + sx, y + sy)] - c;
    if (ub) return c - img.guide[at(x - sx, y - sy)];
    return 0.0f;
  }
};

bool covered(const LicImages& img, int x, int y) {
  return img.coverage[static_cast<size_t>(y) * img.width + x] > 0.5f;
}

}  // namespace

float lic_hann(float u) {
  // 0.5 (1 + cos(pi u)) = cos^2(pi u / 2); cos by its Taylor polynomial to degree 12 on
  // [-pi/2, pi/2] (truncation 6.4e-9). Not the built-in cos: Vulkan only bounds its error by
  // 2^-11, which would be the largest CPU/GPU difference of the whole kernel.
  float a = 1.57079637f * u;
  float v = a * a;
  float c = 1.0f + v * (-0.5f + v * (0.0416666679f + v * (-0.00138888892f +
                   v * (2.48015876e-05f + v * (-2.755732e-07f + v * 2.08767559e-09f)))));
  return c * c;
}

namespace {

// The direction at (x, y) itself, the guide differenced `stride` pixels away.
bool direction_at(const LicImages& img, const LicParams& p, int x, int y, int stride, float& dx, float& dy) {
  if (!covered(img, x, y)) return false;
  float gx = 0.0f, gy = 0.0f;
  if (p.tangent_field) {
    const float* t = img.tangent + (static_cast<size_t>(y) * img.width + x) * img.tangent_stride;
    gx = t[0];
    gy = -t[1];  // view +y is up, rows go down
  } else {
    float zp = img.depth[static_cast<size_t>(y) * img.width + x];
    Frame f{img, x, y, zp, kLicDepthJump * zp};
    // Per pixel at either stride (a power of two: exact), so the threshold below keeps its meaning.
    const float per_pixel = stride == 2 ? 0.5f : 1.0f;
    gx = f.guide_derivative(stride, 0) * per_pixel;
    gy = f.guide_derivative(0, stride) * per_pixel;  // d g / d row: screen y is down
  }
  if (p.rotate90) {
    float r = gx;
    gx = -gy;
    gy = r;
  }
  if (!std::isfinite(gx) || !std::isfinite(gy)) return false;
  // Scaled by the larger component first so that neither the squares overflow nor tiny
  // gradients underflow; m > 0 also rejects the exact zero before any division.
  float m = std::max(std::fabs(gx), std::fabs(gy));
  if (!(m > 0.0f)) return false;
  float sx = gx / m, sy = gy / m;
  float l = std::sqrt(sx * sx + sy * sy);
  if (!(m * l >= 1e-4f)) return false;
  dx = sx / l;
  dy = sy / l;
  return true;
}

}  // namespace

bool lic_direction(const LicImages& img, const LicParams& p, int x, int y, float& dx, float& dy) {
  if (!covered(img, x, y)) return false;
  // The GPU's field pass turns nothing and its LIC pass turns the unit vector it reads; turning
  // before normalizing, as here, gives the same values (the same bits without FMA contraction).
  if (p.field_stride == 2) return direction_at(img, p, x - x % 2, y - y % 2, 2, dx, dy);
  return direction_at(img, p, x, y, 1, dx, dy);
}

double lic_at(const LicImages& img, const LicParams& p, int x, int y) {
  const int w = img.width, h = img.height;
  float centre = img.noise[static_cast<size_t>(y) * w + x];
  float dx = 0, dy = 0;
  float len = p.half_length;
  if (!(len > 0.0f) || !std::isfinite(len) || !lic_direction(img, p, x, y, dx, dy)) return centre;
  int steps = std::clamp(p.steps, 1, kLicMaxSteps);
  float step = len / static_cast<float>(steps);
  float zp = img.depth[static_cast<size_t>(y) * w + x];
  Frame f{img, x, y, zp, kLicDepthJump * zp};
  float sum_w = 1.0f;  // the centre, w(0) = 1, read directly
  float sum_wn = centre;
  // 1 for a texel in the image and on the centre's surface.
  auto on_surface = [&](int qx, int qy) { return f.usable_neighbour(qx, qy) ? 1.0f : 0.0f; };
  for (int side = 1; side >= -1; side -= 2) {
    float carried = 1.0f;  // what is left of this side's weight
    for (int k = 1; k <= steps; ++k) {
      float t = static_cast<float>(side * k) * step;
      float qx = static_cast<float>(x) + dx * t;
      float qy = static_cast<float>(y) + dy * t;
      // Past the outer texel centres nothing is on the image (and the int conversion stays defined).
      if (!(qx > -1.0f && qx < static_cast<float>(w) && qy > -1.0f && qy < static_cast<float>(h))) break;
      float fx = std::floor(qx), fy = std::floor(qy);
      int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      int x1 = x0 + 1, y1 = y0 + 1;
      float ax = qx - fx, ay = qy - fy;
      // Bilinear weights of the on-surface texels: off-surface ones (another surface, the
      // background, outside the image) get none, so nothing from them blends in.
      float w00 = on_surface(x0, y0) * ((1.0f - ax) * (1.0f - ay));
      float w10 = on_surface(x1, y0) * (ax * (1.0f - ay));
      float w01 = on_surface(x0, y1) * ((1.0f - ax) * ay);
      float w11 = on_surface(x1, y1) * (ax * ay);
      float value = 0.0f;
      if (w00 > 0.0f) value += w00 * img.noise[f.at(x0, y0)];
      if (w10 > 0.0f) value += w10 * img.noise[f.at(x1, y0)];
      if (w01 > 0.0f) value += w01 * img.noise[f.at(x0, y1)];
      if (w11 > 0.0f) value += w11 * img.noise[f.at(x1, y1)];
      float covered_part = w00 + w10 + w01 + w11;
      float weight = lic_hann(static_cast<float>(k) / static_cast<float>(steps)) * carried;
      sum_w += weight * covered_part;
      sum_wn += weight * value;
      // The side fades out as its streamline leaves the surface: continuous in d.
      carried *= covered_part;
      if (!(carried > 0.0f)) break;
    }
  }
  return sum_wn / sum_w;
}

std::vector<float> lic_image(const LicImages& img, const LicParams& p) {
  std::vector<float> out(static_cast<size_t>(img.width) * img.height, 0.0f);
  if (p.output_stride == 2) {
    const LicHalfImage half = lic_half_image(img, p);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (covered(img, x, y))
          out[static_cast<size_t>(y) * img.width + x] = lic_upsample(half, x, y, img.depth[static_cast<size_t>(y) * img.width + x]);
    return out;
  }
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (covered(img, x, y)) out[static_cast<size_t>(y) * img.width + x] = static_cast<float>(lic_at(img, p, x, y));
  return out;
}

LicHalfImage lic_half_image(const LicImages& img, const LicParams& p) {
  LicHalfImage half;
  half.width = (img.width + 1) / 2;
  half.height = (img.height + 1) / 2;
  const size_t n = static_cast<size_t>(half.width) * half.height;
  half.value.assign(n, 0.0f);
  half.key.assign(n, std::numeric_limits<float>::quiet_NaN());
  for (int hy = 0; hy < half.height; ++hy)
    for (int hx = 0; hx < half.width; ++hx) {
      const int x = 2 * hx, y = 2 * hy;
      const size_t i = static_cast<size_t>(hy) * half.width + hx;
      // Uncovered: the pass returns the noise there, which the pre-pass wrote as 0.
      half.value[i] = static_cast<float>(lic_at(img, p, x, y));
      if (covered(img, x, y)) half.key[i] = img.depth[static_cast<size_t>(y) * img.width + x];
    }
  return half;
}

float lic_upsample(const LicHalfImage& half, int x, int y, float zp) {
  const int hx0 = x / 2, hy0 = y / 2;
  const int ox = x - 2 * hx0, oy = y - 2 * hy0;
  const float jump = kLicDepthJump * zp;
  const float w = (ox == 1 ? 0.5f : 1.0f) * (oy == 1 ? 0.5f : 1.0f);
  float sum_w = 0.0f, sum = 0.0f, plain = 0.0f;
  for (int j = 0; j <= oy; ++j)
    for (int i = 0; i <= ox; ++i) {
      const int hx = std::min(hx0 + i, half.width - 1), hy = std::min(hy0 + j, half.height - 1);
      const size_t k = static_cast<size_t>(hy) * half.width + hx;
      plain += w * half.value[k];
      if (std::fabs(half.key[k] - zp) <= jump) {  // a NaN key fails
        sum_w += w;
        sum += w * half.value[k];
      }
    }
  return sum_w > 0.0f ? sum / sum_w : plain;
}

int lic_steps(const Lic& lic, const Quality& q) {
  return std::clamp(static_cast<int>(std::lround(lic.steps * q.lic_steps_scale)), 1, kLicMaxSteps);
}

}  // namespace stylc
