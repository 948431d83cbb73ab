// Stepped maps (interpolation: constant) read the nearest texel: no ramp across the step.
vec4 stylc_map_nearest(int row, int res, float x) {
  int i = clamp(int(floor(clamp(x, 0.0, 1.0) * float(res - 1) + 0.5)), 0, res - 1);
  return texelFetch(stylc_atlas, ivec2(i, row), 0);
}
