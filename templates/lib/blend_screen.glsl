vec3 stylc_blend_screen(vec3 cb, vec3 cs) {
  return cb + cs - cb * cs;
}
