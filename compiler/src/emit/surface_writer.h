#pragma once
// Stage 5, emit: a forward material's prepass (templates/surface_pass.glsl), the mesh drawn into
// the G-buffer channels its material and LIC passes sample.
#include <string>

#include "emit/template_library.h"
#include "passes/pass_graph.h"

namespace stylc {

std::string write_surface_glsl(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                               const TemplateLibrary& templates);

}  // namespace stylc
