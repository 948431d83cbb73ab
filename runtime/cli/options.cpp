#include "options.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <cctype>
#include <charconv>
#include <cmath>

#include "corpus.h"
#include "stylc/style.h"

namespace stylrun::cli {

const char* const kHelp = R"(usage: stylrun STYLE.yaml [options] -o OUT.png
       stylrun --manifest OUT.json [options] -o OUT.png
       stylrun --scene SCENE.yaml [options] -o OUT.png
       stylrun --scene FILE.gltf --bind MATERIAL=STYLE... [--default-style STYLE] [options]
       stylrun --check-corpus DIR [--device NAME]
       stylrun --serve STYLE.yaml [--mesh M] [--port P] [--size WxH]

Renders a mesh with a compiled style on Vulkan (Mesa lavapipe by default), headless.

options:
  --mesh M                 builtin:sphere|torus|knot|plane, or a .gltf/.glb/.obj file
  --scene SCENE.yaml|FILE.gltf
                           several objects, each drawn with the style its material is bound
                           to, in one deferred frame with shadows between objects
                           (docs/scenes.md)
  --bind MATERIAL=STYLE    with a glTF --scene: the style of a glTF material (repeatable)
  --default-style STYLE    with a glTF --scene: the style of every material not bound
  --normals flat|smooth    for a mesh file without normals (default: glTF flat, as the
                           spec asks; OBJ smooth)
  --quality KEY=VALUE      override one quality knob of STYLE.yaml, as stylc --quality does
                           (repeatable; not with --manifest)
  --mode deferred|forward  compile STYLE.yaml as stylc --mode does (default deferred): forward
                           draws the mesh with the style's material and its prepasses
  -o FILE                  output image: .png (8-bit) or .exr (float)
  --size WxH               image size (default 1024x1024, at most 16384 a side)
  --camera AZ,EL[,DIST]    orbit camera in degrees (default 30,20; auto-framed distance)
  --light NAME=AZ,EL       override a light's direction (degrees, world space)
  --background #rrggbb     composite over a colour (default: transparent background)
  --frames N --orbit light|camera
                           a turntable: N frames OUT_0000.png ... and OUT_sheet.png
  --debug-views DIR        every G-buffer channel, view_position, base parametrization and
                           layer behavior as EXR and PNG, the distances to the contours and
                           centre lines (px at 1080 lines) where a style has them, plus view.json
  --export-mesh FILE.gltf  the mesh as stylrun draws it (normals, tangents, mean curvature), for
                           a client to draw the same
  --export-view FILE.json  the first frame's camera, projection, lights and object sphere
  --write-corpus DIR       the frame as a conformance corpus entry (a new folder): the compiled
                           passes, the G-buffer, the uniforms and the CPU reference's image
                           with --tolerance (STYLE.yaml, deferred; docs/conformance.md)
  --check-corpus DIR       replay every corpus entry of DIR on --device and print a pass/fail
                           table; exit 1 unless every entry passes
  --serve                  serve a live page on 127.0.0.1 (its URL is the first line on standard
                           output): orbit the camera and drag the lights with the mouse; each
                           save of STYLE.yaml or an image it reads shows at once, or its
                           diagnostics over the last good image; the page's edits (stops,
                           colours, blend, opacity, order) are written into STYLE.yaml, and
                           strokes painted in it are fitted by stylfit into a style that
                           replaces it (the old text kept as STYLE.yaml~)
                           (default size 512x512, at most 1024x1024; docs/live.md)
  --port P                 with --serve: the port (default: any free one)
  --validate               compare with the CPU reference; exit 1 above the tolerance
  --tolerance X            max abs error on covered pixels (default 2/255)
  --device NAME            cpu (lavapipe, default), gpu, an index or part of a name
  --devices                list Vulkan devices
  --validation             enable the Khronos validation layers (messages on stderr; any
                           message makes the run fail)
  --repeat N               run the style pass N more times and print GPU times
  --help, --version

exit status: 0 success, 1 errors (input, device, validation), 2 usage errors
)";

