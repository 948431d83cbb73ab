#pragma once
// A compiled style (its manifest, --target glsl330) run in OpenGL 3.3 as an engine would run it:
// the G-buffer the manifest asks for (deferred) or the prepasses it lists (forward), every pass
// in order with its bindings from the manifest's binding table (uniform block binding points,
// texture units, names), the uniform block packed from the manifest's member offsets.
#include <epoxy/gl.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf_mesh.h"

namespace stylgl {

// The camera, lights and object of one frame, as `stylrun --export-view` writes them.
struct View {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};  // already turned into OpenGL's conventions (see read_view)
  glm::vec4 view_uniform{0.0f};
  glm::vec4 object{0.0f, 0.0f, 0.0f, 1.0f};  // centre, 1 / radius
  glm::vec4 shadow_sphere{0.0f, 0.0f, 0.0f, 1.0f};  // what shadow maps cover: `object`, a scene's sphere in a scene
  std::map<std::string, glm::vec4> lights;  // view-space direction toward the light, intensity
  std::map<std::string, glm::vec3> world_lights;  // the same directions in world (= model) space
};

View read_view(const std::filesystem::path& path);

class StyleRunner {
 public:
  StyleRunner(const std::filesystem::path& manifest, int width, int height);
  ~StyleRunner();
  StyleRunner(const StyleRunner&) = delete;
  StyleRunner& operator=(const StyleRunner&) = delete;

  // Straight RGBA floats, row 0 at the top (as stylrun's images).
  std::vector<float> render(const GlMesh& mesh, const View& view);

 private:
  struct Pass;
  GLuint texture_for(const std::string& resource) const;
  void pack_uniforms(const View& view);
  void draw(const Pass& pass, const GlMesh& mesh, const View& view);

  nlohmann::json manifest_;
  int width_, height_;
  bool forward_ = false;
  GLuint ubo_ = 0, atlas_ = 0, empty_vao_ = 0;
  std::vector<unsigned char> uniform_bytes_;
  std::vector<Pass> passes_;  // the client's G-buffer passes (deferred) first, then the manifest's
};

}  // namespace stylgl
