#version 450
// styles/toon.yaml written by hand (bench/fusion): stylc's bindings and atlas, the shader a
// graphics programmer would write knowing the style — the tone ramp is opaque, so there is no
// compositing at all.
layout(std140, set = 0, binding = 0) uniform Uniforms {
  vec4 light_key;  // view space, toward the light
} u;
layout(set = 0, binding = 1) uniform sampler2D g_normal;
layout(set = 0, binding = 2) uniform sampler2D atlas;  // row 0: tones (256 texels)

layout(location = 0) out vec4 out_color;

const float INV_PI = 0.318309886183790672;

vec4 ramp(int row, float x) {
  float t = clamp(x, 0.0, 1.0) * 255.0;
  int a = int(t);
  return mix(texelFetch(atlas, ivec2(a, row), 0), texelFetch(atlas, ivec2(min(a + 1, 255), row), 0), t - float(a));
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 g = texelFetch(g_normal, px, 0);
  if (g.a < 0.5) { out_color = vec4(0.0); return; }
  vec3 n = normalize(g.xyz);
  float d = 1.0 - acos(clamp(dot(n, u.light_key.xyz), -1.0, 1.0)) * INV_PI;
  out_color = vec4(ramp(0, d).rgb, 1.0);
}
