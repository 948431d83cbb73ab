// Line integral convolution of the noise image (RR-9225 sec. 6.1; spec "Noise", key `lic`), the
// GPU twin of stylc::lic_at (compiler/src/lic/lic_kernel.cpp): same float32 operations in the
// same order, so the two agree to a few ulps. Algorithm and measurements: docs/noise.md, "Line
// integral convolution".
//
//   float stylc_lic(ivec2 px, ivec2 size, int noise_channel, int guide_channel, int field,
//                   vec3 tangent, bool rotate90, float half_length, int steps)
//
// px: the pixel (texelFetch coordinates, row 0 at the top of the image); size: the output size
// (= textureSize of every image below). field: STYLC_LIC_FIELD_GRADIENT (the guide's screen
// gradient) or STYLC_LIC_FIELD_TANGENT (`tangent`, the view-space tangent at px, i.e.
// texelFetch(g_tangent, px, 0).xyz; ignored, pass vec3(0), for the gradient field, so a gradient
// pass needs no tangent buffer). half_length: L in output pixels, already scaled to the
// resolution; steps: samples each way, clamped to 1..64. Returns the noise at px itself where
// there is no smearing (flat guide, zero or non-finite direction, uncovered px, L <= 0).
//
// Samplers the including shader declares (sampler2D, read with texelFetch, no filtering):
//   stylc_lic_noise  the noise n, in channel `noise_channel` (0..3 = r, g, b, a);
//   stylc_lic_guide  the guide g (the parametrization being perturbed), channel `guide_channel`;
//                    where noise and guide share one packed image, or for a tangent pass, write
//                    `#define stylc_lic_guide stylc_lic_noise` before this snippet;
//   g_normal         coverage in .a (> 0.5 = covered);
//   g_depth          positive linear view depth in .r.
// A channel index selects instead of a dot() with a mask: 0 * inf in an unused channel would be
// NaN, an index never reads the other channels.

const int STYLC_LIC_FIELD_GRADIENT = 0;
const int STYLC_LIC_FIELD_TANGENT = 1;
// Relative depth jump that ends a difference or a streamline (curvature.glsl's STYLC_DEPTH_JUMP,
// under its own name so that both snippets can be in one shader).
const float STYLC_LIC_DEPTH_JUMP = 0.05;

// Covered and on the centre's surface. NaN coverage or depth fails both comparisons.
bool stylc_lic_same_surface(ivec2 q, float zp, float jump) {
  return texelFetch(g_normal, q, 0).a > 0.5 && abs(texelFetch(g_depth, q, 0).r - zp) <= jump;
}

bool stylc_lic_usable_neighbour(ivec2 q, ivec2 size, float zp, float jump) {
  return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size)) && stylc_lic_same_surface(q, zp, jump);
}

// Central difference of the guide along dir, one-sided where only one neighbour is on the same
// surface, 0 where none is (as the curvature snippet differences the normal).
float stylc_lic_guide_derivative(ivec2 px, ivec2 size, ivec2 dir, int channel, float zp, float jump) {
  ivec2 pa = px + dir;
  ivec2 pb = px - dir;
  bool ua = stylc_lic_usable_neighbour(pa, size, zp, jump);
  bool ub = stylc_lic_usable_neighbour(pb, size, zp, jump);
  float c = texelFetch(stylc_lic_guide, px, 0)[channel];
  // Fetches only where the neighbour is in the image (an out-of-range texelFetch is undefined).
  float a = ua ? texelFetch(stylc_lic_guide, pa, 0)[channel] : 0.0;
  float b = ub ? texelFetch(stylc_lic_guide, pb, 0)[channel] : 0.0;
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

float stylc_lic(ivec2 px, ivec2 size, int noise_channel, int guide_channel, int field, vec3 tangent,
                bool rotate90, float half_length, int steps) {
  float centre = texelFetch(stylc_lic_noise, px, 0)[noise_channel];
  if (!(texelFetch(g_normal, px, 0).a > 0.5)) return centre;
  if (!(half_length > 0.0) || isinf(half_length)) return centre;
  float zp = texelFetch(g_depth, px, 0).r;
  float jump = STYLC_LIC_DEPTH_JUMP * zp;

  // 1. The direction at px in pixel units, x right, y down the image.
  vec2 g = vec2(0.0);
  if (field == STYLC_LIC_FIELD_TANGENT) {
    g = vec2(tangent.x, -tangent.y);  // view +y is up, rows go down
  } else {
    g.x = stylc_lic_guide_derivative(px, size, ivec2(1, 0), guide_channel, zp, jump);
    g.y = stylc_lic_guide_derivative(px, size, ivec2(0, 1), guide_channel, zp, jump);  // d g / d row
  }
  if (rotate90) g = vec2(-g.y, g.x);
  if (any(isnan(g)) || any(isinf(g))) return centre;
  // Scaled by the larger component so that the squares neither overflow nor underflow.
  float m = max(abs(g.x), abs(g.y));
  if (!(m > 0.0)) return centre;
  float sx = g.x / m;
  float sy = g.y / m;
  float l = sqrt(sx * sx + sy * sy);
  if (!(m * l >= 1e-4)) return centre;  // flat guide, critical point: no smearing
  vec2 d = vec2(sx / l, sy / l);

  // 2.-4. First-order (straight-line) LIC: Hann-weighted samples on px + d t, t = k L / S, each
  // side stopping at its first sample that touches another surface or the background.
  int s_count = clamp(steps, 1, 64);
  float step = half_length / float(s_count);
  float sum_w = 1.0;  // the centre, w(0) = 1, read directly
  float sum_wn = centre;
  for (int side = 1; side >= -1; side -= 2) {
    for (int k = 1; k <= s_count; ++k) {
      float t = float(side * k) * step;
      float qx = float(px.x) + d.x * t;
      float qy = float(px.y) + d.y * t;
      // Between the first and last pixel centres (also keeps the int conversion defined).
      if (!(qx >= 0.0 && qx <= float(size.x - 1) && qy >= 0.0 && qy <= float(size.y - 1))) break;
      float fx = floor(qx);
      float fy = floor(qy);
      ivec2 q0 = ivec2(int(fx), int(fy));
      // On the last column/row the fraction is 0: the second texel repeats the first.
      ivec2 q1 = min(q0 + 1, size - 1);
      if (!stylc_lic_same_surface(q0, zp, jump) || !stylc_lic_same_surface(ivec2(q1.x, q0.y), zp, jump) ||
          !stylc_lic_same_surface(ivec2(q0.x, q1.y), zp, jump) || !stylc_lic_same_surface(q1, zp, jump))
        break;
      // Bilinear by hand (texelFetch, no sampler filtering: exact weights, same as the CPU).
      float ax = qx - fx;
      float ay = qy - fy;
      float n00 = texelFetch(stylc_lic_noise, q0, 0)[noise_channel];
      float n10 = texelFetch(stylc_lic_noise, ivec2(q1.x, q0.y), 0)[noise_channel];
      float n01 = texelFetch(stylc_lic_noise, ivec2(q0.x, q1.y), 0)[noise_channel];
      float n11 = texelFetch(stylc_lic_noise, q1, 0)[noise_channel];
      float top = n00 + ax * (n10 - n00);
      float bottom = n01 + ax * (n11 - n01);
      float value = top + ay * (bottom - top);
      float weight = stylc_lic_hann(float(k) / float(s_count));
      sum_w += weight;
      sum_wn += weight * value;
    }
  }
  return sum_wn / sum_w;
}
