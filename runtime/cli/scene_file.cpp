#include "scene_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "reader/yaml_reader.h"  // the compiler's located, bounded YAML reader (no compiler change)
#include "stylc/diagnostics.h"
#include "stylc/source.h"
#include "stylrun/error.h"

namespace fs = std::filesystem;

namespace stylrun::cli {
namespace {

using stylc::SNode;
using stylc::Span;

glm::vec3 toward(float az_deg, float el_deg) {
  const float a = glm::radians(az_deg), e = glm::radians(el_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

std::string material_label(const SceneObject& o) {
  if (o.material_index < 0 && o.material.empty()) return "object '" + o.name + "' (no material)";
  std::string s = "material '" + o.material + "'";
  if (o.material_index >= 0) s += " (glTF materials[" + std::to_string(o.material_index) + "])";
  return s + " of '" + o.name + "'";
}

// A style for every object: its material's binding, else the default. Style files are told apart
// by their normalised path, so two names of one file are one style.
struct Binder {
  struct Binding {
    fs::path style;
    Span where;
    bool used = false;
  };
  std::map<std::string, Binding> materials;
  std::optional<fs::path> default_style;

  // Returns the unbound objects' messages (empty: all bound).
  std::vector<std::string> bind(SceneSpec& spec) {
    std::vector<std::string> missing;
    std::map<fs::path, size_t> index;
    for (size_t k = 0; k < spec.objects.size(); ++k) {
      const SceneObject& o = spec.objects[k];
      auto it = materials.find(o.material);
      const fs::path* style = it != materials.end() ? &it->second.style
                              : default_style       ? &*default_style
                                                    : nullptr;
      if (it != materials.end()) it->second.used = true;
      if (!style) {
        missing.push_back(material_label(o) + " has no style: bind it, or give a default style");
        continue;
      }
      const fs::path key = style->lexically_normal();
      auto [at, added] = index.emplace(key, spec.styles.size());
      if (added) {
        spec.styles.push_back(style->string());
        spec.style_objects.emplace_back();
      }
      spec.style_objects[at->second].push_back(k);
    }
    return missing;
  }

  std::string materials_list(const SceneSpec& spec) const {
    std::string s;
    std::map<std::string, bool> seen;
    for (const SceneObject& o : spec.objects)
      if (!seen[o.material]) {
        seen[o.material] = true;
        s += (s.empty() ? "" : ", ") +
             (o.material.empty() ? std::string("an unnamed one") : "'" + o.material + "'");
      }
    return s.empty() ? "none" : s;
  }
};

void add_gltf(SceneSpec& spec, const fs::path& gltf, const MeshOptions& options) {
  spec.inputs.push_back(gltf);
  GltfScene scene = load_gltf_scene(gltf, options);
  for (GltfObject& g : scene.objects)
    spec.objects.push_back({g.node, g.material, g.material_index, std::move(g.mesh)});
  for (const GltfLight& l : scene.lights) spec.lights[l.name] = l.toward;
  for (std::string& w : scene.warnings) spec.warnings.push_back(gltf.string() + ": " + w);
}

void check_styles(const SceneSpec& spec, const std::string& what) {
  if (spec.objects.size() > kMaxSceneObjects)
    throw Error(what + ": the scene has " + std::to_string(spec.objects.size()) + " objects, more than the " +
                std::to_string(kMaxSceneObjects) + " stylrun draws");
  if (spec.styles.size() > kMaxSceneStyles)
    throw Error(what + ": the scene binds " + std::to_string(spec.styles.size()) +
                " style files, more than the " + std::to_string(kMaxSceneStyles) +
                " stylrun draws in one frame");
}

// The scene file, node by node, every error located and all of them reported.
class FileReader {
 public:
  FileReader(const fs::path& path, const stylc::Source& source, const MeshOptions& options)
      : dir_(path.parent_path()), source_(source), options_(options) {}

  SceneSpec read(const SNode& root) {
    if (!root.is_map()) {
      diags_.error(root.span,
                   "a scene file is a mapping (gltf:, objects:, materials:, default:, lights:), got " +
                       root.describe());
      finish();
    }
    std::map<std::string, Span> seen;
    const SNode* objects = nullptr;
    for (const auto& e : root.entries) {
      const std::string& key = e.first.scalar;
      if (!seen.emplace(key, e.first.span).second) diags_.error(e.first.span, "'" + key + "' is given twice");
      if (key == "gltf") {
        if (const std::string* s = string(e.second, "gltf")) gltf(*s, e.second.span);
      } else if (key == "objects") {
        objects = &e.second;
      } else if (key == "materials") {
        materials_span_ = e.first.span;
        materials(e.second);
      } else if (key == "default") {
        if (const std::string* s = string(e.second, "default")) binder_.default_style = dir_ / *s;
      } else if (key == "lights") {
        lights(e.second);
      } else {
        diags_.error(e.first.span, "unknown key '" + key +
                                       "' (a scene file has gltf, objects, materials, default and lights)");
      }
    }
    if (objects) read_objects(*objects);
    if (!seen.count("gltf") && !seen.count("objects"))
      diags_.error(root.span, "the scene has no gltf: and no objects:");
    finish();
    // Scene-file lights win over the glTF file's of the same name.
    for (const auto& [name, d] : file_lights_) spec_.lights[name] = d;
    const std::vector<std::string> missing = binder_.bind(spec_);
    for (const std::string& m : missing) diags_.error(materials_span_, m + " (materials: or default:)");
    for (const auto& [name, b] : binder_.materials)
      if (!b.used)
        diags_.error(b.where, "materials: '" + name + "' is no material of the scene (it has: " +
                                  binder_.materials_list(spec_) + ")");
    finish();
    check_styles(spec_, source_.path());
    return std::move(spec_);
  }

 private:
  // The diagnostics go to stderr as a style's do; the error says only that there were some.
  void finish() {
    if (!diags_.has_errors()) return;
    std::cerr << diags_.format(source_);
    throw Error("the scene file has errors");
  }

  const std::string* string(const SNode& n, const std::string& what) {
    if (n.is_scalar() && !n.scalar.empty()) return &n.scalar;
    diags_.error(n.span, what + ": expected a path, got " + n.describe());
    return nullptr;
  }

  std::optional<float> number(const SNode& n, const std::string& what) {
    float v = 0;
    if (n.is_scalar() && !n.quoted) {
      const auto [p, ec] = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), v);
      if (ec == std::errc() && p == n.scalar.data() + n.scalar.size() && std::isfinite(v) &&
          std::abs(v) <= 1e12f)
        return v;
    }
    diags_.error(n.span, what + ": expected a number (at most 1e12 in size), got " + n.describe());
    return std::nullopt;
  }

  std::optional<glm::vec3> vec3(const SNode& n, const std::string& what) {
    if (!n.is_sequence() || n.items.size() != 3) {
      diags_.error(n.span, what + ": expected [x, y, z], got " + n.describe());
      return std::nullopt;
    }
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      const auto x = number(n.items[i], what);
      if (!x) return std::nullopt;
      v[i] = *x;
    }
    return v;
  }

