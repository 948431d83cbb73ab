// Zero-length, denormal and NaN vectors (background, degenerate triangles) take the fallback:
// the comparison is false for NaN, so no NaN leaves this function.
vec3 stylc_safe_normalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  return len2 > 1e-20 ? v * inversesqrt(len2) : fallback;
}
