// requires: screen_rows
// Line integral convolution of the noise image (RR-9225 sec. 6.1; spec "Noise", key `lic`), the
// GPU twin of stylc::lic_at (compiler/src/lic/lic_kernel.cpp): same float32 operations in the
// same order, so the two agree to a few ulps. Algorithm and measurements: docs/noise.md, "Line
// integral convolution".
//
//   float stylc_lic(ivec2 px, ivec2 size, int noise_channel, int guide_channel, int field,
//                   vec3 tangent, bool rotate90, float half_length, int steps)
//       the whole filter at px, its direction computed there (quality.lic_field: full);
//   vec4 stylc_lic_field(ivec2 px, ivec2 size, int guide_channel, int field, vec3 tangent, int stride)
//       the unrotated direction at px, differencing the guide `stride` (1 or 2) pixels away:
//       (d, 1, 0), or vec4(0) where there is none. A half-resolution field pass writes it at
//       px = 2 * its texel (quality.lic_field: half);
//   float stylc_lic_along(ivec2 px, ivec2 size, int noise_channel, vec4 field, bool rotate90,
//                         float half_length, int steps)
//       the filter at px along `field`, such a texel (the one at px / 2).
//
// px: the pixel (texelFetch coordinates, row 0 at the top of the image); size: the output size
// (= textureSize of every full-resolution image below). field: STYLC_LIC_FIELD_GRADIENT (the
// guide's screen gradient) or STYLC_LIC_FIELD_TANGENT (`tangent`, the view-space tangent at px,
// i.e. texelFetch(g_tangent, px, 0).xyz; ignored, pass vec3(0), for the gradient field, so a
// gradient pass needs no tangent buffer). half_length: L in output pixels, already scaled to the
// resolution; steps: samples each way, clamped to 1..64. The filters return the noise at px
// itself where there is no smearing (flat guide, zero or non-finite direction, uncovered px,
// L <= 0).
//
// Samplers the including shader declares (sampler2D, read with texelFetch, no filtering):
//   stylc_lic_noise  the noise n, in channel `noise_channel` (1..3 = g, b, a);
//   stylc_lic_guide  the guide g (the parametrization being perturbed), channel `guide_channel`;
//                    where noise and guide share one packed image, or for a tangent pass, write
//                    `#define stylc_lic_guide stylc_lic_noise` before this snippet (and in a
//                    field pass, `#define stylc_lic_noise stylc_lic_guide`; a tangent field
//                    pass names `stylc_lic_guide` after `g_normal`: it reads neither);
//   g_normal         coverage in .a (> 0.5 = covered).
// Channel 0 (.r) of both packed images is the surface key: the positive linear view depth where
// covered, NaN elsewhere (compiler/include/stylc/pass_layout.h). One fetch then says whether a
// texel is on the centre's surface and gives its value; the key is a copy of the G-buffer's
// depth, so the test is the same as reading coverage and depth themselves.
// A channel index selects instead of a dot() with a mask: 0 * inf in an unused channel would be
// NaN, an index never reads the other channels.

const int STYLC_LIC_FIELD_GRADIENT = 0;
const int STYLC_LIC_FIELD_TANGENT = 1;
// Relative depth jump that ends a difference or a streamline (curvature.glsl's STYLC_DEPTH_JUMP,
// under its own name so that both snippets can be in one shader).
const float STYLC_LIC_DEPTH_JUMP = 0.05;

// A texel's key on the centre's surface (depth zp): covered (a NaN key fails) and no relative
// depth jump above 5 %.
bool stylc_lic_on_surface(float key, float zp, float jump) {
  return abs(key - zp) <= jump;
}

bool stylc_lic_in_image(ivec2 q, ivec2 size) {
  return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size));
}