  void gltf(const std::string& file, Span where) {
    try {
      add_gltf(spec_, dir_ / file, options_);
    } catch (const Error& e) {
      diags_.error(where, e.what());
    }
  }

  void materials(const SNode& n) {
    if (!n.is_map()) {
      diags_.error(n.span,
                   "materials: expected a mapping of material names to style files, got " + n.describe());
      return;
    }
    for (const auto& e : n.entries) {
      const std::string* s = string(e.second, "materials: '" + e.first.scalar + "'");
      if (!s) continue;
      if (binder_.materials.count(e.first.scalar))
        diags_.error(e.first.span, "materials: '" + e.first.scalar + "' is given twice");
      binder_.materials[e.first.scalar] = {dir_ / *s, e.first.span};
    }
  }

  void lights(const SNode& n) {
    if (!n.is_map()) {
      diags_.error(
          n.span, "lights: expected a mapping of light names to { azimuth, elevation }, got " + n.describe());
      return;
    }
    for (const auto& e : n.entries) {
      const std::string what = "lights: '" + e.first.scalar + "'";
      std::optional<float> az, el;
      if (!e.second.is_map())
        diags_.error(e.second.span,
                     what + ": expected { azimuth: DEG, elevation: DEG }, got " + e.second.describe());
      for (const auto& f : e.second.entries) {
        if (f.first.scalar == "azimuth")
          az = number(f.second, what + " azimuth");
        else if (f.first.scalar == "elevation")
          el = number(f.second, what + " elevation");
        else
          diags_.error(f.first.span,
                       what + ": unknown key '" + f.first.scalar + "' (a light has azimuth and elevation)");
      }
      if (el && std::abs(*el) > 90)
        diags_.error(e.second.span, what + ": the elevation must be in [-90, 90] degrees");
      else if (az && el)
        file_lights_[e.first.scalar] = toward(*az, *el);
      else if (e.second.is_map())
        diags_.error(e.second.span, what + ": needs both azimuth and elevation");
    }
  }