namespace {

float number(const std::string& s, const std::string& what) {
  float v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) throw UsageError("bad number '" + s + "' in " + what);
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

glm::vec3 direction(float az_deg, float el_deg) {
  const float a = glm::radians(az_deg), e = glm::radians(el_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

bool given(int argc, char** argv, const std::string& name) {
  for (int i = 1; i < argc; ++i)
    if (argv[i] == name || std::string(argv[i]).rfind(name + "=", 0) == 0) return true;
  return false;
}

// A scene names its styles itself, draws deferred, and writes no corpus entry yet (docs/scenes.md).
void check_scene_options(const Options& o, int argc, char** argv) {
  if (!o.style.empty() || !o.manifest.empty() || given(argc, argv, "--mesh"))
    throw UsageError("--scene names its own meshes and styles: not with a STYLE.yaml, --manifest or --mesh");
  if (o.forward || !o.write_corpus.empty())
    throw UsageError("--scene draws deferred, one frame of several styles: not with --mode forward or --write-corpus");
  std::string ext = std::filesystem::path(o.scene).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool gltf = ext == ".gltf" || ext == ".glb";
  if (!gltf && ext != ".yaml" && ext != ".yml") throw UsageError("--scene takes a scene file (.yaml) or a glTF file (.gltf, .glb), got '" + o.scene + "'");
  if (!gltf && (!o.bindings.empty() || !o.default_style.empty()))
    throw UsageError("--bind and --default-style go with a glTF --scene: a scene file binds its materials under materials: and default:");
  if (gltf && o.bindings.empty() && o.default_style.empty())
    throw UsageError("--scene " + o.scene + ": give --bind MATERIAL=STYLE or --default-style STYLE");
  for (const std::string& b : o.bindings) {
    const size_t eq = b.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == b.size()) throw UsageError("--bind takes MATERIAL=STYLE, got '" + b + "'");
  }
}

// The value of each option given, in the order given (repeatable options keep every one).
struct Given {
  std::optional<std::string> normals, output, size, camera, background, frames, orbit, mode, tolerance, repeat, port;
  std::vector<std::string> lights, quality, positional;
};

// The command line's shape, by CLI11: names, values, flags. What the values mean is checked
// afterwards, by the same rules and messages for every option.
Given parse_shape(int argc, char** argv, Options& o) {
  Given g;
  CLI::App app{"stylrun", "stylrun"};
  app.set_help_flag();  // kHelp is the help; --help only sets o.help
  app.allow_extras();   // an unknown option is reported below, in stylrun's words
  // An option given twice takes its last value, as it always has.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_flag("-h,--help", o.help);
  app.add_flag("--version", o.version);
  // Set when given, even to "" (which is then checked as any other value).
  const auto optional = [&](const char* name, std::optional<std::string>& into) {
    app.add_option_function<std::string>(name, [&into](const std::string& v) { into = v; });
  };
  app.add_option("--manifest", o.manifest);
  app.add_option("--mesh", o.mesh);
  app.add_option("--scene", o.scene);
  app.add_option("--bind", o.bindings)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->allow_extra_args(false);
  app.add_option("--default-style", o.default_style);
  optional("--normals", g.normals);
  optional("-o", g.output);
  optional("--size", g.size);
  optional("--camera", g.camera);
  // One value per occurrence: "--quality A STYLE.yaml" leaves the style positional.
  app.add_option("--light", g.lights)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->allow_extra_args(false);
  optional("--background", g.background);
  optional("--frames", g.frames);
  optional("--orbit", g.orbit);
  app.add_option("--quality", g.quality)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->allow_extra_args(false);
  optional("--mode", g.mode);
  app.add_option("--debug-views", o.debug_views);
  app.add_option("--export-mesh", o.export_mesh);
  app.add_option("--export-view", o.export_view);
  app.add_option("--write-corpus", o.write_corpus);
  app.add_option("--check-corpus", o.check_corpus);
  app.add_flag("--validate", o.validate);
  optional("--tolerance", g.tolerance);
  app.add_option("--device", o.device);
  app.add_flag("--devices", o.list_devices);
  app.add_flag("--validation,--vulkan-validation", o.vulkan_validation);
  optional("--repeat", g.repeat);
  app.add_flag("--serve", o.serve);
  optional("--port", g.port);
  app.add_option("style", g.positional)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ArgumentMismatch& e) {
    // "--size: 1 required TEXT missing": said as stylrun always said it.
    const std::string what = e.what();
    throw UsageError("option '" + what.substr(0, what.find(':')) + "' needs a value");
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& extra : app.remaining())
    throw UsageError(extra.size() > 1 && extra[0] == '-' ? "unknown option '" + extra + "'" : "unexpected argument '" + extra + "'");
  return g;
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  o.view.orbit.azimuth_deg = 30;
  o.view.orbit.elevation_deg = 20;
  const Given g = parse_shape(argc, argv, o);
  const std::vector<std::string>& positional = g.positional;
  if (g.normals) {
    if (g.normals == "flat") o.mesh_options.missing_normals = MissingNormals::flat;
    else if (g.normals == "smooth") o.mesh_options.missing_normals = MissingNormals::smooth;
    else throw UsageError("--normals takes flat or smooth");
  }
  if (g.output) {
    o.output = *g.output;
    // The file's format follows its extension; anything else would be PNG bytes under another name.
    const std::string ext = std::filesystem::path(o.output).extension().string();
    if (ext != ".png" && ext != ".exr") throw UsageError("-o " + o.output + ": the image is written as .png or .exr");
  }
  if (g.size) {
    auto parts = split(*g.size, 'x');
    if (parts.size() != 2) throw UsageError("--size takes WxH, e.g. 1920x1080");
    const float w = number(parts[0], "--size"), h = number(parts[1], "--size");
    if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > 16384 || h > 16384)
      throw UsageError("--size must be whole numbers from 1 to 16384, got " + parts[0] + "x" + parts[1]);
    o.width = static_cast<uint32_t>(w);
    o.height = static_cast<uint32_t>(h);
    o.size_given = true;
  }
  if (g.camera) {
    auto parts = split(*g.camera, ',');
    if (parts.size() < 2 || parts.size() > 3) throw UsageError("--camera takes AZ,EL[,DIST]");
    o.view.orbit.azimuth_deg = number(parts[0], "--camera");
    o.view.orbit.elevation_deg = number(parts[1], "--camera");
    if (std::abs(o.view.orbit.elevation_deg) > 90) throw UsageError("--camera elevation must be in [-90, 90]");
    if (parts.size() == 3) {
      o.view.orbit.distance = number(parts[2], "--camera");
      if (!(*o.view.orbit.distance > 0)) throw UsageError("--camera distance must be positive");
    }
  }
  for (const std::string& v : g.lights) {
    auto eq = v.find('=');
    auto parts = eq == std::string::npos ? std::vector<std::string>{} : split(v.substr(eq + 1), ',');
    if (eq == std::string::npos || eq == 0 || parts.size() != 2) throw UsageError("--light takes NAME=AZ,EL");
    const float elevation = number(parts[1], "--light");
    if (elevation < -90 || elevation > 90) throw UsageError("--light: the elevation must be in [-90, 90] degrees, got " + parts[1]);
    o.view.light_overrides[v.substr(0, eq)] = direction(number(parts[0], "--light"), elevation);
  }
  if (g.background) {
    const std::string& v = *g.background;
    auto hex = [&](size_t at) {
      int x = 0;
      // from_chars would take a sign ("#-1ff00"): two hex digits, nothing else.
      if (!std::isxdigit(static_cast<unsigned char>(v[at])) || !std::isxdigit(static_cast<unsigned char>(v[at + 1])))
        throw UsageError("--background takes #rrggbb, got '" + v + "'");
      auto [p, ec] = std::from_chars(v.data() + at, v.data() + at + 2, x, 16);
      if (ec != std::errc() || p != v.data() + at + 2) throw UsageError("--background takes #rrggbb");
      return x / 255.0f;
    };
    if (v.size() != 7 || v[0] != '#') throw UsageError("--background takes #rrggbb");
    o.background = std::array<float, 3>{hex(1), hex(3), hex(5)};
  }
  if (g.frames) {
    const float n = number(*g.frames, "--frames");
    if (n != std::floor(n) || n < 1 || n > 1024) throw UsageError("--frames must be a whole number from 1 to 1024");
    o.frames = static_cast<int>(n);
  }
  if (g.orbit) {
    if (g.orbit == "camera") o.orbit = Options::Orbit::Camera;
    else if (g.orbit == "light") o.orbit = Options::Orbit::Light;
    else throw UsageError("--orbit takes light or camera");
  }
  for (const std::string& v : g.quality) {
    std::string error;
    stylc::Quality scratch;
    if (!stylc::apply_quality_setting(v, scratch, error)) throw UsageError(error);
    o.quality.push_back(v);
  }
  if (g.mode) {
    if (g.mode != "deferred" && *g.mode != "forward") throw UsageError("--mode takes deferred or forward");
    o.forward = *g.mode == "forward";
  }
  if (g.tolerance) {
    o.tolerance = number(*g.tolerance, "--tolerance");
    if (!(o.tolerance >= 0)) throw UsageError("--tolerance must not be negative");
  }
  if (g.repeat) {
    const float n = number(*g.repeat, "--repeat");
    if (n != std::floor(n) || n < 0 || n > 10000) throw UsageError("--repeat must be a whole number from 0 to 10000");
    o.repeat = static_cast<int>(n);
  }
  if (g.port) {
    const float n = number(*g.port, "--port");
    if (n != std::floor(n) || n < 1 || n > 65535) throw UsageError("--port must be a whole number from 1 to 65535");
    o.port = static_cast<int>(n);
  }
  if (o.help || o.version || o.list_devices) return o;
  if (positional.size() > 1) throw UsageError("more than one style given");
  if (!o.check_corpus.empty()) {
    // A replay draws nothing: every input is in the corpus.
    if (!positional.empty() || !o.manifest.empty() || !o.output.empty() || !o.write_corpus.empty() || o.validate ||
        !o.debug_views.empty() || o.repeat > 0 || !o.export_mesh.empty() || !o.export_view.empty())
      throw UsageError("--check-corpus replays a corpus: give it with --device only");
    return o;
  }
  if (!positional.empty()) o.style = positional[0];
  if (o.port && !o.serve) throw UsageError("--port goes with --serve");
  if (o.serve) {
    // The page renders what the style file says, as it changes: one STYLE.yaml, and nothing that
    // writes files or renders other frames.
    if (o.style.empty() || !o.manifest.empty()) throw UsageError("--serve needs a STYLE.yaml (not --manifest): it recompiles it as it changes");
    if (!o.output.empty() || o.validate || !o.debug_views.empty() || o.repeat > 0 || !o.export_mesh.empty() ||
        !o.export_view.empty() || !o.write_corpus.empty() || o.frames > 1 || o.forward)
      throw UsageError("--serve takes --mesh, --normals, --size, --quality, --device and --port only");
    if (!o.size_given) o.width = o.height = 512;
    // Every frame, view and probe is made at this size, the probe keeping every node's value for
    // every pixel (8 bytes each): the page is for looking, not for final renders.
    if (o.width > 1024 || o.height > 1024) throw UsageError("--serve draws at most 1024x1024 (use -o for larger images)");
    return o;
  }
  if (!o.scene.empty()) check_scene_options(o, argc, argv);
  else if (!o.bindings.empty() || !o.default_style.empty()) throw UsageError("--bind and --default-style go with a glTF --scene");
  else if (o.style.empty() == o.manifest.empty()) throw UsageError("give a STYLE.yaml or --manifest OUT.json (one of them)");
  if (!o.quality.empty() && o.style.empty() && o.scene.empty())
    throw UsageError("--quality needs a STYLE.yaml: a manifest's shaders are already compiled");
  if (o.forward && o.style.empty())
    throw UsageError("--mode needs a STYLE.yaml: a manifest says its own mode");
  if (!o.write_corpus.empty() && (o.style.empty() || o.forward || o.frames > 1))
    throw UsageError("--write-corpus records the deferred passes of one frame of a STYLE.yaml: not with --manifest, --mode forward or --frames");
  if (!o.write_corpus.empty() && o.tolerance > kMaxCorpusTolerance)
    throw UsageError("--write-corpus: an entry's --tolerance is at most 16/255 (at 1 any image passes)");
  if (o.forward && (o.validate || !o.debug_views.empty()))
    throw UsageError("--validate and --debug-views check the deferred passes against the CPU reference: run them without --mode forward");
  if (o.output.empty() && o.debug_views.empty() && !o.validate && o.repeat == 0 && o.export_mesh.empty() &&
      o.export_view.empty() && o.write_corpus.empty())
    throw UsageError("nothing to do: give -o, --debug-views, --validate, --repeat, --export-mesh, --export-view or --write-corpus");
  return o;
}

}  // namespace stylrun::cli
