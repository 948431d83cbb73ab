// A small Wavefront OBJ reader: geometry only (materials, groups and smoothing groups are
// ignored; the runtime renders one surface).
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

class ObjParser {
 public:
  explicit ObjParser(std::string what) : what_(std::move(what)) {}

  void line(std::string_view text, size_t number) {
    line_ = number;
    std::istringstream in{std::string(text)};
    std::string tag;
    if (!(in >> tag) || tag[0] == '#') return;
    if (positions_.size() + normals_.size() + uvs_.size() >= 3 * kMaxMeshVertices || indices_.size() >= 3 * kMaxMeshTriangles)
      fail("the mesh is larger than " + std::to_string(kMaxMeshVertices) + " vertices or " + std::to_string(kMaxMeshTriangles) +
           " triangles");
    if (tag == "v") {
      positions_.push_back(vec3(in, "vertex position"));
    } else if (tag == "vn") {
      normals_.push_back(vec3(in, "vertex normal"));
    } else if (tag == "vt") {
      float u = number_of(in, "texture coordinate"), v = 0.0f;
      std::string rest;
      if (in >> rest) v = parse_float(rest, "texture coordinate");
      uvs_.emplace_back(u, 1.0f - v);  // OBJ's v grows upwards; mesh.h's downwards
    } else if (tag == "f") {
      face(in);
    }
    // Everything else (o, g, s, usemtl, mtllib, l, p, ...) does not affect the surface.
  }

  bool has_normals() const { return all_have_normals_ && !corners_.empty(); }

  Mesh finish() {
    Mesh mesh;
    mesh.positions.reserve(corners_.size());
    for (const auto& [key, index] : corners_by_index()) {
      const auto [v, t, n] = key;
      mesh.positions.push_back(positions_[v]);
      if (all_have_normals_) mesh.normals.push_back(normals_[n]);
      if (all_have_uvs_) mesh.uvs.push_back(uvs_[t]);
    }
    mesh.indices = std::move(indices_);
    return mesh;
  }

 private:
  using Key = std::tuple<uint32_t, uint32_t, uint32_t>;  // position, uv, normal (0-based)

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(what_ + ":" + std::to_string(line_) + ": " + message);
  }

  float parse_float(const std::string& token, const char* what) const {
    // std::from_chars is locale-independent, unlike strtof/stream extraction under LC_NUMERIC.
    float value = 0.0f;
    const char* begin = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);  // from_chars rejects '+'
    const auto [end, ec] = std::from_chars(begin, token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) fail(std::string("bad ") + what + " \"" + token + "\"");
    return value;
  }

  float number_of(std::istringstream& in, const char* what) const {
    std::string token;
    if (!(in >> token)) fail(std::string("missing ") + what + " component");
    return parse_float(token, what);
  }

  glm::vec3 vec3(std::istringstream& in, const char* what) const {
    const float x = number_of(in, what), y = number_of(in, what), z = number_of(in, what);
    return {x, y, z};
  }

  // Resolves a 1-based (or negative, relative) OBJ index against `count` elements.
  uint32_t resolve(const std::string& token, size_t count, const char* what) const {
    long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || value == 0) {
      fail(std::string("bad ") + what + " index \"" + token + "\"");
    }
    const long resolved = value > 0 ? value - 1 : static_cast<long>(count) + value;
    if (resolved < 0 || static_cast<size_t>(resolved) >= count) {
      fail(std::string(what) + " index " + token + " is out of range (" + std::to_string(count) + " defined so far)");
    }
    return static_cast<uint32_t>(resolved);
  }

  void face(std::istringstream& in) {
    std::vector<uint32_t> polygon;
    std::string corner;
    while (in >> corner) {
      // v, v/vt, v//vn or v/vt/vn
      const size_t s1 = corner.find('/');
      const size_t s2 = s1 == std::string::npos ? std::string::npos : corner.find('/', s1 + 1);
      const std::string v = corner.substr(0, s1);
      const std::string t = s1 == std::string::npos ? "" : corner.substr(s1 + 1, s2 == std::string::npos ? std::string::npos : s2 - s1 - 1);
      const std::string n = s2 == std::string::npos ? "" : corner.substr(s2 + 1);
      Key key{resolve(v, positions_.size(), "vertex"), 0, 0};
      if (t.empty()) all_have_uvs_ = false;
      else std::get<1>(key) = resolve(t, uvs_.size(), "texture coordinate");
      if (n.empty()) all_have_normals_ = false;
      else std::get<2>(key) = resolve(n, normals_.size(), "normal");
      const auto [it, inserted] = corners_.emplace(key, static_cast<uint32_t>(corners_.size()));
      polygon.push_back(it->second);
    }
    if (polygon.size() < 3) fail("a face needs at least 3 vertices");
    for (size_t i = 2; i < polygon.size(); ++i) indices_.insert(indices_.end(), {polygon[0], polygon[i - 1], polygon[i]});
  }

  // The unique corners in the order they were first seen, which is the vertex order.
  std::vector<std::pair<Key, uint32_t>> corners_by_index() const {
    std::vector<std::pair<Key, uint32_t>> ordered(corners_.size());
    for (const auto& entry : corners_) ordered[entry.second] = entry;
    return ordered;
  }

  std::string what_;
  size_t line_ = 0;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec2> uvs_;
  std::map<Key, uint32_t> corners_;
  std::vector<uint32_t> indices_;
  bool all_have_normals_ = true, all_have_uvs_ = true;
};

}  // namespace

Mesh load_obj(const std::filesystem::path& path, const MeshOptions& options) {
  const std::string what = "OBJ file " + path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(what + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(what + ": not a regular file");
  if (std::filesystem::file_size(path, ec) > (std::uintmax_t{1} << 30)) throw Error(what + ": larger than 1024 MiB");
  std::ifstream file(path);
  if (!file) throw Error(what + ": cannot open (no such file or not readable)");
  ObjParser parser(what);
  std::string text;
  for (size_t number = 1; std::getline(file, text); ++number) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    parser.line(text, number);
  }
  if (file.bad()) throw Error(what + ": read error");
  const bool had_normals = parser.has_normals();
  Mesh mesh = parser.finish();
  if (!had_normals && options.missing_normals == MissingNormals::flat) make_flat_normals(mesh);
  finish_mesh(mesh, what);
  return mesh;
}

}  // namespace stylrun