// Central difference of the guide along dir, one-sided where only one neighbour is on the same
// surface, 0 where none is (as the curvature snippet differences the normal).
float stylc_lic_guide_derivative(ivec2 px, ivec2 size, ivec2 dir, int channel, float zp, float jump) {
  ivec2 pa = px + dir;
  ivec2 pb = px - dir;
  // Fetches only where the neighbour is in the image (an out-of-range texelFetch is undefined).
  vec4 ta = stylc_lic_in_image(pa, size) ? texelFetch(stylc_lic_guide, pa, 0) : vec4(uintBitsToFloat(0x7fc00000u));
  vec4 tb = stylc_lic_in_image(pb, size) ? texelFetch(stylc_lic_guide, pb, 0) : vec4(uintBitsToFloat(0x7fc00000u));
  bool ua = stylc_lic_on_surface(ta.r, zp, jump);
  bool ub = stylc_lic_on_surface(tb.r, zp, jump);
  float c = texelFetch(stylc_lic_guide, px, 0)[channel];
  float a = ua ? ta[channel] : 0.0;
  float b = ub ? tb[channel] : 0.0;
  if (ua && ub) return 0.5 * (a - b);
  if (ua) return a - c;
  if (ub) return c - b;
  return 0.0;
}

// 0.5 (1 + cos(pi u)) = cos^2(pi u / 2) for u = t / L in [-1, 1], cos by its Taylor polynomial
// to degree 12 (truncation 6.4e-9). Not the built-in cos: Vulkan bounds its error only by 2^-11,
// which would dominate the CPU/GPU difference.
float stylc_lic_hann(float u) {
  float a = 1.57079637 * u;
  float v = a * a;
  float c = 1.0 + v * (-0.5 + v * (0.0416666679 + v * (-0.00138888892 +
            v * (2.48015876e-05 + v * (-2.755732e-07 + v * 2.08767559e-09)))));
  return c * c;
}

// The direction at px, false where there is none. rotate90 turns it before normalization, as
// the CPU does; turning a unit vector afterwards gives the same values (x -> -y, y -> x is
// exact; the same bits unless the driver fuses a multiply-add differently).
bool stylc_lic_direction(ivec2 px, ivec2 size, int guide_channel, int field, vec3 tangent, bool rotate90,
                         int stride, out vec2 d) {
  d = vec2(0.0);
  if (!(texelFetch(g_normal, px, 0).a > 0.5)) return false;
  vec2 g = vec2(0.0);
  if (field == STYLC_LIC_FIELD_TANGENT) {
    g = vec2(tangent.x, -tangent.y * float(STYLC_ROWS_DOWN));  // view +y is up; rows go down (or up)
  } else {
    float zp = texelFetch(stylc_lic_guide, px, 0).r;  // the key: covered here
    float jump = STYLC_LIC_DEPTH_JUMP * zp;
    // Per pixel whatever the stride (a power of two: the product is exact), so that the
    // flat-guide threshold below means the same thing at either field resolution.
    float per_pixel = stride == 2 ? 0.5 : 1.0;
    g.x = stylc_lic_guide_derivative(px, size, ivec2(stride, 0), guide_channel, zp, jump) * per_pixel;
    g.y = stylc_lic_guide_derivative(px, size, ivec2(0, stride), guide_channel, zp, jump) * per_pixel;  // d g / d row
  }
  if (rotate90) g = vec2(-g.y, g.x);
  if (any(isnan(g)) || any(isinf(g))) return false;
  // Scaled by the larger component so that the squares neither overflow nor underflow.
  float m = max(abs(g.x), abs(g.y));
  if (!(m > 0.0)) return false;
  float sx = g.x / m;
  float sy = g.y / m;
  float l = sqrt(sx * sx + sy * sy);
  if (!(m * l >= 1e-4)) return false;  // flat guide, critical point: no smearing
  d = vec2(sx / l, sy / l);
  return true;
}

vec4 stylc_lic_field(ivec2 px, ivec2 size, int guide_channel, int field, vec3 tangent, int stride) {
  vec2 d;
  return stylc_lic_direction(px, size, guide_channel, field, tangent, false, stride, d) ? vec4(d, 1.0, 0.0) : vec4(0.0);
}

// One bilinear tap: where texel q is in the image and on the centre's surface, adds its
// bilinear weight w to covered and w times its noise to value; elsewhere nothing. One fetch.
void stylc_lic_tap(ivec2 q, ivec2 size, int noise_channel, float zp, float jump, float w, inout float covered,
                   inout float value) {
  if (!stylc_lic_in_image(q, size)) return;  // an out-of-range texelFetch is undefined
  vec4 t = texelFetch(stylc_lic_noise, q, 0);
  if (!stylc_lic_on_surface(t.r, zp, jump)) return;
  covered += w;
  value += w * t[noise_channel];
}

