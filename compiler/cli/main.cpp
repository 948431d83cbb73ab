// stylc: the command line over the compiler library, with glslc's habits.
// Exit status: 0 success, 1 errors in the input, 2 usage errors.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "diag/suggest.h"
#include "resolve/resolver.h"
#include "stylc/compiler.h"
#include "stylc/output.h"

namespace {

constexpr const char* kHelp = R"(usage: stylc STYLE.yaml [options]

Compiles a stylized-shading style (format v1) into one deferred fragment shader, a map atlas and a
JSON manifest. Writes OUT.glsl (or OUT.spv), OUT.atlas.png when the style uses maps, and OUT.json.

options:
  -o FILE                 output shader (default: STYLE's name + .glsl or .spv)
  --target glsl|spirv     shader language to write (default glsl)
  --manifest FILE         manifest path (default: OUT.json)
  --atlas FILE            atlas path (default: OUT.atlas.png, or .exr for float32)
  -O                      optimize the SPIR-V (SPIRV-Tools performance passes)
  --check                 validate the style and the generated code; write nothing
  --emit-ir               print the optimized IR to standard output; write nothing
  -MD                     also write a Make depfile (default: OUT.d)
  -MF FILE                depfile path (implies -MD)
  --map-resolution N      override quality.map_resolution (16..4096)
  --atlas-format F        override quality.atlas_format (unorm8, unorm16, float32)
  --quality KEY=VALUE     override one quality knob, as written in the style's quality section
                          (repeatable; e.g. --quality acos=approx --quality acos_degree=2)
  --version               print the version
  --help                  print this help

exit status: 0 success, 1 errors in the style, 2 usage errors
)";

struct Args {
  stylc::CompileOptions compile;
  bool check = false;
  bool emit_ir = false;
  bool depfile = false;
  std::string depfile_path;
};

int usage_error(const std::string& message, const std::string& note = "") {
  std::cerr << "stylc: error: " << message << "\n";
  if (!note.empty()) std::cerr << "stylc: note: " << note << "\n";
  std::cerr << "stylc: note: run 'stylc --help' for usage\n";
  return 2;
}

const std::vector<std::string> kOptions = {"-o", "--target", "--manifest", "--atlas", "-O", "--check", "--emit-ir",
                                           "-MD", "-MF", "--map-resolution", "--atlas-format", "--quality", "--version", "--help"};

// Returns -1 to go on, or an exit status.
int parse(int argc, char** argv, Args& a) {
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      has_value = true;
    }
    auto take = [&](const char* what) -> bool {
      if (has_value) return true;
      if (i + 1 >= argc) return false;
      value = argv[++i];
      (void)what;
      return true;
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kHelp;
      return 0;
    }
    if (arg == "--version") {
      std::cout << "stylc " << stylc::version() << " (style format 1)\n";
      return 0;
    }
    if (arg == "-o" || arg == "--manifest" || arg == "--atlas" || arg == "-MF" || arg == "--target" ||
        arg == "--map-resolution" || arg == "--atlas-format" || arg == "--quality") {
      if (!take(arg.c_str())) return usage_error("option '" + arg + "' needs a value");
      if (arg == "-o") a.compile.output_path = value;
      else if (arg == "--manifest") a.compile.manifest_path = value;
      else if (arg == "--atlas") a.compile.atlas_path = value;
      else if (arg == "-MF") {
        a.depfile = true;
        a.depfile_path = value;
      } else if (arg == "--target") {
        const std::vector<std::string> targets = stylc::target_names();
        if (std::find(targets.begin(), targets.end(), value) == targets.end()) {
          std::string list;
          for (size_t i = 0; i < targets.size(); ++i) list += (i == 0 ? "" : i + 1 == targets.size() ? " or " : ", ") + targets[i];
          return usage_error("unknown target '" + value + "'", "expected " + list);
        }
        a.compile.target = value;
      } else if (arg == "--quality") {
        // Checked here, against a scratch copy, so a bad setting is a usage error (exit 2).
        stylc::Quality scratch;
        std::string error;
        if (!stylc::apply_quality_setting(value, scratch, error)) return usage_error(error);
        a.compile.quality.settings.push_back(value);
      } else if (arg == "--map-resolution") {
        int n = 0;
        try {
          size_t used = 0;
          n = std::stoi(value, &used);
          if (used != value.size()) n = 0;
        } catch (...) {
          n = 0;
        }
        if (n < 16 || n > 4096) return usage_error("--map-resolution must be an integer in [16, 4096], got '" + value + "'");
        a.compile.quality.map_resolution = n;
      } else {
        if (value == "unorm8") a.compile.quality.atlas_format = stylc::Quality::AtlasFormat::Unorm8;
        else if (value == "unorm16") a.compile.quality.atlas_format = stylc::Quality::AtlasFormat::Unorm16;
        else if (value == "float32") a.compile.quality.atlas_format = stylc::Quality::AtlasFormat::Float32;
        else return usage_error("unknown atlas format '" + value + "'", "expected unorm8, unorm16 or float32");
      }
      continue;
    }
    if (has_value) return usage_error("option '" + arg + "' takes no value");
    if (arg == "-O") a.compile.optimize_spirv = true;
    else if (arg == "--check") a.check = true;
    else if (arg == "--emit-ir") a.emit_ir = true;
    else if (arg == "-MD") a.depfile = true;
    else if (arg.size() > 1 && arg[0] == '-') {
      auto m = stylc::closest_match(arg, kOptions);
      return usage_error("unknown option '" + arg + "'", m ? "did you mean '" + *m + "'?" : "");
    } else positional.push_back(arg);
  }
  if (positional.empty()) return usage_error("no style file given");
  if (positional.size() > 1) return usage_error("more than one style file given: '" + positional[1] + "'");
  a.compile.style_path = positional[0];
  return -1;
}

void on_signal(int sig) {
  stylc::remove_all_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (int status = parse(argc, argv, args); status >= 0) return status;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);

  stylc::CompileResult result = stylc::compile(args.compile);
  std::cerr << result.diagnostics_text;
  if (!result.ok) return 1;
  if (args.emit_ir) {
    std::cout << result.ir_text;
    return 0;
  }
  if (args.check) return 0;

  stylc::OutputSet out;
  // Every pass's shader (the style pass is OUT itself; LIC styles add OUT.pre and OUT.licN).
  for (const stylc::PassArtifact& pass : result.passes) {
    out.add_text(pass.path, pass.file);
  }
  if (result.atlas) out.add_atlas(result.atlas_path, *result.atlas);
  out.add_text(result.manifest_path, result.manifest);
  if (args.depfile) {
    std::string path = args.depfile_path;
    if (path.empty()) path = result.output_path + ".d";
    out.add_text(path, stylc::make_depfile(result));
  }
  std::string error;
  if (!out.commit(error)) {
    std::cerr << "stylc: error: " << error << "\n";
    return 1;
  }
  return 0;
}
