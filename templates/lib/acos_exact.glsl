// Interpolated unit vectors give dot products a few ulps outside [-1, 1]; acos of those is NaN.
float stylc_acos(float x) {
  return acos(clamp(x, -1.0, 1.0));
}
