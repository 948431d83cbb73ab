#pragma once
// stylrun's command line, parsed into one struct; usage errors are exceptions with the message.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stylrun/mesh.h"
#include "stylrun/style_renderer.h"

namespace stylrun::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string style;     // STYLE.yaml (compiled in-process)
  std::string manifest;  // or a compiled manifest
  std::string mesh = "builtin:sphere";
  std::string scene;                  // --scene SCENE.yaml or FILE.gltf (docs/scenes.md)
  std::vector<std::string> bindings;  // --bind MATERIAL=STYLE, with a glTF --scene
  std::string default_style;          // --default-style STYLE, with a glTF --scene
  MeshOptions mesh_options;  // --normals
  std::vector<std::string> quality;  // --quality KEY=VALUE, for the in-process compile
  bool forward = false;              // --mode forward, for the in-process compile
  std::string output;
  uint32_t width = 1024, height = 1024;
  ViewSettings view;
  std::optional<std::array<float, 3>> background;
  int frames = 1;
  enum class Orbit { Camera, Light } orbit = Orbit::Camera;
  std::string debug_views;
  std::string export_mesh;  // --export-mesh FILE.gltf
  std::string export_view;  // --export-view FILE.json
  std::string write_corpus;  // --write-corpus DIR: this frame as a conformance corpus entry
  std::string check_corpus;  // --check-corpus DIR: replay a corpus on --device instead of rendering
  bool validate = false;
  double tolerance = 2.0 / 255.0;
  std::string device;
  bool vulkan_validation = false;
  bool list_devices = false;
  int repeat = 0;  // extra style-pass runs for timing
  bool serve = false;    // --serve: the live page (docs/live.md)
  int port = 0;          // --port, with --serve (0: any free port)
  bool size_given = false;
  bool help = false, version = false;
};

// Throws UsageError.
Options parse_options(int argc, char** argv);
extern const char* const kHelp;

}  // namespace stylrun::cli
