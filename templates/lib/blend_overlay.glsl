// requires: blend_multiply blend_screen
// overlay(cb, cs) = hard-light(cs, cb): multiply where the backdrop is dark, screen where light.
vec3 stylc_blend_overlay(vec3 cb, vec3 cs) {
  vec3 lo = stylc_blend_multiply(cs, 2.0 * cb);
  vec3 hi = stylc_blend_screen(cs, 2.0 * cb - 1.0);
  return mix(lo, hi, greaterThan(cb, vec3(0.5)));
}
