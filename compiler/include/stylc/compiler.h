#pragma once
// The stylc compiler as a library: read -> resolve -> lower -> transforms -> analysis -> passes ->
// bake -> emit -> compile -> target -> manifest. The `stylc` command line and the runtime's
// in-process compilation both call compile(); it never writes files (see stylc/output.h for
// that). This header and the stylc/ headers it includes are the whole public API: nothing
// outside compiler/ includes compiler/src.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stylc/artifacts.h"
#include "stylc/diagnostics.h"
#include "stylc/ir.h"
#include "stylc/maps.h"
#include "stylc/requirements.h"
#include "stylc/resources.h"
#include "stylc/shading_mode.h"
#include "stylc/source.h"
#include "stylc/style.h"
#include "stylc/target_options.h"

namespace stylc {

// Command-line overrides of the style's quality section (unset: the style's value).
struct QualityOverrides {
  std::optional<int> map_resolution;
  std::optional<Quality::AtlasFormat> atlas_format;
  std::vector<std::string> settings;  // "key=value" as in the quality section, applied in order, last
};

struct CompileOptions {
  std::string style_path;                 // for messages, relative images and the default name
  std::optional<std::string> style_text;  // the style itself; read from style_path when unset
  std::string target = "glsl";            // a back end's name: target_names() lists them
  TargetOptions target_options;
  ShadingMode mode = ShadingMode::Deferred;  // --mode
  // Forward: whether the engine can draw the prepasses the style's screen-space inputs need.
  // Off (--no-prepass), a layer that needs one is a located error naming it.
  bool prepasses = true;
  bool optimize_spirv = false;            // -O
  std::string output_path;                // OUT.glsl or OUT.spv; siblings are named after it
  std::string manifest_path;              // default: OUT.json
  std::string atlas_path;                 // default: OUT.atlas.png (.exr for float32)
  QualityOverrides quality;
  // Skip the back end: passes carry GLSL only (no SPIR-V, no target file); the manifest is
  // written. For tools that check a style's front half fast: the front-end fuzzer runs
  // thousands of styles a second this way, glslang taking most of a full compile's time.
  bool stop_after_glsl = false;
};

// Wall time of each stage of the last compile(), in milliseconds (for bench/; never asserted).
struct StageTimings {
  double front_end = 0;    // read, resolve, lower, transforms, analysis, partition
  double bake = 0;         // map baking and atlas packing
  double emit = 0;         // GLSL writers
  double glslang = 0;      // GLSL to SPIR-V
  double spirv_tools = 0;  // validation, and -O
  double manifest = 0;
  double total = 0;
};

struct CompileResult {
  bool ok = false;
  Diagnostics diagnostics;
  std::optional<Source> source;
  std::string diagnostics_text;  // formatted, ready for stderr

  // The resolved style, as the front end produced it. The back half of the compiler reads the
  // module only; this stays for tools that want the style as written (the CPU reference).
  Style style;
  ir::Module module;             // optimized, with its pass layout
  std::string ir_text;
  Requirements requirements;
  ResourcePlan resources;
  std::optional<Atlas> atlas;
  std::string glsl;
  std::vector<uint32_t> spirv;   // always produced (validates the GLSL); optimized with -O
  std::string manifest;
  // The style file and every image it names (the resolver reads each one's header, used or not),
  // as far as the compile got: a failed one names what it read. With where the style names each
  // (an invalid span for the style file itself).
  std::vector<std::string> dependencies;
  std::vector<Span> dependency_spans;
  std::vector<PassArtifact> passes;      // every pass in order; the last mirrors glsl/spirv/resources

  StageTimings timings;

  // Output paths as decided from the options.
  std::string output_path, manifest_path, atlas_path;
};

inline constexpr size_t kMaxStyleBytes = 1 << 20;

CompileResult compile(const CompileOptions& options);

// A shader writing the value of one node of `compiled.module` as grey (RGB = value, A = 1) on
// covered pixels, with the same bindings as the style's shader. Nullopt (and a message in
// `error`) only on an internal error.
std::optional<std::vector<uint32_t>> compile_debug_view(const CompileResult& compiled, ir::NodeId node,
                                                        std::string& error);

// "OUT.glsl OUT.json OUT.atlas.png: style.yaml ramp.png", escaped so that GNU Make and Ninja both
// read every name back. A non-empty `target` is the rule's only target instead (-MT: Ninja wants
// only outputs it declared). A name neither can be made to read back (a newline, a tab, a quote,
// '|', ...: docs/limits.md) is an error in `diags` (an image's at its name in the style), and
// the result is nullopt.
std::optional<std::string> make_depfile(const CompileResult& result, const std::string& target, Diagnostics& diags);

const char* version();

// The --target names, in the order --help lists them ("glsl", "spirv").
std::vector<std::string> target_names();
// Whether the target writes only a forward material with no prepass (godot): its default mode is
// forward, and a deferred compile for it is an error.
bool target_takes_material_only(const std::string& name);
// Each target with the usual extension of its files (".glsl", ".spv").
std::vector<std::pair<std::string, std::string>> targets();
// The extension of `target`'s files; empty for an unknown target.
std::string target_extension(const std::string& target);

}  // namespace stylc
