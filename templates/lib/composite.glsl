// W3C Compositing and Blending Level 1: source-over with a separable blend mode B,
//   co = as * ((1 - ab) cs + ab B(cb, cs)) + (1 - as) ab cb,  ao = as + ab (1 - as),
// kept premultiplied (stack.rgb = ab cb) so no division happens until the end. `mixed` is
// (1 - ab) cs + ab B(cb, cs), which is cs for the normal mode.
vec4 stylc_source_over(vec4 stack, vec3 cs, float as, vec3 mixed) {
  as = clamp(as, 0.0, 1.0);
  return vec4(as * mixed + (1.0 - as) * stack.rgb, as + stack.a * (1.0 - as));
}

vec3 stylc_backdrop(vec4 stack) {
  return stack.a > 0.0 ? clamp(stack.rgb / stack.a, 0.0, 1.0) : vec3(0.0);
}

// Straight (not premultiplied) alpha, as PNG and the manifest's output expect.
vec4 stylc_output(vec4 stack) {
  return vec4(stylc_backdrop(stack), clamp(stack.a, 0.0, 1.0));
}
