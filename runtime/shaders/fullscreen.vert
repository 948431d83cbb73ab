#version 450
// The engine side of every full-screen pass (docs/manifest.md): one triangle covering the
// viewport, drawn with vkCmdDraw(3) and no vertex buffer. Vertices (-1,-1), (3,-1), (-1,3)
// clip to the whole [-1,1]^2 square with a single primitive, so no diagonal seam splits the
// work. It writes no varyings: pass shaders address pixels with gl_FragCoord and texelFetch.
void main() {
  vec2 corner = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
