#pragma once
// The shaders of the LIC passes: the lic.glsl snippet run over the pre-pass images, and with
// quality.lic_field: half, the field passes that give them their directions.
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

struct FieldInput {
  const Style& style;
  const FieldPass& field;
  const ResourcePlan& resources;  // from plan_field_resources
  std::string source_name;
  const TemplateLibrary& templates;
};

std::string write_field_glsl(const FieldInput& in);

// steps times quality.lic_steps_scale, rounded, in 1..64: what the shader and the reference use.
int lic_steps(const Lic& lic, const Quality& q);

}  // namespace stylc
