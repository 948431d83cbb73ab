// quality.curvature_mapping: rational. tanh by its [5/4] Pade approximant on y clamped to
// [-3.5, 3.5] (no exp, no overflow); max abs error 5.4e-4 on the mapped value (checked by
// compiler/tests/curvature_mapping_test.cpp against a dense double-precision sweep).
float stylc_curvature_map(float y) {
  float x = clamp(y, -3.5, 3.5);
  float x2 = x * x;
  float t = x * (945.0 + x2 * (105.0 + x2)) / (945.0 + x2 * (420.0 + 15.0 * x2));
  return 0.5 + 0.5 * clamp(t, -1.0, 1.0);
}
