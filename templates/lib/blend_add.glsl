// Linear dodge, clamped.
vec3 stylc_blend_add(vec3 cb, vec3 cs) {
  return min(cb + cs, vec3(1.0));
}
