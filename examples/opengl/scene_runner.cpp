#include "scene_runner.h"

#include <epoxy/gl.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "style_runner.h"

namespace stylgl {
namespace {
using json = nlohmann::json;

constexpr const char* kObjectVertex = R"(#version 330 core
layout(location = 0) in vec3 in_position;
uniform mat4 stylgl_view_projection;
void main() { gl_Position = stylgl_view_projection * vec4(in_position, 1.0); }
)";
// The triangle's index + 1 (exact in a float up to 2^24 triangles); 0 is the background.
constexpr const char* kObjectFragment = R"(#version 330 core
layout(location = 0) out float out_triangle;
void main() { out_triangle = float(gl_PrimitiveID + 1); }
)";

GLuint stage(GLenum type, const char* text) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("the object pass does not compile");
  return s;
}

// Each pixel's triangle + 1 (0: none), row 0 at the bottom as OpenGL reads it.
std::vector<float> triangles(const GlMesh& mesh, const View& view, int width, int height) {
  const GLuint program = glCreateProgram(), v = stage(GL_VERTEX_SHADER, kObjectVertex), f = stage(GL_FRAGMENT_SHADER, kObjectFragment);
  glAttachShader(program, v);
  glAttachShader(program, f);
  glLinkProgram(program);
  glDeleteShader(v);
  glDeleteShader(f);
  GLuint fbo = 0, color = 0, depth = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenTextures(1, &color);
  glBindTexture(GL_TEXTURE_2D, color);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(program);
  const glm::mat4 mvp = view.projection * view.view;
  glUniformMatrix4fv(glGetUniformLocation(program, "stylgl_view_projection"), 1, GL_FALSE, &mvp[0][0]);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glBindVertexArray(mesh.vao);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  std::vector<float> out(static_cast<size_t>(width) * height);
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, out.data());
  glDeleteProgram(program);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &color);
  glDeleteRenderbuffers(1, &depth);
  return out;
}

json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return json::parse(in);
}

}  // namespace

std::vector<float> render_scene(const std::filesystem::path& scene_json, const std::vector<std::string>& manifests,
                                const GlMesh& mesh, int width, int height) {
  const json scene = read_json(scene_json);
  const std::filesystem::path dir = scene_json.parent_path();
  const View frame = read_view(dir / "view.json");
  const json& styles = scene.at("styles");
  if (styles.size() != manifests.size())
    throw std::runtime_error("the scene has " + std::to_string(styles.size()) + " styles, " + std::to_string(manifests.size()) +
                             " manifests were given");
  // Each style's image of the whole frame, in its own view (the lights, its objects' sphere).
  std::vector<std::vector<float>> images(styles.size());
  for (size_t s = 0; s < styles.size(); ++s) {
    if (!styles[s].value("drawn", false)) continue;  // none of its objects on screen: never drawn
    View view = read_view(dir / styles[s].at("views").get<std::string>() / "view.json");
    view.shadow_sphere = frame.object;
    StyleRunner runner(manifests[s], width, height);
    images[s] = runner.render(mesh, view);
  }
  // Triangle -> object -> style.
  std::vector<int> style_of_triangle;
  for (const json& o : scene.at("objects")) {
    const size_t first = o.at("first_triangle"), count = o.at("triangles");
    if (style_of_triangle.size() < first + count) style_of_triangle.resize(first + count, -1);
    for (size_t t = first; t < first + count; ++t) style_of_triangle[t] = o.at("style");
  }
  const std::vector<float> tri = triangles(mesh, frame, width, height);
  std::vector<float> out(static_cast<size_t>(width) * height * 4, 0.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      const float t = tri[static_cast<size_t>(height - 1 - y) * width + x];  // GL rows go up
      int style = -1;
      if (t > 0 && static_cast<size_t>(t - 1) < style_of_triangle.size()) style = style_of_triangle[static_cast<size_t>(t - 1)];
      if (style < 0) {
        // The background: the first style drawing beyond its silhouette there (`extend`).
        for (size_t s = 0; s < images.size() && style < 0; ++s)
          if (!images[s].empty() && images[s][i * 4 + 3] > 0) style = static_cast<int>(s);
      }
      if (style >= 0 && !images[style].empty())
        for (int c = 0; c < 4; ++c) out[i * 4 + c] = images[style][i * 4 + c];
    }
  return out;
}

}  // namespace stylgl