  void read_objects(const SNode& n) {
    for (const SceneObject& o : spec_.objects) {  // the glTF file's, read first
      vertices_ += o.mesh.vertex_count();
      triangles_ += o.mesh.triangle_count();
    }
    if (!n.is_sequence()) {
      diags_.error(n.span, "objects: expected a list of { mesh, material, ... }, got " + n.describe());
      return;
    }
    if (n.items.size() > kMaxSceneObjects) {
      diags_.error(n.span, "objects: more than " + std::to_string(kMaxSceneObjects) + " objects");
      return;
    }
    for (size_t i = 0; i < n.items.size(); ++i) {
      const SNode& item = n.items[i];
      const std::string what = "objects[" + std::to_string(i) + "]";
      if (!item.is_map()) {
        diags_.error(item.span, what + ": expected { mesh, material, translation, rotation, scale }, got " +
                                    item.describe());
        continue;
      }
      const SNode* mesh = nullptr;
      std::string material;
      float scale = 1;
      glm::vec3 rotation(0.0f), translation(0.0f);
      bool ok = true;
      for (const auto& f : item.entries) {
        const std::string& key = f.first.scalar;
        if (key == "mesh")
          mesh = &f.second;
        else if (key == "material") {
          const std::string* s = f.second.is_scalar() ? &f.second.scalar : nullptr;
          if (s && !s->empty())
            material = *s;
          else
            ok = false,
            diags_.error(f.second.span, what + " material: expected a name, got " + f.second.describe());
        } else if (key == "scale") {
          const auto v = number(f.second, what + " scale");
          if (v && !(*v > 0))
            diags_.error(f.second.span,
                         what + " scale: must be positive (a mirror would turn faces inside out)");
          ok = ok && v && *v > 0;
          if (v) scale = *v;
        } else if (key == "rotation" || key == "translation") {
          const auto v = vec3(f.second, what + " " + key);
          ok = ok && v;
          if (v) (key == "rotation" ? rotation : translation) = *v;
        } else {
          diags_.error(f.first.span, what + ": unknown key '" + key +
                                         "' (an object has mesh, material, translation, rotation, scale)");
        }
      }
      if (!mesh) {
        diags_.error(item.span, what + ": needs mesh: (builtin:NAME, or a .gltf/.glb/.obj file)");
        continue;
      }
      const std::string* file = string(*mesh, what + " mesh");
      if (material.empty())
        diags_.error(item.span, what + ": needs material: (the name materials: binds to a style)");
      if (!file || !ok || material.empty()) continue;
      try {
        const std::string source = file->rfind("builtin:", 0) == 0 ? *file : (dir_ / *file).string();
        if (file->rfind("builtin:", 0) != 0) spec_.inputs.push_back(source);
        Mesh m = load_mesh(source, options_);
        for (const std::string& w : m.warnings) spec_.warnings.push_back(source + ": " + w);
        m.warnings.clear();
        place_mesh(m, scale, rotation, translation);
        spec_.objects.push_back({what + " (" + *file + ")", material, -1, std::move(m)});
        // Checked as each mesh is read: a thousand large meshes must fail at the first one too many.
        vertices_ += spec_.objects.back().mesh.vertex_count();
        triangles_ += spec_.objects.back().mesh.triangle_count();
        if (vertices_ > kMaxMeshVertices || triangles_ > kMaxMeshTriangles) {
          diags_.error(mesh->span, what + ": the scene's meshes now hold " + std::to_string(vertices_) +
                                       " vertices and " + std::to_string(triangles_) +
                                       " triangles, more than the " + std::to_string(kMaxMeshVertices) +
                                       " of each a scene may have");
          return;
        }
      } catch (const Error& e) {
        diags_.error(mesh->span, e.what());
      }
    }
  }

  fs::path dir_;
  const stylc::Source& source_;
  MeshOptions options_;
  stylc::Diagnostics diags_;
  SceneSpec spec_;
  Binder binder_;
  Span materials_span_;
  std::map<std::string, glm::vec3> file_lights_;
  size_t vertices_ = 0, triangles_ = 0;
};

}  // namespace

SceneSpec load_scene_file(const fs::path& path, const MeshOptions& options) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::is_regular_file(status)) throw Error("scene file " + path.string() + ": not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec || size > kMaxSceneFileBytes)
    throw Error("scene file " + path.string() + ": larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                " MiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw Error("scene file " + path.string() + ": cannot be read");
  const stylc::Source source(path.string(), text.str());
  stylc::Diagnostics diags;
  const std::optional<SNode> root = stylc::read_yaml(source, diags);
  if (!root || diags.has_errors()) {
    std::cerr << diags.format(source);
    throw Error("the scene file has errors");
  }
  return FileReader(path, source, options).read(*root);
}

SceneSpec load_scene_gltf(const fs::path& gltf, const std::vector<std::string>& bindings,
                          const std::string& default_style, const MeshOptions& options) {
  SceneSpec spec;
  add_gltf(spec, gltf, options);
  Binder binder;
  for (const std::string& b : bindings) {
    const size_t eq = b.find('=');
    binder.materials[b.substr(0, eq)] = {fs::path(b.substr(eq + 1)), {}};
  }
  if (!default_style.empty()) binder.default_style = default_style;
  std::string errors;
  for (const std::string& m : binder.bind(spec))
    errors += (errors.empty() ? "" : "\nstylrun: error: ") + gltf.string() + ": " + m +
              " (--bind MATERIAL=STYLE or --default-style)";
  for (const auto& [name, b] : binder.materials)
    if (!b.used)
      errors += (errors.empty() ? "" : "\nstylrun: error: ") + std::string("--bind ") + name + "=...: '" +
                name + "' is no material of " + gltf.string() + " (it has: " + binder.materials_list(spec) +
                ")";
  if (!errors.empty()) throw Error(errors);
  check_styles(spec, gltf.string());
  return spec;
}

}  // namespace stylrun::cli
