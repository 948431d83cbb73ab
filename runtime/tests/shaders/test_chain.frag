#version 450
// Second pass of the chained-pass test: samples the previous pass's output at the pixel and
// its right neighbour (so wrong addressing shows) and writes two outputs.

layout(set = 0, binding = 0, std140) uniform Chain {
  vec4 gain;
} chain;
layout(set = 0, binding = 1) uniform sampler2D previous;

layout(location = 0) out vec4 blurred;
layout(location = 1) out vec4 copied;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(previous, 0);
  vec4 here = texelFetch(previous, px, 0);
  vec4 right = texelFetch(previous, ivec2(min(px.x + 1, size.x - 1), px.y), 0);
  blurred = vec4(0.5 * (here.rgb + right.rgb) * chain.gain.rgb, here.a);
  copied = here;
}
