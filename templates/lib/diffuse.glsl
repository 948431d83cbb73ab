// requires: constants acos
// RR-9225 sec. 5.1: p = 1 - acos(n.l) / pi, not clamped, so it also reveals the unlit side.
float stylc_diffuse(vec3 n, vec3 l) {
  return 1.0 - stylc_acos(dot(n, l)) * STYLC_INV_PI;
}
