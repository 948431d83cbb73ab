#include "style_runner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "stylc/image_io.h"

namespace stylgl {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The client's vertex stage for every mesh pass: the varyings of docs/forward.md, by name (GL
// matches them so), and the G-buffer's inputs for its own G-buffer pass.
constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in float in_mean_curvature;
uniform mat4 stylgl_view_projection;
uniform mat4 stylgl_view;
out vec3 stylc_normal;
out vec4 stylc_tangent;
out vec3 stylc_model_position;
out vec3 stylc_view_position;
out float stylc_mean_curvature;
void main() {
  gl_Position = stylgl_view_projection * vec4(in_position, 1.0);
  stylc_normal = mat3(stylgl_view) * in_normal;
  stylc_tangent = vec4(mat3(stylgl_view) * in_tangent.xyz, in_tangent.w);
  stylc_model_position = in_position;
  stylc_view_position = (stylgl_view * vec4(in_position, 1.0)).xyz;
  stylc_mean_curvature = in_mean_curvature;
}
)";

constexpr const char* kFullscreenVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// The deferred G-buffer an engine renders for the manifest's "gbuffer" (docs/manifest.md): one
// output per channel, in the manifest's conventions.
std::string gbuffer_fragment(const std::vector<std::string>& channels) {
  std::string s = "#version 330 core\nin vec3 stylc_normal;\nin vec4 stylc_tangent;\nin vec3 stylc_model_position;\n"
                  "in vec3 stylc_view_position;\nin float stylc_mean_curvature;\n";
  std::string body;
  for (size_t i = 0; i < channels.size(); ++i) {
    const std::string& c = channels[i];
    const bool scalar = c == "depth" || c == "back_depth" || c == "mean_curvature";
    s += "layout(location = " + std::to_string(i) + ") out " + (scalar ? "float" : "vec4") + " out_" + c + ";\n";
    if (c == "normal") body += "  out_normal = vec4(unit_or(stylc_normal, vec3(0.0, 0.0, 1.0)), 1.0);\n";
    else if (c == "tangent") body += "  out_tangent = vec4(unit_or(stylc_tangent.xyz, vec3(1.0, 0.0, 0.0)), 1.0);\n";
    else if (c == "position") body += "  out_position = vec4(stylc_model_position, 1.0);\n";
    else if (c == "mean_curvature") body += "  out_mean_curvature = stylc_mean_curvature;\n";
    else body += "  out_" + c + " = -stylc_view_position.z;\n";
  }
  return s + "vec3 unit_or(vec3 v, vec3 f) { float l = length(v); return l > 1e-20 ? v / l : f; }\nvoid main() {\n" + body + "}\n";
}

GLuint compile(GLenum stage, const std::string& source, const std::string& what) {
  const GLuint s = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(what + " does not compile:\n" + log);
  }
  return s;
}

GLuint link(const std::string& vertex, const std::string& fragment, const std::string& what) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vertex, what + " (vertex)"), f = compile(GL_FRAGMENT_SHADER, fragment, what);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(what + " does not link:\n" + log);
  }
  return p;
}

struct Format {
  GLint internal;
  GLenum format, type;
};

Format gl_format(const std::string& f) {
  if (f == "rgba16f") return {GL_RGBA16F, GL_RGBA, GL_FLOAT};
  if (f == "r32f") return {GL_R32F, GL_RED, GL_FLOAT};
  if (f == "rgba8_unorm") return {GL_RGBA8, GL_RGBA, GL_FLOAT};
  if (f == "rgba16_unorm") return {GL_RGBA16, GL_RGBA, GL_FLOAT};
  return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
}

GLuint texture(int w, int h, const Format& f, const float* data = nullptr) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, f.internal, w, h, 0, f.format, f.type, data);
  // The shaders texelFetch; nearest keeps float textures complete without filtering support.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The manifest's shadow_matrix (docs/manifest.md) for a light's unit world direction `l` and the
