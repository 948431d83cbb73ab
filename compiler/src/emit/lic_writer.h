#pragma once
// The shader of one LIC pass: the lic.glsl snippet run over the pre-pass images.
#include <string>

#include "emit/resources.h"
#include "emit/template_library.h"
#include "passes/partition.h"
#include "resolve/style.h"

namespace stylc {

struct LicInput {
  const Style& style;
  const LicPass& pass;
  const ResourcePlan& resources;  // from plan_lic_resources
  std::string source_name;
  const TemplateLibrary& templates;
};

std::string write_lic_glsl(const LicInput& in);

// steps times quality.lic_steps_scale, rounded, in 1..64: what the shader and the reference use.
int lic_steps(const Lic& lic, const Quality& q);

}  // namespace stylc
