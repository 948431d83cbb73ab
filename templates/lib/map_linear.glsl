// Texel i of a map of resolution `res` holds its value at i / (res - 1): sampling at texel
// centres, interpolated here rather than by the sampler, so no filter setting or 8-bit filter
// weight changes the result. The index is clamped even for a NaN parameter.
vec4 stylc_map_linear(int row, int res, float x) {
  float t = clamp(x, 0.0, 1.0) * float(res - 1);
  float f = floor(t);
  int a = clamp(int(f), 0, res - 1);
  int b = min(a + 1, res - 1);
  return mix(texelFetch(stylc_atlas, ivec2(a, row), 0), texelFetch(stylc_atlas, ivec2(b, row), 0), clamp(t - f, 0.0, 1.0));
}