// object's bounding sphere, as an OpenGL engine fills it: row 1 negated, since OpenGL's rows go up
// (so the map keeps the faces' winding; the style pass reads the same matrix, so it finds the same
// texels).
glm::mat4 shadow_matrix(const glm::vec3& l, const glm::vec4& object) {
  const glm::vec3 c(object), up = std::abs(l.y) > std::cos(glm::radians(0.1f)) ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 x = glm::normalize(glm::cross(up, l)), y = glm::cross(x, l);
  const float r = 1.0f / object.w;
  glm::mat4 m(0.0f);  // m[column][row]
  const glm::vec4 rows[3] = {{x / r, -glm::dot(x, c) / r}, {-y / r, glm::dot(y, c) / r},
                             {-l / (2 * r), glm::dot(l, c) / (2 * r) + 0.5f}};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = rows[row][col];
  m[3][3] = 1.0f;
  return m;
}

glm::mat4 row_major(const json& rows) {
  glm::mat4 m(1.0f);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows.at(r).at(c).get<float>();
  return m;
}

}  // namespace

struct StyleRunner::Pass {
  std::string name;
  bool mesh = false, back_faces = false, half = false;
  std::string light;      // a shadow pass's light: drawn from there into a map of its own size
  int fixed_size[2] = {0, 0};
  GLuint program = 0, fbo = 0, depth = 0;
  int width = 0, height = 0;
  std::vector<std::pair<std::string, GLuint>> outputs;  // name, texture
  std::vector<std::pair<GLint, std::string>> textures;  // unit, resource
  GLint view_projection = -1, view = -1;
};

View read_view(const fs::path& path) {
  const json j = json::parse(read_text(path));
  View v;
  v.view = row_major(j.at("view_matrix"));
  // stylrun's projection is Vulkan's: y flipped, depth in [0, 1]. OpenGL wants y up and clip
  // depth in [-w, w]: z' = 2 z - w. The same pixels come out, row 0 at the bottom.
  glm::mat4 to_gl(1.0f);
  to_gl[1][1] = -1.0f;
  to_gl[2][2] = 2.0f;
  to_gl[3][2] = -1.0f;
  v.projection = to_gl * row_major(j.at("projection_matrix"));
  const json& u = j.at("view_uniform");
  v.view_uniform = {u[0].get<float>(), u[1].get<float>(), u[2].get<float>(), u[3].get<float>()};
  const json& c = j.at("object").at("center");
  v.object = {c[0].get<float>(), c[1].get<float>(), c[2].get<float>(), 1.0f / j.at("object").at("radius").get<float>()};
  v.shadow_sphere = v.object;
  if (j.contains("lights"))
    for (const auto& [name, l] : j.at("lights").items()) {
      const json& d = l.at("view_direction");
      v.lights[name] = {d[0].get<float>(), d[1].get<float>(), d[2].get<float>(), l.at("intensity").get<float>()};
      // Back to world space (the view matrix is a rotation and a translation) for shadow maps.
      v.world_lights[name] = glm::normalize(glm::transpose(glm::mat3(v.view)) * glm::vec3(v.lights[name]));
    }
  return v;
}

