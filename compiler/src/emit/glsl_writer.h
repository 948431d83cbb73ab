#pragma once
// Stage 5, emit: the optimized IR to one GLSL 450 fragment shader for Vulkan, assembled from the
// snippet library. Only the inputs, functions, uniforms and atlas rows that live nodes use appear.
#include <optional>
#include <string>
#include <vector>

#include "stylc/requirements.h"
#include "stylc/maps.h"
#include "stylc/resources.h"
#include "emit/template_library.h"
#include "stylc/ir.h"
#include "passes/varyings.h"

namespace stylc {

class Diagnostics;

struct GlslInput {
  const ir::Module& module;  // its `passes` say which Lic nodes are read from LIC passes
  const Requirements& requirements;
  const ResourcePlan& resources;
  const Atlas* atlas;            // nullptr when the style uses no map
  std::string source_name;       // the style file as given, for the header comment
  const TemplateLibrary& templates;
  // Debug views: write this node's value as grey instead of compositing the layers. The shader
  // keeps every binding of the style's, so it runs with the same descriptor set.
  std::optional<ir::NodeId> debug_node = std::nullopt;
  // LIC: the style pass reads Lic nodes from their passes' images; with `prepass` set, the
  // shader is the pre-pass instead, writing the module's pre-pass channels.
  bool prepass = false;
  // Forward: the style pass is a material (templates/material.glsl) reading its own fragment's
  // values from `varyings`, and only the images its resources bind.
  bool forward = false;
  std::vector<VaryingId> varyings = {};
};

// Returns the shader; reports features the writer cannot emit (as located errors).
std::string write_glsl(const GlslInput& in, Diagnostics& diags);

// The acos implementation quality.acos picks: acos_approxD (scripts/fit-acos.py; exact is D = 7,
// accurate to float32), or acos_builtin (the driver's).
std::string acos_snippet(const Quality& q);
// Every knob-selected snippet (abstract name -> lib file) and the placeholders they take.
std::map<std::string, std::string> snippet_choices(const Quality& q);
std::map<std::string, std::string> snippet_values(const Quality& q);

// Style text as it may appear in a generated `//` comment: control characters (a newline would
// end the comment and let the rest of the name become code) and backslashes (a line
// continuation) become '?'. The resolver refuses control characters in names; a file name may
// still hold them, and bytes that are not UTF-8 (Linux names are bytes), which become '?' too.
std::string comment_text(const std::string& text);

// A float literal GLSL parses back to the same float.
std::string glsl_float(double v);

// The uniform block's declaration (empty when the plan has none), each member's meaning commented.
std::string uniform_block_declaration(const ResourcePlan& resources, const ir::Module& module);

// The sampler2D declarations of a screen pass's bindings (its plan holds images only).
std::string sampler_declarations(const ResourcePlan& resources);

}  // namespace stylc
