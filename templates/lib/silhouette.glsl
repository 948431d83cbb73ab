// requires: constants acos
// RR-9225 sec. 5.1 with n.v clamped at 0: 1 facing the camera, 0 at grazing angles and beyond.
float stylc_silhouette(vec3 n, vec3 v) {
  return 1.0 - 2.0 * stylc_acos(max(dot(n, v), 0.0)) * STYLC_INV_PI;
}
