#pragma once
// The mesh as `stylrun --export-mesh` writes it: one glTF 2.0 primitive with float POSITION,
// NORMAL, TANGENT and _MEAN_CURVATURE and uint32 indices, uploaded as one vertex array whose
// attribute locations are those of the client's vertex shader (0 to 3).
#include <epoxy/gl.h>

#include <string>

namespace stylgl {

struct GlMesh {
  GLuint vao = 0;
  GLuint buffers[5] = {0, 0, 0, 0, 0};
  GLsizei index_count = 0;
};

GlMesh load_mesh(const std::string& path);  // throws std::runtime_error
void destroy(GlMesh& mesh);

}  // namespace stylgl
