#include "stylfit/sample.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "stylc/image_io.h"

namespace stylfit {
namespace {

using nlohmann::json;

// "line:col" of a byte offset, for nlohmann's parse errors (which give the byte only).
std::string line_col(const std::string& text, size_t byte) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col > 1 ? col - 1 : 1);
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw InputError((file.empty() ? std::string("<view>") : file) + ": error: " + what);
}

const json& field(const json& j, const char* key, const std::string& file, const std::string& where = "") {
  if (!j.is_object() || !j.contains(key)) fail(file, "missing field '" + where + key + "'");
  return j.at(key);
}

double number(const json& j, const std::string& file, const std::string& what) {
  if (!j.is_number()) fail(file, "'" + what + "' must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(file, "'" + what + "' must be finite");
  return v;
}

template <int N>
std::array<double, N> vector_of(const json& j, const std::string& file, const std::string& what) {
  if (!j.is_array() || j.size() != N) fail(file, "'" + what + "' must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> v{};
  for (int i = 0; i < N; ++i) v[i] = number(j[i], file, what);
  return v;
}

}  // namespace

bool is_identifier(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(name[0])) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9') || c == '-'; });
}

SampleView parse_view_json(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line L, column C: ";
    // keep its reason, locate it ourselves in the compiler's form.
    std::string why = e.what();
    if (const auto colon = why.find(": ", why.find("parse error")); colon != std::string::npos) why = why.substr(colon + 2);
    throw InputError(file + ":" + line_col(text, e.byte) + ": error: malformed JSON: " + why);
  }
  if (!j.is_object()) fail(file, "a view must be a JSON object (the view.json of stylrun --debug-views)");
  SampleView v;
  v.file = file;
  const json& rows = field(j, "view_matrix", file);
  if (!rows.is_array() || rows.size() != 4) fail(file, "'view_matrix' must be 4 rows of 4 numbers");
  for (int r = 0; r < 4; ++r) {
    const auto row = vector_of<4>(rows[r], file, "view_matrix");
    for (int c = 0; c < 4; ++c) v.view[c][r] = static_cast<float>(row[c]);  // row-major in the file
  }
  const auto eye = vector_of<3>(field(j, "eye", file), file, "eye");
  const auto target = vector_of<3>(field(j, "target", file), file, "target");
  v.eye = {eye[0], eye[1], eye[2]};
  v.target = {target[0], target[1], target[2]};
  v.fov_y_deg = static_cast<float>(number(field(j, "fov_y_degrees", file), file, "fov_y_degrees"));
  if (!(v.fov_y_deg > 0 && v.fov_y_deg < 180)) fail(file, "'fov_y_degrees' must lie strictly between 0 and 180");
  const auto vu = vector_of<4>(field(j, "view_uniform", file), file, "view_uniform");
  v.view_uniform = {vu[0], vu[1], vu[2], vu[3]};
  if (!(v.view_uniform.x > 0 && v.view_uniform.y > 0)) fail(file, "'view_uniform' must start with two positive numbers");
  if (v.view_uniform.z != 0) fail(file, "an orthographic view ('view_uniform'[2] != 0) is not supported");
  const json& object = field(j, "object", file);
  const auto centre = vector_of<3>(field(object, "center", file, "object."), file, "object.center");
  v.object_center = {centre[0], centre[1], centre[2]};
  v.object_radius = static_cast<float>(number(field(object, "radius", file, "object."), file, "object.radius"));
  if (!(v.object_radius > 0)) fail(file, "'object.radius' must be positive");
  if (glm::length(v.eye - v.target) <= 0) fail(file, "'eye' and 'target' must differ");
  if (j.contains("lights")) {
    const json& lights = j.at("lights");
    if (!lights.is_object()) fail(file, "'lights' must be an object, light name to its view direction");
    if (lights.size() > 16) fail(file, "more than 16 lights (the style format's limit)");
    for (const auto& [name, l] : lights.items()) {
      // The name goes into the generated style: only identifiers, as the format requires.
      if (!is_identifier(name))
        fail(file, "light name '" + json(name).dump() + "' is not an identifier (a letter or '_', then letters, digits, '_' or '-'; at most 64)");
      SampleLight s;
      s.name = name;
      const auto d = vector_of<3>(field(l, "view_direction", file, "lights." + name + "."), file, "lights." + name + ".view_direction");
      s.view_direction = {d[0], d[1], d[2]};
      if (!(glm::length(s.view_direction) > 1e-6f)) fail(file, "light '" + name + "': 'view_direction' must be non-zero");
      s.view_direction = glm::normalize(s.view_direction);
      if (l.contains("intensity")) s.intensity = static_cast<float>(number(l.at("intensity"), file, "lights." + name + ".intensity"));
      if (!(s.intensity >= 0)) fail(file, "light '" + name + "': 'intensity' must be >= 0");
      v.lights.push_back(s);
    }
  }
  std::sort(v.lights.begin(), v.lights.end(), [](const SampleLight& a, const SampleLight& b) { return a.name < b.name; });
  return v;
}

SampleView read_view_json(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path.string(), "no such file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail(path.string(), "cannot read: " + ec.message());
  if (size > kMaxViewJsonBytes) fail(path.string(), "larger than 1 MiB: not a view.json");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) fail(path.string(), "cannot read");
  return parse_view_json(text.str(), path.string());
}

SampleView view_from_frame(const stylrun::FrameUniforms& frame) {
  SampleView v;
  v.view = frame.camera.view;
  v.eye = frame.camera.eye;
  v.target = frame.camera.target;
  v.fov_y_deg = glm::degrees(frame.camera.fov_y);
  v.view_uniform = frame.view;
  v.object_center = {frame.object.x, frame.object.y, frame.object.z};
  v.object_radius = 1.0f / frame.object.w;
  for (const auto& [name, l] : frame.lights) v.lights.push_back({name, glm::normalize(glm::vec3(l)), l.w});
  return v;
}

