#version 450
// styles/curvature-highlight.yaml (RR-9225 fig. 17) written by hand (bench/fusion): stylc's
// bindings and atlas, value-mapped specular times value-mapped curvature added over an opaque
// matte base.
layout(std140, set = 0, binding = 0) uniform Uniforms {
  vec4 light_key;
  vec4 view;  // tan(fov/2) * (aspect, 1), perspective
  float curvature_scale;
} u;
layout(set = 0, binding = 1) uniform sampler2D g_normal;
layout(set = 0, binding = 2) uniform sampler2D g_depth;
layout(set = 0, binding = 3) uniform sampler2D atlas;  // rows: matte, broad, sharp, edge_glow

layout(location = 0) out vec4 out_color;

const float INV_PI = 0.318309886183790672;

vec4 ramp(int row, float x) {
  float t = clamp(x, 0.0, 1.0) * 255.0;
  int a = int(t);
  return mix(texelFetch(atlas, ivec2(a, row), 0), texelFetch(atlas, ivec2(min(a + 1, 255), row), 0), t - float(a));
}

// Mean curvature mapped to [0, 1]; derivatives per unit of image height.
float curvature(ivec2 px, ivec2 size, vec3 n, float depth) {
  ivec2 pr = ivec2(min(px.x + 1, size.x - 1), px.y), pl = ivec2(max(px.x - 1, 0), px.y);
  ivec2 pu = ivec2(px.x, max(px.y - 1, 0)), pd = ivec2(px.x, min(px.y + 1, size.y - 1));
  vec4 nr = texelFetch(g_normal, pr, 0), nl = texelFetch(g_normal, pl, 0);
  vec4 nu = texelFetch(g_normal, pu, 0), nd = texelFetch(g_normal, pd, 0);
  float jump = 0.05 * depth;
  bool ur = nr.a > 0.5 && abs(texelFetch(g_depth, pr, 0).r - depth) <= jump && pr != px;
  bool ul = nl.a > 0.5 && abs(texelFetch(g_depth, pl, 0).r - depth) <= jump && pl != px;
  bool uu = nu.a > 0.5 && abs(texelFetch(g_depth, pu, 0).r - depth) <= jump && pu != px;
  bool ud = nd.a > 0.5 && abs(texelFetch(g_depth, pd, 0).r - depth) <= jump && pd != px;
  float xr = nr.x * inversesqrt(dot(nr.xyz, nr.xyz)), xl = nl.x * inversesqrt(dot(nl.xyz, nl.xyz));
  float yu = nu.y * inversesqrt(dot(nu.xyz, nu.xyz)), yd = nd.y * inversesqrt(dot(nd.xyz, nd.xyz));
  float dx = ur && ul ? 0.5 * (xr - xl) : ur ? xr - n.x : ul ? n.x - xl : 0.0;
  float dy = uu && ud ? 0.5 * (yu - yd) : uu ? yu - n.y : ud ? n.y - yd : 0.0;  // +y is the row above
  float kappa = 0.5 * (dx + dy) * float(size.y);
  return 1.0 / (1.0 + exp(clamp(-2.0 * u.curvature_scale * kappa, -80.0, 80.0)));
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(g_normal, 0);
  vec4 g = texelFetch(g_normal, px, 0);
  if (g.a < 0.5) { out_color = vec4(0.0); return; }
  vec3 n = normalize(g.xyz);
  float depth = texelFetch(g_depth, px, 0).r;
  vec2 ndc = vec2((vec2(px) + 0.5) / vec2(size) * 2.0 - 1.0) * vec2(1.0, -1.0);
  vec3 v = normalize(vec3(-ndc * u.view.xy * depth, depth));
  vec3 l = u.light_key.xyz;
  vec3 h = normalize(l + v);

  float diffuse = 1.0 - acos(clamp(dot(n, l), -1.0, 1.0)) * INV_PI;
  float specular = 1.0 - acos(clamp(dot(n, h), -1.0, 1.0)) * INV_PI;
  float edge = ramp(1, specular).r * ramp(2, curvature(px, size, n, depth)).r;

  vec3 base = ramp(0, diffuse).rgb;  // opaque
  vec4 glow = ramp(3, edge);
  out_color = vec4(mix(base, min(base + glow.rgb, 1.0), glow.a), 1.0);
}
