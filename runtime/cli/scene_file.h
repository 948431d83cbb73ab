#pragma once
// A scene for stylrun (docs/scenes.md): a scene file (YAML: a glTF file and/or placed meshes, the
// binding of material names to style files, a default style, named lights), or a glTF file with
// --bind MATERIAL=STYLE and --default-style flags. Every object ends up bound to one style.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/mesh.h"
#include "stylrun/scene.h"

namespace stylrun::cli {

constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{1} << 20;
constexpr size_t kMaxSceneStyles = 64;

struct SceneSpec {
  std::vector<SceneObject> objects;
  std::vector<std::string> styles;                 // style files, in the order first bound
  std::vector<std::vector<size_t>> style_objects;  // the objects of each style
  std::map<std::string, glm::vec3> lights;         // world direction toward each named light
  std::vector<std::string> warnings;
  std::vector<std::filesystem::path> inputs;  // the glTF and mesh files read (not the styles)
};

// Throws stylrun::Error: for the scene file, its located diagnostics (all of them).
SceneSpec load_scene_file(const std::filesystem::path& path, const MeshOptions& options);
// `bindings`: MATERIAL=STYLE each (UsageError-free: parse_options checked the shape).
SceneSpec load_scene_gltf(const std::filesystem::path& gltf, const std::vector<std::string>& bindings,
                          const std::string& default_style, const MeshOptions& options);

}  // namespace stylrun::cli
