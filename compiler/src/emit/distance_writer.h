#pragma once
// The shaders of the distance passes (passes/distance_passes.h): the seed passes over the
// G-buffer (templates/distance_seed.glsl) and the jump passes (templates/distance_jump.glsl), each
// with a twin at half resolution (distance_seed_half.glsl, distance_jump_half.glsl).
#include <string>

#include "emit/template_library.h"
#include "stylc/artifacts.h"
#include "stylc/ir.h"

namespace stylc {

struct DistanceInput {
  const ir::Module& module;
  const PassArtifact& pass;  // planned: its kind says which pass, its index which step
  std::string source_name;
  const TemplateLibrary& templates;
};

std::string write_distance_glsl(const DistanceInput& in);

}  // namespace stylc
