#version 450
// A miniature style pass for the runtime tests: reads the normal G-buffer, a uniform block and
// a ramp in row 1 of the atlas, all with texelFetch and self-interpolated, as the compiler's
// passes do. fullscreen_pass_test.cpp evaluates the same function on the CPU.

layout(set = 0, binding = 0, std140) uniform Params {
  vec4 light;  // xyz: view-space direction towards the light
  vec4 tint;   // rgb: ramp multiplier; a: weight of the row term
} params;
layout(set = 0, binding = 1) uniform sampler2D gbuffer_normal;
layout(set = 0, binding = 2) uniform sampler2D atlas;

layout(location = 0) out vec4 color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 n = texelFetch(gbuffer_normal, px, 0);
  float ndl = clamp(dot(n.xyz, params.light.xyz), 0.0, 1.0);
  int size = textureSize(atlas, 0).x;
  float x = ndl * float(size - 1);
  int i0 = min(int(floor(x)), size - 1);
  int i1 = min(i0 + 1, size - 1);
  vec3 ramp = mix(texelFetch(atlas, ivec2(i0, 1), 0).rgb, texelFetch(atlas, ivec2(i1, 1), 0).rgb, x - float(i0));
  // The row term makes a vertically flipped result detectable.
  color = vec4(ramp * params.tint.rgb + params.tint.a * float(px.y), n.a);
}
