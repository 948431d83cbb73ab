// requires: constants acos
// RR-9225 sec. 5.1: p = 1 - acos(n.h) / pi, h = normalize(l + v). Where l = -v the half vector
// is undefined; h = 0 there gives p = 0.5, the mean of the values nearby directions approach.
float stylc_specular(vec3 n, vec3 l, vec3 v) {
  vec3 s = l + v;
  float len2 = dot(s, s);
  vec3 h = len2 > 1e-20 ? s * inversesqrt(len2) : vec3(0.0);
  return 1.0 - stylc_acos(dot(n, h)) * STYLC_INV_PI;
}
