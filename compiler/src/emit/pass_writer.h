#pragma once
// One planned pass (passes/pass_graph.h) to its GLSL 450, by the writer for its kind.
#include <string>

#include "emit/template_library.h"
#include "passes/pass_graph.h"
#include "stylc/maps.h"

namespace stylc {

class Diagnostics;

std::string write_pass_glsl(const PassArtifact& pass, const ir::Module& m, const PassRequirements& needs, const Atlas* atlas,
                            const std::string& source_name, const TemplateLibrary& templates, Diagnostics& diags);

}  // namespace stylc
