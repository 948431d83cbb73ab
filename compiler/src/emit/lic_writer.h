#pragma once
// The shaders of the LIC passes: the lic.glsl snippet run over the pre-pass images, and with
// quality.lic_field: half, the field passes that give them their directions.
#include <string>

#include "emit/template_library.h"
#include "stylc/ir.h"
#include "stylc/resources.h"

namespace stylc {

struct LicInput {
  const ir::Module& module;
  const LicPass& pass;
  const ResourcePlan& resources;  // planned by passes/lic_passes.cpp
  std::string source_name;
  const TemplateLibrary& templates;
};

std::string write_lic_glsl(const LicInput& in);

struct FieldInput {
  const ir::Module& module;
  const FieldPass& field;
  const ResourcePlan& resources;  // planned by passes/lic_passes.cpp
  std::string source_name;
  const TemplateLibrary& templates;
};

std::string write_field_glsl(const FieldInput& in);

}  // namespace stylc
