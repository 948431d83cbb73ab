#pragma once
// Screen pass kinds: work that cannot fuse into the style pass because it reads neighbouring
// pixels of a computed image (line integral convolution), done in full-screen passes between the
// pre-pass and the style pass. One row per kind (screen_pass_kinds.cpp) says everything the
// compiler does with it; the driver, partitioning, the requirements, the pass graph, the pass
// writer and forward mode's checks only loop over the rows. docs/compiler.md, "Adding a pass
// kind", lists the files a new kind touches.
#include <string>
#include <vector>

#include "emit/template_library.h"
#include "passes/resources.h"
#include "stylc/artifacts.h"
#include "stylc/diagnostics.h"
#include "stylc/ir.h"
#include "stylc/pass_layout.h"
#include "stylc/requirements.h"

namespace stylc {

struct PassRequirements;

struct ScreenPassKind {
  const char* name;                // "lic"
  std::vector<std::string> roles;  // the manifest roles of its passes, in order ("field", "lic")
  // Partitioning: finds its work in what the style pass reads, and fills its part of the layout
  // (and the pre-pass channels it reads, add_prepass_channel); a located error where it cannot.
  void (*partition)(const ir::Module& m, const Requirements& style_pass, PassLayout& layout, Diagnostics& diags);
  bool (*has_work)(const PassLayout& layout);
  // What it requires of the pre-pass (needs.prepass: what the pre-pass evaluates besides the
  // channels' guides) and of the G-buffer besides the pre-pass (needs.screen). In forward mode
  // the surface prepass draws both G-buffers, then the pre-pass and these passes run before the
  // material.
  void (*requirements)(const ir::Module& m, PassRequirements& needs);
  // Its passes, planned (images, resources, resolution), appended in execution order.
  void (*plan)(const ir::Module& m, std::vector<PassArtifact>& passes);
  // The images of its passes the style pass reads, bound after the style pass's own.
  std::vector<ScreenImage> (*style_images)(const ir::Module& m);
  // The writer: a planned pass of one of its roles to GLSL 450.
  std::string (*write)(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                       const TemplateLibrary& templates);
  // --no-prepass and --target godot (a forward material with no prepass): a layer whose
  // requirements use the kind is a located error, "layer 'NAME' " + without_prepass + ", which
  // ... rules out".
  bool (*used_by)(const Requirements& layer);
  const char* without_prepass;
  // Its CPU twin for --validate and the runtime tests, which the reference looks up by `name`
  // (runtime/reference/reference_evaluator.cpp, kScreenPassTwins), and its independent
  // reference, written from the format's text (tests/independent/): tests check both exist.
  const char* twin_file;
  const char* independent_reference_file;
};

const std::vector<ScreenPassKind>& screen_pass_kinds();
// The row whose roles hold `role`, or nullptr (the built-in passes: surface, prepass, style,
// material).
const ScreenPassKind* screen_pass_kind_of_role(const std::string& role);
bool has_screen_passes(const PassLayout& layout);

}  // namespace stylc
