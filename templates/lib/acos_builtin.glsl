// quality.acos: builtin. The driver's acos, clamped: interpolated unit vectors give dot products a
// few ulps outside [-1, 1], and acos of those is NaN. Vulkan leaves its precision loose (lavapipe's
// is off by up to 5e-5 rad), so it is a speed knob, not the default.
float stylc_acos(float x) {
  return acos(clamp(x, -1.0, 1.0));
}