StyleRunner::StyleRunner(const fs::path& manifest_path, int width, int height) : width_(width), height_(height) {
  manifest_ = json::parse(read_text(manifest_path));
  const fs::path dir = manifest_path.parent_path();
  forward_ = manifest_.value("mode", "deferred") == "forward";
  glGenVertexArrays(1, &empty_vao_);
  if (!manifest_.at("uniforms").is_null()) {
    uniform_bytes_.assign(manifest_["uniforms"]["size"].get<size_t>(), 0);
    glGenBuffers(1, &ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo_);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(uniform_bytes_.size()), nullptr, GL_DYNAMIC_DRAW);
  }
  if (!manifest_.at("atlas").is_null()) {
    const json& a = manifest_["atlas"];
    std::string error;
    auto pixels = stylc::image::read((dir / a["file"].get<std::string>()).string(), size_t{1} << 30, error);
    if (!pixels || pixels->info.channels != 4) throw std::runtime_error("atlas: " + error);
    // Row 0 of the file is the texture's row 0: the shaders texelFetch row r for map row r.
    atlas_ = texture(pixels->info.width, pixels->info.height, gl_format(a["texel_format"]), pixels->data.data());
  }
  auto make_outputs = [&](Pass& p, const std::vector<std::pair<std::string, std::string>>& outs) {
    p.width = p.fixed_size[0] ? p.fixed_size[0] : p.half ? (width_ + 1) / 2 : width_;
    p.height = p.fixed_size[1] ? p.fixed_size[1] : p.half ? (height_ + 1) / 2 : height_;
    glGenFramebuffers(1, &p.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, p.fbo);
    std::vector<GLenum> draw;
    for (const auto& [name, format] : outs) {
      const GLuint t = texture(p.width, p.height, gl_format(format));
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(draw.size()), GL_TEXTURE_2D, t, 0);
      draw.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(draw.size()));
      p.outputs.emplace_back(name, t);
    }
    glDrawBuffers(static_cast<GLsizei>(draw.size()), draw.data());
    if (p.mesh) {
      glGenRenderbuffers(1, &p.depth);
      glBindRenderbuffer(GL_RENDERBUFFER, p.depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, p.width, p.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, p.depth);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("pass '" + p.name + "': incomplete framebuffer");
  };
  auto mesh_uniforms = [](Pass& p) {
    p.view_projection = glGetUniformLocation(p.program, "stylgl_view_projection");
    p.view = glGetUniformLocation(p.program, "stylgl_view");
  };
  // Deferred: the engine's G-buffer, front faces, then the farthest back faces.
  if (!forward_) {
    std::vector<std::string> front, back;
    for (const auto& c : manifest_.at("gbuffer")) (c == "back_depth" ? back : front).push_back(c);
    for (const auto* channels : {&front, &back}) {
      if (channels->empty()) continue;
      Pass p;
      p.name = channels == &back ? "gbuffer (back faces)" : "gbuffer";
      p.mesh = true;
      p.back_faces = channels == &back;
      p.program = link(kMeshVertex, gbuffer_fragment(*channels), p.name);
      mesh_uniforms(p);
      std::vector<std::pair<std::string, std::string>> outs;
      for (const std::string& c : *channels)
        outs.emplace_back("gbuffer:" + c, c == "normal" || c == "tangent" ? "rgba16f" : c == "position" ? "rgba32f" : "r32f");
      make_outputs(p, outs);
      passes_.push_back(std::move(p));
    }
  }
  for (const json& mp : manifest_.at("passes")) {
    Pass p;
    p.name = mp["name"];
    p.mesh = mp["kind"] == "mesh";
    p.half = mp.value("resolution", "full") == "half";
    p.back_faces = p.mesh && mp["raster"]["cull"] == "front";
    if (mp["role"] == "shadow") {
      p.light = mp["light"];
      p.fixed_size[0] = mp["size"][0];
      p.fixed_size[1] = mp["size"][1];
    }
    const std::string source = read_text(dir / mp["shader"].get<std::string>());
    p.program = link(p.mesh ? kMeshVertex : kFullscreenVertex, source, "pass '" + p.name + "'");
    if (p.mesh) mesh_uniforms(p);
    glUseProgram(p.program);
    // The binding table (docs/targets.md): block binding points and texture units, by name.
    for (const json& b : manifest_.at("bindings")) {
      if (b["pass"] != mp["name"]) continue;
      if (b["type"] == "uniform_buffer") {
        const GLuint index = glGetUniformBlockIndex(p.program, manifest_["uniforms"]["block"].get<std::string>().c_str());
        if (index != GL_INVALID_INDEX) glUniformBlockBinding(p.program, index, b["binding_point"].get<GLuint>());
      } else {
        const GLint location = glGetUniformLocation(p.program, b["name"].get<std::string>().c_str());
        if (location >= 0) glUniform1i(location, b["unit"].get<GLint>());
        p.textures.emplace_back(b["unit"].get<GLint>(), b["resource"].get<std::string>());
      }
    }
    std::vector<std::pair<std::string, std::string>> outs;
    for (const json& o : mp["outputs"]) {
      // A surface pass writes G-buffer channels, which the passes after it read as gbuffer:NAME.
      const std::string format = o["format"] == "rgba8_unorm" ? "rgba32f" : o["format"].get<std::string>();
      outs.emplace_back((mp["role"] == "surface" ? "gbuffer:" : "pass:") + o["name"].get<std::string>(), format);
    }
    make_outputs(p, outs);
    passes_.push_back(std::move(p));
  }
}

