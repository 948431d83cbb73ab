// quality.curvature_mapping: exact. 0.5 (1 + tanh y) written as the logistic 1 / (1 + exp(-2y)):
// no tanh overflow, and the exponent is clamped so exp stays finite for any curvature scale.
float stylc_curvature_map(float y) {
  return 1.0 / (1.0 + exp(clamp(-2.0 * y, -80.0, 80.0)));
}
