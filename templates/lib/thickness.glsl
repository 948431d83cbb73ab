// RR-9225 sec. 5.1: |z_front - z_back| / range, clamped. Where no back face was drawn (an open
// mesh seen from inside, back_depth 0) the surface counts as thin: 0.
float stylc_thickness(float depth, float back_depth, float range) {
  if (!(back_depth > 0.0)) return 0.0;
  return clamp(abs(depth - back_depth) / max(range, 1e-6), 0.0, 1.0);
}