Sample load_sample(const std::filesystem::path& view_json, const std::filesystem::path& painting) {
  Sample s;
  s.view = read_view_json(view_json);
  s.painting_file = painting.string();
  const std::string file = painting.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(painting, ec)) fail(file, "no such file");
  std::string error;
  const auto info = stylc::image::probe(file, error);
  if (!info) fail(file, "cannot read the painting: " + error);
  if (info->width < 1 || info->height < 1) fail(file, "the painting is empty");
  if (static_cast<uint32_t>(info->width) > kMaxImageSide || static_cast<uint32_t>(info->height) > kMaxImageSide)
    fail(file, "the painting is " + std::to_string(info->width) + "x" + std::to_string(info->height) +
                   ", larger than stylfit's limit of " + std::to_string(kMaxImageSide) + " a side");
  if (info->channels != 3 && info->channels != 4)
    fail(file, "the painting has " + std::to_string(info->channels) + " channels; give RGB or RGBA (alpha: the painted mask)");
  // The view's aspect is tan(fov_x/2) / tan(fov_y/2): a painting of another shape is not of this view.
  const float aspect = static_cast<float>(info->width) / static_cast<float>(info->height);
  if (std::abs(aspect / s.view.aspect() - 1) > 0.01f) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the painting is %dx%d (aspect %.4f) but the view %s has aspect %.4f", info->width,
                  info->height, aspect, view_json.string().c_str(), s.view.aspect());
    fail(file, buf);
  }
  // The debug-views folder beside view.json holds the G-buffer at the view's size: where it is
  // there, the painting must have that size exactly.
  const auto normal = view_json.parent_path() / "gbuffer_normal.png";
  if (std::filesystem::is_regular_file(normal, ec)) {
    if (const auto g = stylc::image::probe(normal.string(), error); g && (g->width != info->width || g->height != info->height))
      fail(file, "the painting is " + std::to_string(info->width) + "x" + std::to_string(info->height) + " but its view (" +
                     normal.string() + ") was rendered at " + std::to_string(g->width) + "x" + std::to_string(g->height));
  }
  const auto pixels = stylc::image::read(file, size_t{kMaxImageSide} * kMaxImageSide * 4 * sizeof(float), error);
  if (!pixels) fail(file, "cannot read the painting: " + error);
  stylrun::FloatImage img(static_cast<uint32_t>(info->width), static_cast<uint32_t>(info->height), 4, 1.0f);
  const int c = pixels->info.channels;
  size_t painted = 0;
  for (size_t p = 0; p < size_t{img.width} * img.height; ++p) {
    for (int k = 0; k < c; ++k) {
      float v = pixels->data[p * c + k];
      if (!std::isfinite(v)) fail(file, "the painting holds NaN or infinite values");
      img.pixels[p * 4 + k] = std::clamp(v, 0.0f, 1.0f);
    }
    painted += img.pixels[p * 4 + 3] > 0.5f;
  }
  if (painted == 0) fail(file, "no painted pixels (alpha > 0.5 nowhere)");
  s.painting = std::move(img);
  return s;
}

void check_samples(const std::vector<Sample>& samples) {
  if (samples.empty()) throw InputError("stylfit: error: no --sample given");
  if (samples.size() > kMaxSamples)
    throw InputError("stylfit: error: " + std::to_string(samples.size()) + " samples, more than the limit of " +
                     std::to_string(kMaxSamples));
  const auto names = [](const SampleView& v) {
    std::vector<std::string> n;
    for (const auto& l : v.lights) n.push_back(l.name);
    return n;
  };
  const auto first = names(samples[0].view);
  for (size_t i = 1; i < samples.size(); ++i) {
    const auto these = names(samples[i].view);
    if (these == first) continue;
    std::string a, b;
    for (const auto& n : first) a += (a.empty() ? "" : ", ") + n;
    for (const auto& n : these) b += (b.empty() ? "" : ", ") + n;
    fail(samples[i].view.file, "its lights are {" + b + "} but " + samples[0].view.file + " has {" + a +
                                   "}: every sample must name the same lights");
  }
}

stylrun::ViewSettings view_settings(const SampleView& view, const stylrun::BoundingSphere& bounds) {
  // stylrun's orbit camera always looks at the bounding sphere's centre: a view of another mesh
  // (or another framing of it) cannot be drawn again.
  const float tol = 1e-3f * std::max(bounds.radius, 1e-6f);
  if (glm::length(view.target - bounds.center) > tol || std::abs(view.object_radius - bounds.radius) > tol)
    fail(view.file, "this view was not rendered of this mesh (its bounding sphere or target differs from the mesh's)");
  stylrun::ViewSettings s;
  const glm::vec3 d = view.eye - view.target;
  const float dist = glm::length(d);
  const glm::vec3 toward = d / dist;
  s.orbit.distance = dist;
  s.orbit.elevation_deg = glm::degrees(std::asin(std::clamp(toward.y, -1.0f, 1.0f)));
  s.orbit.azimuth_deg = glm::degrees(std::atan2(toward.x, toward.z));
  s.orbit.fov_y_deg = view.fov_y_deg;
  for (const auto& l : view.lights) s.light_overrides[l.name] = world_direction(view, l.view_direction);
  return s;
}

glm::vec3 world_direction(const SampleView& view, const glm::vec3& d) {
  // The view matrix's rotation is orthonormal: its transpose takes view space back to world.
  const glm::mat3 r(view.view);
  return glm::normalize(glm::transpose(r) * d);
}

}  // namespace stylfit
