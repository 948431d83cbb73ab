// stylc: the command line over the compiler library, with glslc's habits.
// Exit status: 0 success, 1 errors in the input, 2 usage errors.
#include <pthread.h>
#include <algorithm>
#include <mutex>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <thread>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diag/suggest.h"
#include "resolve/resolver.h"
#include "stylc/compiler.h"
#include "stylc/output.h"

namespace {

constexpr const char* kHelp = R"(usage: stylc STYLE.yaml [options]
       stylc STYLE.yaml... --out-dir DIR [options]

Compiles a stylized-shading style (format v1) into one deferred fragment shader (or, with --mode
forward, a material drawn with the mesh), a map atlas and a JSON manifest. Writes OUT.glsl (or the
target's extension), OUT.atlas.png when the style uses maps, and OUT.json; LIC styles and forward
prepasses add one shader per pass, named OUT.PASS.glsl.
With --out-dir, compiles every style given, in parallel on all cores, each into DIR/NAME.glsl
(and its siblings); a style with errors writes nothing, the others are written.

options:
  -o FILE                 output shader (default: STYLE's name + .glsl or .spv)
  --out-dir DIR           one or more styles, each to DIR/STYLE's name + extension
  --target T              shader language to write: glsl (GLSL 450 for Vulkan, the default),
                          spirv, glsl330, essl300, hlsl, msl or godot (a Godot 3
                          spatial shader, forward only) (stylc --targets)
  --shader-model 6.0|5.1  HLSL's shader model (--target hlsl; default 6.0)
  --mode M                deferred (full-screen passes over a G-buffer, the default) or forward
                          (a material for forward renderers, with the prepasses it needs)
  --no-prepass            forward: the engine draws no prepass; a layer that needs one (stencil
                          curvature, thickness, LIC) is an error naming it
  --manifest FILE         manifest path (default: OUT.json)
  --atlas FILE            atlas path (default: OUT.atlas.png, or .exr for float32)
  -O                      optimize the SPIR-V (SPIRV-Tools performance passes)
  --check                 validate the style and the generated code; write nothing
  --emit-ir               print the optimized IR to standard output; write nothing
  -MD                     also write a Make depfile (default: OUT.d)
  -MF FILE                depfile path (implies -MD)
  -MT TARGET              the depfile rule's target (default: every file written)
  --map-resolution N      override quality.map_resolution (16..4096)
  --atlas-format F        override quality.atlas_format (unorm8, unorm16, float32)
  --quality KEY=VALUE     override one quality knob, as written in the style's quality section
                          (repeatable; e.g. --quality acos=approx --quality acos_degree=2)
  --targets               list the targets and their file extensions
  --version               print the version
  --help                  print this help

exit status: 0 success, 1 errors in the style, 2 usage errors
)";

struct Args {
  stylc::CompileOptions compile;
  std::vector<std::string> styles;
  std::string out_dir;
  bool check = false;
  bool emit_ir = false;
  bool depfile = false;
  std::string depfile_path;
  std::string depfile_target;
};

int usage_error(const std::string& message, const std::string& note = "") {
  std::cerr << "stylc: error: " << message << "\n";
  if (!note.empty()) std::cerr << "stylc: note: " << note << "\n";
  std::cerr << "stylc: note: run 'stylc --help' for usage\n";
  return 2;
}

const std::vector<std::string> kOptions = {"-o", "--out-dir", "--targets", "--target", "--shader-model", "--mode", "--no-prepass", "--manifest", "--atlas", "-O", "--check", "--emit-ir",
                                           "-MD", "-MF", "-MT", "--map-resolution", "--atlas-format", "--quality", "--version", "--help"};

// Returns -1 to go on, or an exit status.
int parse(int argc, char** argv, Args& a) {
  std::vector<std::string> positional;
  bool shader_model_given = false;
  bool mode_given = false;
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
    if (arg == "--targets") {
      // One "NAME EXTENSION" line per target: what build systems read (stylcConfig.cmake).
      for (const auto& [name, extension] : stylc::targets()) std::cout << name << " " << extension << "\n";
      return 0;
    }
    if (arg == "-o" || arg == "--out-dir" || arg == "--manifest" || arg == "--atlas" || arg == "-MF" || arg == "-MT" || arg == "--target" || arg == "--shader-model" || arg == "--mode" ||
        arg == "--map-resolution" || arg == "--atlas-format" || arg == "--quality") {
      if (!take(arg.c_str())) return usage_error("option '" + arg + "' needs a value");
      if (arg == "-o") a.compile.output_path = value;
      else if (arg == "--out-dir") a.out_dir = value;
      else if (arg == "--manifest") a.compile.manifest_path = value;
      else if (arg == "--atlas") a.compile.atlas_path = value;
      else if (arg == "-MT") {
        a.depfile = true;
        a.depfile_target = value;
      } else if (arg == "-MF") {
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
      } else if (arg == "--mode") {
        if (value != "deferred" && value != "forward") return usage_error("--mode takes deferred or forward, not '" + value + "'");
        a.compile.mode = value == "forward" ? stylc::ShadingMode::Forward : stylc::ShadingMode::Deferred;
        mode_given = true;
      } else if (arg == "--shader-model") {
        if (value != "6.0" && value != "5.1") return usage_error("--shader-model takes 6.0 or 5.1, not '" + value + "'");
        a.compile.target_options.hlsl_shader_model = value == "6.0" ? 60 : 51;
        shader_model_given = true;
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
    else if (arg == "--no-prepass") a.compile.prepasses = false;
    else if (arg.size() > 1 && arg[0] == '-') {
      auto m = stylc::closest_match(arg, kOptions);
      return usage_error("unknown option '" + arg + "'", m ? "did you mean '" + *m + "'?" : "");
    } else positional.push_back(arg);
  }
  if (positional.empty()) return usage_error("no style file given");
  if (positional.size() > 1 && a.out_dir.empty())
    return usage_error("more than one style file given: '" + positional[1] + "'", "compile several with --out-dir DIR");
  if (!a.out_dir.empty()) {
    // Per-style paths come from DIR and each style's name; options naming one file cannot apply.
    for (const auto& [given, option] : {std::pair{a.compile.output_path, "-o"}, {a.compile.manifest_path, "--manifest"},
                                        {a.compile.atlas_path, "--atlas"}, {a.depfile_path, "-MF"},
                                        {a.depfile_target, "-MT"}})
      if (!given.empty()) return usage_error(std::string(option) + " names one file; with --out-dir each style's files are named after it");
    if (a.emit_ir) return usage_error("--emit-ir prints one style's IR; it cannot be used with --out-dir");
    std::vector<std::string> stems;
    for (const std::string& p : positional) {
      const std::string stem = std::filesystem::path(p).stem().string();
      for (const std::string& other : stems)
        // toon and toon.pre: toon's LIC pre-pass is toon.pre.glsl, toon.pre's shader too.
        if (other == stem || stem.rfind(other + ".", 0) == 0 || other.rfind(stem + ".", 0) == 0)
          return usage_error(other == stem ? "two styles named '" + stem + "' would write the same files in " + a.out_dir
                                           : "styles '" + other + "' and '" + stem + "' may write the same files in " + a.out_dir);
      stems.push_back(stem);
    }
  }
  if (shader_model_given && a.compile.target != "hlsl") return usage_error("--shader-model is for --target hlsl");
  if (stylc::target_takes_material_only(a.compile.target)) {
    if (mode_given && a.compile.mode != stylc::ShadingMode::Forward)
      return usage_error("--target " + a.compile.target + " writes a forward material only", "it draws no G-buffer: leave out --mode, or say --mode forward");
    a.compile.mode = stylc::ShadingMode::Forward;
  }
  if (!a.compile.prepasses && a.compile.mode != stylc::ShadingMode::Forward)
    return usage_error("--no-prepass is for --mode forward", "a deferred style's G-buffer is drawn by the engine");
  a.styles = positional;
  a.compile.style_path = positional[0];
  return -1;
}

void on_signal(int sig) {
  stylc::remove_all_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

// Fills `out` with every file of a compiled style. False, with the diagnostics in `log`, when its
// depfile cannot name a file.
bool collect_outputs(const Args& args, const stylc::CompileResult& result, stylc::OutputSet& out, std::string& log) {
  for (const std::string& input : result.dependencies) out.protect(input);
  // Every pass's file, as the target wrote it (the style pass is OUT itself; LIC styles add
  // OUT.pre and OUT.licN).
  for (const stylc::PassArtifact& pass : result.passes) out.add_text(pass.path, pass.file);
  if (result.atlas) out.add_atlas(result.atlas_path, *result.atlas);
  out.add_text(result.manifest_path, result.manifest);
  if (args.depfile) {
    stylc::Diagnostics diags;
    const std::optional<std::string> depfile = stylc::make_depfile(result, args.depfile_target, diags);
    if (!depfile) {
      log += diags.format(*result.source);
      return false;
    }
    out.add_text(args.depfile_path.empty() ? result.output_path + ".d" : args.depfile_path, *depfile);
  }
  return true;
}

int commit(stylc::OutputSet& out, std::string& log) {
  std::string error;
  if (out.commit(error)) return 0;
  log += "stylc: error: " + error + "\n";
  return 1;
}

// Compiles one style and writes its files; the diagnostics go to `log`. Returns the exit status.
int compile_one(const Args& args, const stylc::CompileOptions& options, std::string& log) {
  stylc::CompileResult result = stylc::compile(options);
  log += result.diagnostics_text;
  if (!result.ok) return 1;
  if (args.emit_ir) {
    std::cout << result.ir_text;
    return 0;
  }
  if (args.check) return 0;
  stylc::OutputSet out;
  if (!collect_outputs(args, result, out, log)) return 1;
  return commit(out, log);
}

// Each style of the run (writer) against every other (reader): an output of one that is a file
// another read is refused, located at the reader's name for the file. Returns the message, or "".
std::string refuse_outputs_over_inputs(const stylc::OutputSet& writer, const std::string& writer_path,
                                       const std::string& reader_path, const stylc::CompileResult& reader) {
  // A failed style's too: it read them, and an output replacing one would still destroy it.
  for (size_t i = 0; i < reader.dependencies.size(); ++i) {
    const std::string output = writer.output_at(reader.dependencies[i]);
    if (output.empty()) continue;
    const stylc::Span span = reader.dependency_spans[i];
    stylc::Diagnostics diags;
    diags.error(span, "output '" + output + "' of style '" + writer_path + "' is " +
                          (span.valid() ? "this image, an input" : "this style file, an input") + " of style '" +
                          reader_path + "'; refusing to overwrite it: nothing was written for '" + writer_path + "'");
    return diags.format(reader.source ? *reader.source : stylc::Source(reader_path, ""));
  }
  return "";
}

// Runs `work(i)` for i in [0, n) on all cores (at most 32 threads: the temporaries of every live
// output set fit the signal handler's table).
template <typename Work>
void run_parallel(size_t n, Work work) {
  std::atomic<size_t> next{0};
  auto loop = [&] {
    for (size_t i; (i = next++) < n;) work(i);
  };
  const size_t threads = std::min<size_t>({n, std::max(1u, std::thread::hardware_concurrency()), 32});
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (std::thread& t : pool) t.join();
}

// --out-dir: every style compiled on its own, on all cores; then every output of every style is
// checked against every input of every style, before any file is written (one style's atlas must
// not replace an image another style read); then the sets are written. The diagnostics are
// printed in the order the styles were given, whatever order they finish in.
int compile_many(const Args& args) {
  std::error_code ec;
  if (!std::filesystem::is_directory(args.out_dir, ec)) {
    std::cerr << "stylc: error: --out-dir '" << args.out_dir << "' is not a folder\n";
    return 1;
  }
  const size_t n = args.styles.size();
  std::vector<std::string> logs(n);
  std::vector<int> status(n, 0);
  // Before the threads start: every style's files are whole or absent on a termination signal.
  stylc::handle_termination_signals();

  std::vector<stylc::CompileResult> results(n);
  run_parallel(n, [&](size_t i) {
    stylc::CompileOptions o = args.compile;
    o.style_path = args.styles[i];
    const std::string stem = std::filesystem::path(o.style_path).stem().string();
    o.output_path = (std::filesystem::path(args.out_dir) / stem).string() + stylc::target_extension(o.target);
    results[i] = stylc::compile(o);
    logs[i] += results[i].diagnostics_text;
    status[i] = results[i].ok ? 0 : 1;
  });
  if (!args.check) {
    std::vector<std::unique_ptr<stylc::OutputSet>> sets(n);
    for (size_t i = 0; i < n; ++i) {
      if (status[i] != 0) continue;
      sets[i] = std::make_unique<stylc::OutputSet>();
      if (!collect_outputs(args, results[i], *sets[i], logs[i])) status[i] = 1;
    }
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n && status[i] == 0; ++j) {
        if (j == i) continue;
        const std::string refused = refuse_outputs_over_inputs(*sets[i], args.styles[i], args.styles[j], results[j]);
        if (!refused.empty()) {
          logs[i] += refused;
          status[i] = 1;
        }
      }
    run_parallel(n, [&](size_t i) {
      if (status[i] == 0) status[i] = commit(*sets[i], logs[i]);
    });
  }
  int failed = 0;
  for (size_t i = 0; i < n; ++i) {
    std::cerr << logs[i];
    failed += status[i] != 0;
  }
  if (failed) std::cerr << "stylc: " << failed << " of " << n << " styles failed; nothing was written for them\n";
  return failed ? 1 : 0;
}

int main(int argc, char** argv) {
  Args args;
  if (int status = parse(argc, argv, args); status >= 0) return status;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
  if (!args.out_dir.empty()) return compile_many(args);
  std::string log;
  const int status = compile_one(args, args.compile, log);
  std::cerr << log;
  return status;
}
