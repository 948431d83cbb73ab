// RR-9225 sec. 5.1: |z_front - z_back| / range, clamped. Where no back face was drawn (an open
// mesh seen from inside, back_depth 0) the surface counts as thin: 0. A NaN depth (an engine's
// G-buffer may hold one) is thin too: clamp() of NaN is undefined in GLSL, comparisons are not.
float stylc_thickness(float depth, float back_depth, float range) {
  if (!(back_depth > 0.0)) return 0.0;
  float t = abs(depth - back_depth) / max(range, 1e-6);
  return t >= 0.0 ? min(t, 1.0) : 0.0;
}
