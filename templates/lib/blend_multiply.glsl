vec3 stylc_blend_multiply(vec3 cb, vec3 cs) {
  return cb * cs;
}