// First-order (straight-line) LIC along the unit direction d: Hann-weighted samples on
// px + d t, t = k L / S. A sample's texels off the centre's surface (another surface, the
// background, outside the image) get no weight, and each side fades out by the product of its
// samples' on-surface bilinear fractions: the result moves continuously with d, even where a
// streamline runs into a silhouette. px is covered; centre is the noise there.
float stylc_lic_convolve(ivec2 px, ivec2 size, int noise_channel, float centre, vec2 d, float half_length, int steps) {
  float zp = texelFetch(stylc_lic_noise, px, 0).r;  // the key: px is covered
  float jump = STYLC_LIC_DEPTH_JUMP * zp;
  int s_count = clamp(steps, 1, 64);
  float step = half_length / float(s_count);
  float sum_w = 1.0;  // the centre, w(0) = 1, read directly
  float sum_wn = centre;
  for (int side = 1; side >= -1; side -= 2) {
    float carried = 1.0;  // what is left of this side's weight
    for (int k = 1; k <= s_count; ++k) {
      float t = float(side * k) * step;
      float qx = float(px.x) + d.x * t;
      float qy = float(px.y) + d.y * t;
      // Past the outer texel centres nothing is on the image (and the int conversion stays defined).
      if (!(qx > -1.0 && qx < float(size.x) && qy > -1.0 && qy < float(size.y))) break;
      float fx = floor(qx);
      float fy = floor(qy);
      ivec2 q0 = ivec2(int(fx), int(fy));
      ivec2 q1 = q0 + 1;
      float ax = qx - fx;
      float ay = qy - fy;
      // Bilinear weights of the on-surface texels (by hand: exact weights, same as the CPU),
      // summed in the CPU's order.
      float covered_part = 0.0;
      float value = 0.0;
      stylc_lic_tap(q0, size, noise_channel, zp, jump, (1.0 - ax) * (1.0 - ay), covered_part, value);
      stylc_lic_tap(ivec2(q1.x, q0.y), size, noise_channel, zp, jump, ax * (1.0 - ay), covered_part, value);
      stylc_lic_tap(ivec2(q0.x, q1.y), size, noise_channel, zp, jump, (1.0 - ax) * ay, covered_part, value);
      stylc_lic_tap(q1, size, noise_channel, zp, jump, ax * ay, covered_part, value);
      float weight = stylc_lic_hann(float(k) / float(s_count)) * carried;
      sum_w += weight * covered_part;
      sum_wn += weight * value;
      carried *= covered_part;  // the side fades out as its streamline leaves the surface
      if (!(carried > 0.0)) break;
    }
  }
  return sum_wn / sum_w;
}

float stylc_lic(ivec2 px, ivec2 size, int noise_channel, int guide_channel, int field, vec3 tangent,
                bool rotate90, float half_length, int steps) {
  float centre = texelFetch(stylc_lic_noise, px, 0)[noise_channel];
  if (!(half_length > 0.0) || isinf(half_length)) return centre;
  vec2 d;
  if (!stylc_lic_direction(px, size, guide_channel, field, tangent, rotate90, 1, d)) return centre;
  return stylc_lic_convolve(px, size, noise_channel, centre, d, half_length, steps);
}

float stylc_lic_along(ivec2 px, ivec2 size, int noise_channel, vec4 field, bool rotate90, float half_length,
                      int steps) {
  float centre = texelFetch(stylc_lic_noise, px, 0)[noise_channel];
  if (!(texelFetch(g_normal, px, 0).a > 0.5)) return centre;
  if (!(half_length > 0.0) || isinf(half_length)) return centre;
  if (!(field.z > 0.5)) return centre;
  vec2 d = rotate90 ? vec2(-field.y, field.x) : field.xy;
  return stylc_lic_convolve(px, size, noise_channel, centre, d, half_length, steps);
}
