// quality.noise_subpixel: drop, in a forward material: the model-space size of this pixel from
// the position's screen-space derivatives (the larger axis). The deferred pass measures the
// distance to the nearer covered neighbour instead (noise_footprint.glsl); inside a surface the
// two agree to first order, and a forward material has no neighbour image to read.
float stylc_noise_footprint_quad(vec3 p) {
  return max(length(dFdx(p)), length(dFdy(p)));
}
