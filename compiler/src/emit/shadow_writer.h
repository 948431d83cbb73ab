#pragma once
// Stage 5, emit: a shadow pass of shadow(L) (templates/shadow_pass.glsl), the mesh drawn from the
// light into its shadow map (passes/shadow_passes.h).
#include <string>

#include "emit/template_library.h"
#include "passes/pass_graph.h"

namespace stylc {

std::string write_shadow_glsl(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                              const TemplateLibrary& templates);

}  // namespace stylc
