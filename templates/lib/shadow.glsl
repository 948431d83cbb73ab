// shadow(L) (docs/style-format.md, "Cast shadows"; the map's conventions: compiler/include/stylc/shadow.h).
// A texel holds 1 - z of the nearest front face seen from the light, 0 where none is drawn. A tap
// lets the light through when it holds at most the position's own 1 - z raised by the bias:
// `bias` texels, plus sqrt(2) (radius + 1) texels' worth of the surface's slope toward the light
// (a tap's texel centre lies up to sqrt(2) (radius + 0.5) texels away), tan(angle(n, l)) capped at
// 64. Facing away from the light (n.l <= 1e-4, beyond float rounding of the terminator) is in
// shadow. The value is the lit fraction of the (2 radius + 1)^2 taps around the position's texel.
float stylc_shadow(sampler2D map, mat4 m, vec3 position, vec3 n, vec3 l, int radius, float bias) {
  float c = dot(n, l);
  if (!(c > 1e-4)) return 0.0;
  vec4 q = m * vec4(position, 1.0);
  int size = textureSize(map, 0).x;
  float res = float(size);
  vec2 uv = q.xy * 0.5 + 0.5;
  ivec2 t = clamp(ivec2(floor(uv * res)), ivec2(0), ivec2(size - 1));
  float slope = min(sqrt(max(1.0 - c * c, 0.0)) / c, 64.0);
  float h = 1.0 - q.z + (bias + 1.41421356 * float(radius + 1) * slope) / res;
  float lit = 0.0;
  for (int j = -radius; j <= radius; ++j)
    for (int i = -radius; i <= radius; ++i)
      lit += texelFetch(map, clamp(t + ivec2(i, j), ivec2(0), ivec2(size - 1)), 0).r <= h ? 1.0 : 0.0;
  return lit / float((2 * radius + 1) * (2 * radius + 1));
}
