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

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A number at `path` (the field's JSON path, e.g. lights.key.view_direction[0]): finite and in
// [lo, hi], checked in double before anything narrows it to float.
double number(const json& j, const std::string& file, const std::string& path, double lo, double hi) {
  if (!j.is_number()) fail(file, "'" + path + "' must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(file, "'" + path + "' must be finite");
  if (!(v >= lo && v <= hi)) fail(file, "'" + path + "' is " + num(v) + ", outside [" + num(lo) + ", " + num(hi) + "]");
  return v;
}

template <int N>
glm::vec<N, double> vector_of(const json& j, const std::string& file, const std::string& path, double bound) {
  if (!j.is_array() || j.size() != N) fail(file, "'" + path + "' must be an array of " + std::to_string(N) + " numbers");
  glm::vec<N, double> v{};
  for (int i = 0; i < N; ++i) v[i] = number(j[i], file, path + "[" + std::to_string(i) + "]", -bound, bound);
  return v;
}

// The orbit camera's limits (stylrun/camera.h: float precision), and room for any real light.
constexpr double kMaxExtent = 1e12, kMinRadius = 1e-9, kMaxLightValue = 1e6;
// How far view_matrix may be from the orbit camera that eye and target give: float rounding of
// stylrun's lookAt is about 1e-7.
constexpr double kMatrixTolerance = 1e-4;

// view_matrix must be the orbit camera's at eye and target: a rotation (no scale, no mirror, no
// roll about the view direction) that looks from eye to target, and puts eye at the origin.
// stylfit draws the view again from eye and target, and turns the lights to world space with the
// matrix: were they to disagree, the fitted style's lights would point elsewhere.
void check_view_matrix(const glm::dmat4& m, const glm::dvec3& eye, const glm::dvec3& target, const std::string& file) {
  const auto row = [&](int r) { return glm::dvec3(m[0][r], m[1][r], m[2][r]); };
  const std::string tol = ", beyond the tolerance of " + num(kMatrixTolerance);
  for (int c = 0; c < 4; ++c)
    if (std::abs(m[c][3] - (c == 3 ? 1 : 0)) > kMatrixTolerance)
      fail(file, "'view_matrix[3]' must be [0, 0, 0, 1]" + tol + ": a view matrix is a rotation and a translation");
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q)
      if (std::abs(glm::dot(row(r), row(q)) - (r == q ? 1 : 0)) > kMatrixTolerance)
        fail(file, "'view_matrix' rows 0 to 2 are not orthonormal" + tol + ": it scales or shears, not a camera's rotation");
  if (glm::dot(glm::cross(row(0), row(1)), row(2)) < 0) fail(file, "'view_matrix' mirrors (its determinant is negative)");
  const double distance = glm::length(eye - target);
  const glm::dvec3 back = (eye - target) / distance;
  if (glm::length(row(2) - back) > kMatrixTolerance)
    fail(file, "'view_matrix' looks along another direction than from 'eye' to 'target': " +
                   num(glm::degrees(std::acos(std::clamp(glm::dot(row(2), back), -1.0, 1.0)))) + " degrees apart" + tol);
  if (std::abs(row(0).y) > kMatrixTolerance || row(1).y < -kMatrixTolerance)
    fail(file, "'view_matrix' is rolled about the view direction (its x axis is not level, or it is upside down)" + tol +
                   ": stylrun's orbit camera never is");
  const glm::dvec3 at = glm::dvec3(m * glm::dvec4(eye, 1.0));
  if (glm::length(at) > kMatrixTolerance * distance + 1e-6 * glm::length(eye))
    fail(file, "'view_matrix' puts 'eye' " + num(glm::length(at)) + " from the origin, not at it" + tol +
                   " of the distance to 'target'");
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
  } catch (const json::out_of_range& e) {
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'": no byte offset, so the
    // number is located by its first occurrence.
    const std::string why = e.what();
    const size_t open = why.find('\''), close = why.rfind('\'');
    const std::string token = open < close ? why.substr(open + 1, close - open - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    throw InputError(file + (at != std::string::npos ? ":" + line_col(text, at + 1) : "") + ": error: the number " +
                     (token.empty() ? why : token) + " is too large for a double");
  }
  if (!j.is_object()) fail(file, "a view must be a JSON object (the view.json of stylrun --debug-views)");
  SampleView v;
  v.file = file;
  const json& rows = field(j, "view_matrix", file);
  if (!rows.is_array() || rows.size() != 4) fail(file, "'view_matrix' must be 4 rows of 4 numbers");
  glm::dmat4 view(1.0);
  for (int r = 0; r < 4; ++r) {
    const glm::dvec4 row = vector_of<4>(rows[r], file, "view_matrix[" + std::to_string(r) + "]", 10 * kMaxExtent);
    for (int c = 0; c < 4; ++c) view[c][r] = row[c];  // row-major in the file
  }
  const glm::dvec3 eye = vector_of<3>(field(j, "eye", file), file, "eye", kMaxExtent);
  const glm::dvec3 target = vector_of<3>(field(j, "target", file), file, "target", kMaxExtent);
  const double distance = glm::length(eye - target);
  if (!(distance >= kMinRadius && distance >= 1e-6 * std::max(glm::length(eye), glm::length(target))))
    fail(file, "'eye' and 'target' must differ (by at least 1e-9, and 1e-6 of their distance from the origin)");
  if (distance > kMaxExtent) fail(file, "'eye' is " + num(distance) + " from 'target', more than " + num(kMaxExtent));
  check_view_matrix(view, eye, target, file);
  v.view = glm::mat4(view);
  v.eye = glm::vec3(eye);
  v.target = glm::vec3(target);
  const double fov = number(field(j, "fov_y_degrees", file), file, "fov_y_degrees", 0.01, 179);
  v.fov_y_deg = static_cast<float>(fov);
  const glm::dvec4 vu = vector_of<4>(field(j, "view_uniform", file), file, "view_uniform", kMaxExtent);
  // (tan(fov/2) * aspect, tan(fov/2), 0, 0): the candidates' view rays; the G-buffer is drawn with fov_y_degrees.
  if (std::abs(vu.y / std::tan(glm::radians(fov) / 2) - 1) > 1e-3)
    fail(file, "'view_uniform[1]' is " + num(vu.y) + " but 'fov_y_degrees' " + num(fov) + " makes it tan(fov/2) = " +
                   num(std::tan(glm::radians(fov) / 2)) + " (within 1e-3 of it)");
  if (!(vu.x >= vu.y / 16384 && vu.x <= vu.y * 16384))
    fail(file, "'view_uniform[0]' is " + num(vu.x) + ": the aspect ratio view_uniform[0] / view_uniform[1] must lie in [1/16384, 16384]");
  if (vu.z != 0) fail(file, "an orthographic view ('view_uniform[2]' != 0) is not supported");
  v.view_uniform = glm::vec4(vu);
  const json& object = field(j, "object", file);
  const glm::dvec3 centre = vector_of<3>(field(object, "center", file, "object."), file, "object.center", kMaxExtent);
  const double radius = number(field(object, "radius", file, "object."), file, "object.radius", kMinRadius, kMaxExtent);
  if (radius < 1e-7 * glm::length(centre))
    fail(file, "'object.radius' is " + num(radius) + ", less than 1e-7 of the centre's distance from the origin (float precision)");
  v.object_center = glm::vec3(centre);
  v.object_radius = static_cast<float>(radius);
  if (j.contains("lights")) {
    const json& lights = j.at("lights");
    if (!lights.is_object()) fail(file, "'lights' must be an object, light name to its view direction");
    if (lights.size() > 16) fail(file, "more than 16 lights (the style format's limit)");
    for (const auto& [name, l] : lights.items()) {
      // The name goes into the generated style: only identifiers, as the format requires.
      if (!is_identifier(name))
        fail(file, "light name '" + json(name).dump(-1, ' ', false, json::error_handler_t::replace) +
                       "' is not an identifier (a letter or '_', then letters, digits, '_' or '-'; at most 64)");
      const std::string at = "lights." + name + ".";
      SampleLight s;
      s.name = name;
      const glm::dvec3 d = vector_of<3>(field(l, "view_direction", file, at), file, at + "view_direction", kMaxLightValue);
      if (!(glm::length(d) > 1e-6)) fail(file, "light '" + name + "': 'view_direction' must be non-zero");
      s.view_direction = glm::vec3(glm::normalize(d));
      if (l.contains("intensity")) s.intensity = static_cast<float>(number(l.at("intensity"), file, at + "intensity", 0, kMaxLightValue));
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
  // The angles from the matrix's rows, toward the eye and up (the orbit camera's up is the derivative of
  // the former by elevation): unlike eye - target, they keep the azimuth looking straight down or up.
  const glm::vec3 toward(view.view[0][2], view.view[1][2], view.view[2][2]), up(view.view[0][1], view.view[1][1], view.view[2][1]);
  const float el = std::atan2(toward.y, up.y);
  s.orbit.distance = glm::length(view.eye - view.target);
  s.orbit.elevation_deg = glm::degrees(el);
  s.orbit.azimuth_deg = glm::degrees(std::atan2(std::cos(el) * toward.x - std::sin(el) * up.x, std::cos(el) * toward.z - std::sin(el) * up.z));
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