StyleRunner::~StyleRunner() {
  for (Pass& p : passes_) {
    glDeleteProgram(p.program);
    glDeleteFramebuffers(1, &p.fbo);
    if (p.depth) glDeleteRenderbuffers(1, &p.depth);
    for (auto& [name, t] : p.outputs) glDeleteTextures(1, &t);
  }
  if (atlas_) glDeleteTextures(1, &atlas_);
  if (ubo_) glDeleteBuffers(1, &ubo_);
  glDeleteVertexArrays(1, &empty_vao_);
}

GLuint StyleRunner::texture_for(const std::string& resource) const {
  if (resource == "atlas") return atlas_;
  for (const Pass& p : passes_)
    for (const auto& [name, t] : p.outputs)
      if (name == resource) return t;
  throw std::runtime_error("no pass writes \"" + resource + "\"");
}

// std140 bytes at the manifest's offsets, each member from its semantic.
void StyleRunner::pack_uniforms(const View& view) {
  if (!ubo_) return;
  for (const json& m : manifest_["uniforms"]["members"]) {
    float v[16] = {0};
    const std::string semantic = m["semantic"];
    glm::vec4 value(0.0f);
    if (semantic == "shadow_matrix") {
      const glm::mat4 s = shadow_matrix(view.world_lights.at(m["light"].get<std::string>()), view.shadow_sphere);
      std::memcpy(v, &s[0][0], sizeof v);  // column-major, std140's mat4
    } else if (semantic == "light") value = view.lights.at(m["light"].get<std::string>());
    else if (semantic == "view") value = view.view_uniform;
    else if (semantic == "object") value = view.object;
    else if (semantic == "viewport") value = {static_cast<float>(width_), static_cast<float>(height_), 0.0f, 0.0f};
    else value.x = m["default"].get<float>();
    if (semantic != "shadow_matrix") std::memcpy(v, &value, sizeof value);
    const size_t offset = m["offset"], size = m["size"];
    if (offset + size > uniform_bytes_.size() || size > sizeof v) throw std::runtime_error("a uniform member outside the block");
    std::memcpy(uniform_bytes_.data() + offset, v, size);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, ubo_);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(uniform_bytes_.size()), uniform_bytes_.data());
  for (const json& b : manifest_.at("bindings"))
    if (b["type"] == "uniform_buffer") glBindBufferBase(GL_UNIFORM_BUFFER, b["binding_point"].get<GLuint>(), ubo_);
}

void StyleRunner::draw(const Pass& p, const GlMesh& mesh, const View& view) {
  glBindFramebuffer(GL_FRAMEBUFFER, p.fbo);
  glViewport(0, 0, p.width, p.height);
  glClearColor(0, 0, 0, 0);
  glClearDepth(p.back_faces ? 0.0 : 1.0);
  glClear(GL_COLOR_BUFFER_BIT | (p.mesh ? GL_DEPTH_BUFFER_BIT : 0));
  glUseProgram(p.program);
  for (const auto& [unit, resource] : p.textures) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, texture_for(resource));
  }
  if (p.mesh) {
    // A shadow pass draws the mesh from its light: the matrix of its uniform as the transform.
    const glm::mat4 transform = p.light.empty() ? view.projection * view.view : shadow_matrix(view.world_lights.at(p.light), view.shadow_sphere);
    const glm::mat4 eye = p.light.empty() ? view.view : glm::mat4(1.0f);
    glUniformMatrix4fv(p.view_projection, 1, GL_FALSE, &transform[0][0]);
    glUniformMatrix4fv(p.view, 1, GL_FALSE, &eye[0][0]);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(p.back_faces ? GL_GREATER : GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(p.back_faces ? GL_FRONT : GL_BACK);
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  } else {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
}

std::vector<float> StyleRunner::render(const GlMesh& mesh, const View& view) {
  pack_uniforms(view);
  for (const Pass& p : passes_) draw(p, mesh, view);
  const Pass& last = passes_.back();
  std::vector<float> rows(static_cast<size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, last.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error("OpenGL error 0x" + std::to_string(e));
  // OpenGL's row 0 is the bottom one.
  std::vector<float> out(rows.size());
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row), row, out.begin() + static_cast<std::ptrdiff_t>(y * row));
  return out;
}

}  // namespace stylgl
